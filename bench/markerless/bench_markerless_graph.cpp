// The perception subgraph of configs/perspective_taking.yaml (every node after the sensor
// except the evaluators, the truth adapters and the sinks) run by the real executor, as
// `perspecta run` runs it, on the demo's 30 frames (640x480, depth noise on, two people),
// rendered once before any timing and replayed into every run (the way `perspecta ab` feeds
// variants). Issue 11's speed goal: <= 33 ms per frame on the 2-core machine.
//
//   build/bin/bench_markerless_graph --benchmark_repetitions=3
//
// perspective.matrix runs with print: false (the demo prints P per frame and person).
//
// Counters (per frame, mean over the 30 frames, the first frame's floor estimate included):
//   wall_ms   wall time of the ticks (Executor's loop: no open, close or run files)
//   cpu_ms    CPU time of the whole process over the same ticks (every thread)
//   <node>    CPU ms of the thread that ran the node's process(): a node's whole CPU in the
//             threads:1 runs; in the others a node that spreads its work (head_pose.normalise
//             over its anchors) shows only the share of the thread that called it
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "perspecta/core/executor.hpp"
#include "perspecta/core/graph.hpp"

namespace fs = std::filesystem;
using namespace perspecta::core;

namespace {

constexpr int kFrames = 30;

bool is_perception(const NodeConfig& n) {
  for (const char* prefix : {"eval.", "truth.", "sink."})
    if (n.plugin.rfind(prefix, 0) == 0) return false;
  return true;
}

struct Setup {
  GraphConfig cfg;
  PluginRegistry registry;
  Recording frames;
  std::string error;
};

Setup& setup() {
  static Setup s = [] {
    Setup out;
    try {
      out.cfg = load_graph_file(fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "perspective_taking.yaml");
      std::vector<NodeConfig> kept;
      for (const NodeConfig& n : out.cfg.nodes)
        if (is_perception(n)) {
          kept.push_back(n);
          // P on the terminal is the demo's printout, not perception: left out of the timing.
          if (n.plugin == "perspective.matrix") kept.back().params["print"] = YAML::Load("false");
        }
      out.cfg.nodes = std::move(kept);
      load_plugins_for(out.cfg, out.registry);
      // The sensor's frames, rendered once (not timed).
      Graph g = build_graph(out.cfg, out.registry);
      RunOptions o;
      o.out_dir = fs::temp_directory_path() / "perspecta-bench-markerless-graph-record";
      o.frames = kFrames;
      o.seed = out.cfg.seed.value_or(0);
      o.sources_only = true;
      o.record = &out.frames;
      o.hash_inputs = false;
      const RunResult r = Executor(g, o).run();
      if (!r.ok) out.error = "recording the sensor's frames: " + r.failed_node + ": " + r.error;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }();
  return s;
}

void BM_PerceptionGraph(benchmark::State& state) {
  Setup& s = setup();
  if (!s.error.empty()) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  const bool parallel = state.range(0) != 0;
  const int threads = int(state.range(1));
  double wall = 0, cpu = 0;
  std::int64_t ticks = 0;
  std::vector<std::pair<std::string, double>> node_cpu;
  for (auto _ : state) {
    Graph g = build_graph(s.cfg, s.registry);
    RunOptions o;
    o.out_dir = fs::temp_directory_path() / "perspecta-bench-markerless-graph";
    o.seed = s.cfg.seed.value_or(0);
    o.replay = &s.frames;
    o.parallel = parallel;
    o.threads = threads;
    o.hash_inputs = false;
    const RunResult r = Executor(g, o).run();
    if (!r.ok) {
      state.SkipWithError((r.failed_node + ": " + r.error).c_str());
      return;
    }
    state.SetIterationTime(r.loop_seconds);
    wall += r.loop_seconds;
    cpu += r.loop_cpu_seconds;
    ticks += r.ticks;
    if (node_cpu.empty())
      for (const auto& t : r.timing) node_cpu.emplace_back(t.name, 0.0);
    for (std::size_t k = 0; k < r.timing.size(); ++k)
      node_cpu[k].second += std::accumulate(r.timing[k].cpu_samples_s.begin(), r.timing[k].cpu_samples_s.end(), 0.0);
  }
  if (ticks == 0) return;
  state.counters["wall_ms"] = wall / double(ticks) * 1e3;
  state.counters["cpu_ms"] = cpu / double(ticks) * 1e3;
  for (const auto& [name, seconds] : node_cpu)
    if (name != "camera") state.counters[name] = seconds / double(ticks) * 1e3;
  state.counters["frames"] = double(ticks) / double(state.iterations());
}
// {parallel executor, threads}: serial on one thread (every node's CPU whole), serial with two
// threads (nodes may spread their own work), parallel with two (the default `perspecta run`
// on this machine).
BENCHMARK(BM_PerceptionGraph)
    ->ArgNames({"parallel", "threads"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Iterations(2)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
