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
