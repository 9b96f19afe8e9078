// Running a validated graph tick by tick (DESIGN.md §4).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/core/graph.hpp"

namespace perspecta::core {

// What the sources emitted on one tick: for each source node, its output slots.
struct RecordedTick {
  std::map<std::string, std::vector<MessagePtr>> outputs;   // node name -> slot messages
  bool ended = false;                                        // every source ended on this tick
};
using Recording = std::vector<RecordedTick>;

struct RunOptions {
  std::filesystem::path out_dir;            // run directory (created)
  std::optional<std::int64_t> frames;       // at most this many ticks
  std::uint64_t seed = 0;
  bool parallel = true;                     // independent nodes of a tick run on a thread pool (each as
                                            // soon as its inputs of the tick are done, not level by level)
  int threads = 0;                          // 0 = hardware concurrency
  bool progress = false;                    // progress line on stderr
  bool hash_inputs = true;                  // write the sources' content hashes to inputs.jsonl
  const Recording* replay = nullptr;        // feed sources from a recording instead of running them
  Recording* record = nullptr;              // store the sources' outputs here
  bool sources_only = false;                // run only the source nodes (recording pass)
  std::string variant;                      // for run.json
  std::vector<std::string> argv;            // for run.json
};

struct NodeTiming {
  std::string name;
  std::vector<double> samples_s;   // one per process() / finish() call (wall time)
  // CPU time of the thread that made the same calls: all of a node's CPU when it does not
  // spread its work over other threads (a serial run with threads = 1 counts every node whole).
  std::vector<double> cpu_samples_s;
};

struct RunResult {
  std::int64_t ticks = 0;
  bool ok = true;
  std::string failed_node;
  std::string error;
  bool invalid_input = false;     // the failure was bad input (exit code 2)
  std::vector<NodeTiming> timing;
  double loop_seconds = 0;        // wall time of the ticks (open, close and files excluded)
  double loop_cpu_seconds = 0;    // CPU time of the whole process (every thread) over the same ticks
  std::filesystem::path out_dir;
};

// Critical-path list scheduling for the parallel executor. Per node, from the ticks before:
// an exponential average of its wall time per process() call (weight 0.3 for the newest), and
// how many threads beyond its own it kept busy (its inner parallel work: the process's CPU
// time minus the calling thread's over a call in which no other node of the graph ran; not
// measured yet = it holds every thread). A node's priority is its remaining path: its own
// average plus the longest remaining path of its successors (all zero on the first tick, so
// declaration order). Ready nodes start in priority order; each running node holds the
// threads it keeps busy, and the next ready node starts only when they leave room for it
// (or when nothing runs), so a node's own parallel work gets the free thread before a less
// critical node takes it (oneTBB does not preempt a running task).
class CriticalPathSchedule {
 public:
  CriticalPathSchedule() = default;
  // successors: one entry per edge; order: a topological order of the nodes.
  CriticalPathSchedule(std::vector<std::vector<std::size_t>> successors, std::vector<std::size_t> order);
  // One process() call of node k: its wall time, the calling thread's and the process's CPU time.
  void learn(std::size_t k, double wall_s, double thread_cpu_s, double process_cpu_s, bool alone);
  // The remaining paths for the next tick (from the averages so far).
  void begin_tick();
  double path(std::size_t k) const { return path_[k]; }
  // Threads node k holds while it runs, out of `threads`.
  int holds(std::size_t k, int threads) const;
  // Sorts `ready` by priority and returns how many of its first entries start now, given the
  // nodes running and the threads they hold; hold_none marks nodes that hold no thread.
  std::size_t startable(std::vector<std::size_t>& ready, int running, int held, int threads,
                        const std::vector<char>& hold_none) const;
  double cost(std::size_t k) const { return cost_s_[k]; }
  double extra_threads(std::size_t k) const { return extra_threads_[k]; }

 private:
  std::vector<std::vector<std::size_t>> successors_;
  std::vector<std::size_t> order_;
  std::vector<double> cost_s_, extra_threads_, path_;
};

class Executor {
 public:
  Executor(Graph& graph, RunOptions options);
  // Opens every node, runs ticks until every source has ended (or the frame limit),
  // runs the finish tick, closes, and writes the run directory. Never throws for a
  // node's failure: the result says which node failed and run.json is still written.
  RunResult run();

 private:
  void run_tick(std::int64_t tick, bool finishing, RunResult& r);
  void run_node(std::size_t k, std::int64_t tick, bool finishing);
  void write_run_files(const RunResult& r);

  Graph& g_;
  RunOptions opt_;
  void run_tick_parallel(std::int64_t tick, bool finishing);
  // What the parallel executor learnt of each node from the ticks before (run_node's last call).
  CriticalPathSchedule schedule_;
  std::vector<double> last_wall_s_, last_thread_cpu_s_, last_process_cpu_s_;
  std::vector<char> sampled_;                      // process() ran (and was timed) in this call

  std::vector<std::vector<std::size_t>> levels_;   // nodes per topological level
  std::vector<std::size_t> rank_;                  // position in the level-by-level order
  std::vector<std::vector<std::size_t>> successors_;   // one entry per edge
  std::vector<int> in_edges_;                      // edges into each node
  std::vector<std::vector<double>> samples_, cpu_samples_;
  std::vector<char> ended_;                        // char, not bool: nodes on other threads write their own
  std::vector<std::string> errors_;                // per node, first error
  std::vector<int> error_kind_;                    // 1 invalid input, 2 runtime
  std::vector<bool> active_;                       // nodes that run (sources_only)
  std::string metrics_text_, inputs_text_;         // jsonl written as ticks complete
  std::int64_t replay_pos_ = 0;
};

}  // namespace perspecta::core
