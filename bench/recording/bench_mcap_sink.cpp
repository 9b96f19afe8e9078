// What sink.mcap computes per tick, without the graph (issue 18): a demo-like tick (640x480
// colour and depth, the frame's full cloud of 307 200 coloured points, calibration, TF, a scene
// with two heads, two objects and two lines of sight, two people's rendered views: 12 MB of
// Foxglove JSON, 9 MB of CDR) written by sink.mcap with threaded: false, so that all its work
// (encoding, base64, compression, CRCs) is on the benchmark's thread. The file is /dev/null:
// writing to the page cache is the demo bench's part (bench_mcap_recording).
//   build/bin/bench_mcap_sink --benchmark_repetitions=3
// Arguments: encoding (0 json, 1 ros2), compression (0 zstd, 1 lz4, 2 none).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "demo_like_tick.hpp"
#include "perspecta/sinks/mcap_sink.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {

void BM_McapSinkTick(benchmark::State& state) {
  const std::string encoding = state.range(0) == 0 ? "json" : "ros2";
  const std::string compression = state.range(1) == 0 ? "zstd" : state.range(1) == 1 ? "lz4" : "none";
  state.SetLabel(encoding + ", " + compression);
  const sinks::FoxgloveTick t = perspecta::bench::demo_like_tick(true);
  perspecta::testing::Harness h(std::make_unique<sinks::McapSink>(), "mcap");
  h.param("path", "/dev/null").param("encoding", encoding).param("compression", compression).param("threaded", false);
  h.open();
  for (auto _ : state) {
    h.push("frame", t.frame).push("cloud", t.cloud).push("heads", t.heads).push("objects", t.objects);
    h.push("visibility", t.visibility).push("views", t.views);
    h.tick();
  }
  h.finish();
}

}  // namespace

BENCHMARK(BM_McapSinkTick)
    ->ArgNames({"encoding", "compression"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
