// The executor: lossless deterministic runs, serial == parallel, failures, run directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "perspecta/core/executor.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const std::string kChain = std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml";

std::string outputs_of(const fs::path& run) {
  return slurp(run / "out" / "values.txt") + "|" + slurp(run / "out_other" / "values.txt") + "|" +
         slurp(run / "metrics.jsonl");
}

TEST(Executor, RunsEveryTickAndWritesTheRunDirectory) {
  const auto dir = perspecta_test::temp_dir("run");
  const auto r = run_perspecta("run " + kChain + " --out " + dir.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto values = slurp(dir / "out" / "values.txt");
  // 6 ticks then the finish marker: nothing dropped.
  EXPECT_EQ(std::count(values.begin(), values.end(), '\n'), 7) << values;
  EXPECT_NE(values.find("end\n"), std::string::npos);
  const auto run = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(run["status"], "ok");
  EXPECT_EQ(run["ticks"], 6);
  EXPECT_EQ(run["seed"], 7);
  EXPECT_EQ(run["config_hash"].get<std::string>().size(), 16u);
  bool found = false;
  for (const auto& n : run["nodes"])
    if (n["name"] == "add") {
      found = true;
      EXPECT_EQ(n["plugin"], "test.add");
      EXPECT_EQ(n["version"], "1.2.0");
      EXPECT_EQ(n["params"]["offset"], "1.5");
      EXPECT_EQ(n["params"]["mode"], "sum");
      EXPECT_FALSE(n["build_id"].get<std::string>().empty());
    }
  EXPECT_TRUE(found);
  // Every wire of chain.yaml: which output feeds which input.
  std::set<std::string> edges;
  for (const auto& e : run["edges"]) edges.insert(e["from"].get<std::string>() + "->" + e["to"].get<std::string>());
  EXPECT_EQ(edges, (std::set<std::string>{"count.value->noisy.in", "noisy.out->add.a", "count.value->add.b",
                                          "count.value->other.in", "add.sum->out.in", "other.out->out_other.in",
                                          "add.sum->metric.in"}));
  for (const char* key : {"count", "mean_ms", "p50_ms", "p95_ms", "max_ms"}) EXPECT_TRUE(run["timing"]["add"].contains(key)) << key;
  EXPECT_EQ(run["timing"]["add"]["count"], 6);
  // Metrics and source input hashes, one line per tick.
  const auto metrics = slurp(dir / "metrics.jsonl");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 12) << metrics;
  const auto inputs = slurp(dir / "inputs.jsonl");
  EXPECT_EQ(std::count(inputs.begin(), inputs.end(), '\n'), 6) << inputs;
  EXPECT_NE(inputs.find("\"port\":\"count.value\""), std::string::npos);
}

TEST(Executor, SameConfigAndSeedGiveByteIdenticalOutputs) {
  const auto a = perspecta_test::temp_dir("det-a"), b = perspecta_test::temp_dir("det-b");
  ASSERT_EQ(run_perspecta("run " + kChain + " --out " + a.string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run_perspecta("run " + kChain + " --out " + b.string() + " --quiet").exit_code, 0);
  EXPECT_EQ(outputs_of(a), outputs_of(b));
  EXPECT_EQ(slurp(a / "inputs.jsonl"), slurp(b / "inputs.jsonl"));
}

TEST(Executor, AnotherSeedChangesTheSeededNodesOutput) {
  const auto a = perspecta_test::temp_dir("seed-a"), b = perspecta_test::temp_dir("seed-b");
  ASSERT_EQ(run_perspecta("run " + kChain + " --out " + a.string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run_perspecta("run " + kChain + " --seed 8 --out " + b.string() + " --quiet").exit_code, 0);
  EXPECT_NE(slurp(a / "out" / "values.txt"), slurp(b / "out" / "values.txt"));
}

TEST(Executor, SerialAndParallelExecutorsGiveIdenticalOutputs) {
  const auto a = perspecta_test::temp_dir("serial"), b = perspecta_test::temp_dir("parallel");
  ASSERT_EQ(run_perspecta("run " + kChain + " --serial --out " + a.string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run_perspecta("run " + kChain + " --threads 2 --out " + b.string() + " --quiet").exit_code, 0);
  EXPECT_EQ(outputs_of(a), outputs_of(b));
  EXPECT_EQ(nlohmann::json::parse(slurp(a / "run.json"))["executor"], "serial");
  EXPECT_EQ(nlohmann::json::parse(slurp(b / "run.json"))["executor"], "parallel");
}

// Branches of different lengths joining again: the parallel executor starts each node when
// its inputs of the tick are done (no level barrier); the outputs are those of the serial run,
// and the same on every parallel run.
TEST(Executor, UnevenBranchesGiveTheSerialOutputsOnEveryParallelRun) {
  const auto dir = perspecta_test::temp_dir("uneven");
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nseed: 3\nnodes:\n"
                                   "  count: { plugin: test.counter, params: { frames: 40 } }\n"
                                   "  a1: { plugin: test.noise, inputs: { in: count.value }, params: { sigma: 0.5 } }\n"
                                   "  a2: { plugin: test.noise, inputs: { in: a1.out }, params: { sigma: 0.5 } }\n"
                                   "  a3: { plugin: test.noise, inputs: { in: a2.out }, params: { sigma: 0.5 } }\n"
                                   "  b1: { plugin: test.noise, inputs: { in: count.value }, params: { sigma: 2 } }\n"
                                   "  add: { plugin: test.add, inputs: { a: a3.out, b: b1.out } }\n"
                                   "  out: { plugin: test.writer, inputs: { in: add.sum } }\n"
                                   "  out_other: { plugin: test.writer, inputs: { in: b1.out } }\n";
  const auto serial = dir / "serial";
  ASSERT_EQ(run_perspecta("run " + (dir / "g.yaml").string() + " --serial --out " + serial.string() + " --quiet").exit_code, 0);
  const std::string want = outputs_of(serial);
  EXPECT_EQ(std::count(want.begin(), want.end(), '\n'), 2 * 41) << want;
  for (int i = 0; i < 3; ++i) {
    const auto par = dir / ("parallel" + std::to_string(i));
    ASSERT_EQ(run_perspecta("run " + (dir / "g.yaml").string() + " --threads 2 --out " + par.string() + " --quiet").exit_code, 0);
    EXPECT_EQ(outputs_of(par), want) << "parallel run " << i;
  }
}

// A failing node stops its descendants; the independent branch finishes the tick, in both
// executors alike, and the run reports the failing node.
TEST(Executor, AFailureStopsItsDescendantsTheSameInSerialAndParallelRuns) {
  const auto dir = perspecta_test::temp_dir("fail-branch");
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nnodes:\n"
                                   "  count: { plugin: test.counter, params: { frames: 10 } }\n"
                                   "  bad: { plugin: test.fail, inputs: { in: count.value }, params: { at_tick: 3, message: boom } }\n"
                                   "  out: { plugin: test.writer, inputs: { in: bad.out } }\n"
                                   "  other: { plugin: test.noise, inputs: { in: count.value } }\n"
                                   "  out_other: { plugin: test.writer, inputs: { in: other.out } }\n";
  std::string outputs[2];
  for (int parallel = 0; parallel < 2; ++parallel) {
    const auto run = dir / (parallel ? "parallel" : "serial");
    const auto r = run_perspecta("run " + (dir / "g.yaml").string() + (parallel ? " --threads 2" : " --serial") +
                                 " --out " + run.string() + " --quiet");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const auto j = nlohmann::json::parse(slurp(run / "run.json"));
    EXPECT_EQ(j["error"]["node"], "bad");
    EXPECT_EQ(slurp(run / "out" / "values.txt"), "0 0\n1 1\n2 2\n");
    const std::string other = slurp(run / "out_other" / "values.txt");
    EXPECT_EQ(std::count(other.begin(), other.end(), '\n'), 4) << other;   // ticks 0-3
    outputs[parallel] = outputs_of(run);
  }
  EXPECT_EQ(outputs[0], outputs[1]);
}

TEST(Executor, FramesOptionLimitsTheTicks) {
  const auto dir = perspecta_test::temp_dir("frames");
  ASSERT_EQ(run_perspecta("run " + kChain + " --frames 2 --out " + dir.string() + " --quiet").exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "run.json"))["ticks"], 2);
}

TEST(Executor, SetOverridesAParameter) {
  const auto dir = perspecta_test::temp_dir("set");
  ASSERT_EQ(run_perspecta("run " + kChain + " --set add.offset=42 --out " + dir.string() + " --quiet").exit_code, 0);
  const auto run = nlohmann::json::parse(slurp(dir / "run.json"));
  for (const auto& n : run["nodes"])
    if (n["name"] == "add") {
      EXPECT_EQ(n["params"]["offset"], "42");
    }
}

TEST(Executor, VariantPatchIsApplied) {
  const auto dir = perspecta_test::temp_dir("variant");
  ASSERT_EQ(run_perspecta("run " + kChain + " --variant large --out " + dir.string() + " --quiet").exit_code, 0);
  const auto run = nlohmann::json::parse(slurp(dir / "run.json"));
  EXPECT_EQ(run["variant"], "large");
  for (const auto& n : run["nodes"])
    if (n["name"] == "add") {
      EXPECT_EQ(n["params"]["offset"], "10");
    }
}

TEST(Executor, AThrowingNodeStopsTheRunWithItsNameAndRunJsonKeepsWhatCompleted) {
  const auto dir = perspecta_test::temp_dir("fail");
  std::ofstream(dir / "fail.yaml") << "perspecta: 1\nnodes:\n  count: { plugin: test.counter, params: { frames: 10 } }\n"
                                      "  bad:\n    plugin: test.fail\n    inputs: { in: count.value }\n"
                                      "    params: { at_tick: 3, message: sensor exploded }\n"
                                      "  out: { plugin: test.writer, inputs: { in: bad.out } }\n";
  const auto r = run_perspecta("run " + (dir / "fail.yaml").string() + " --out " + (dir / "run").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("node 'bad' failed: sensor exploded"), std::string::npos) << r.err;
  const auto run = nlohmann::json::parse(slurp(dir / "run" / "run.json"));
  EXPECT_EQ(run["status"], "failed");
  EXPECT_EQ(run["error"]["node"], "bad");
  EXPECT_EQ(run["error"]["message"], "sensor exploded");
  EXPECT_EQ(run["ticks"], 3);
  // The three completed ticks reached the sink.
  EXPECT_EQ(slurp(dir / "run" / "out" / "values.txt"), "0 0\n1 1\n2 2\n");
}

TEST(Executor, BadInputFileFoundAtOpenGivesExitCode2) {
  const auto dir = perspecta_test::temp_dir("badfile");
  std::ofstream(dir / "numbers.txt") << "1\n2\nthree\n";
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nnodes:\n  n: { plugin: test.reader, params: { path: numbers.txt } }\n"
                                   "  out: { plugin: test.writer, inputs: { in: n.value } }\n";
  const auto r = run_perspecta("run " + (dir / "g.yaml").string() + " --out " + (dir / "run").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("numbers.txt: expected one number per line"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "run" / "run.json"));
}

TEST(Executor, RelativeFileParametersResolveAgainstTheConfigFolder) {
  const auto dir = perspecta_test::temp_dir("relative");
  std::ofstream(dir / "numbers.txt") << "4\n5\n";
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nnodes:\n  n: { plugin: test.reader, params: { path: numbers.txt } }\n"
                                   "  out: { plugin: test.writer, inputs: { in: n.value } }\n";
  const auto r = run_perspecta("run " + (dir / "g.yaml").string() + " --out " + (dir / "run").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "run" / "out" / "values.txt"), "0 4\n1 5\nend\n");
}

}  // namespace

namespace {
TEST(Executor, AFrameTravelsATenNodeChainWithoutACopy) {
  const auto dir = perspecta_test::temp_dir("nocopy");
  std::string cfg = "perspecta: 1\nnodes:\n  n0: { plugin: test.frame_source, params: { frames: 3 } }\n";
  for (int i = 1; i < 9; ++i)
    cfg += "  n" + std::to_string(i) + ": { plugin: test.frame_pass, inputs: { frame: n" + std::to_string(i - 1) +
           ".frame } }\n";
  cfg += "  check: { plugin: test.frame_check, inputs: { frame: n8.frame } }\n";
  std::ofstream(dir / "chain.yaml") << cfg;
  const auto r = run_perspecta("run " + (dir / "chain.yaml").string() + " --out " + (dir / "run").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto metrics = slurp(dir / "run" / "metrics.jsonl");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 3) << metrics;
  EXPECT_EQ(metrics.find("\"value\":0"), std::string::npos) << "a frame was copied:\n" << metrics;
  EXPECT_NE(metrics.find("\"metric\":\"same_buffer\",\"node\":\"check\",\"tick\":2,\"value\":1.0"), std::string::npos)
      << metrics;
}
}  // namespace

// The parallel executor's choice among ready nodes, on the markerless demo's shape: after the
// source, a node with inner parallel work (heads, 10 ms wall, as much CPU again on a second
// thread) leads to a long chain (objects 11 ms), while a sequential node (map, 12 ms) leads
// to a short one (views 6 ms).
TEST(Executor, CriticalPathScheduleStartsTheLongestRemainingPathAndKeepsThreadsForInnerWork) {
  // 0 source, 1 map, 2 heads, 3 objects, 4 views (declaration order: map before heads).
  perspecta::core::CriticalPathSchedule s({{1, 2}, {4}, {3, 4}, {}, {}}, {0, 1, 2, 3, 4});
  const std::vector<char> none(5, 0);
  // First tick: nothing measured, declaration order, and every node holds both threads.
  s.begin_tick();
  std::vector<std::size_t> ready{2, 1};
  EXPECT_EQ(s.startable(ready, 0, 0, 2, none), 1u);
  EXPECT_EQ(ready, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(s.holds(1, 2), 2);
  // Measured alone: map sequential, heads with a second thread busy 9 of its 10 ms.
  s.learn(0, 0.001, 0.001, 0.001, true);
  s.learn(1, 0.012, 0.012, 0.0121, true);
  s.learn(2, 0.010, 0.010, 0.019, true);
  s.learn(3, 0.011, 0.011, 0.011, true);
  s.learn(4, 0.006, 0.006, 0.006, true);
  s.begin_tick();
  EXPECT_DOUBLE_EQ(s.path(2), 0.010 + 0.011);
  EXPECT_DOUBLE_EQ(s.path(1), 0.012 + 0.006);
  EXPECT_DOUBLE_EQ(s.path(0), 0.001 + 0.021);
  EXPECT_EQ(s.holds(1, 2), 1);
  EXPECT_EQ(s.holds(2, 2), 2);
  EXPECT_EQ(s.holds(2, 1), 1);
  EXPECT_EQ(s.holds(2, 8), 2);
  // Heads first and alone on two threads: the map waits for it.
  ready = {1, 2};
  EXPECT_EQ(s.startable(ready, 0, 0, 2, none), 1u);
  EXPECT_EQ(ready.front(), 2u);
  // With four threads both start at once, heads first.
  ready = {1, 2};
  EXPECT_EQ(s.startable(ready, 0, 0, 4, none), 2u);
  EXPECT_EQ(ready, (std::vector<std::size_t>{2, 1}));
  // Map and objects are sequential: both run beside each other, the longer path first.
  ready = {3, 1};
  EXPECT_EQ(s.startable(ready, 0, 0, 2, none), 2u);
  EXPECT_EQ(ready, (std::vector<std::size_t>{1, 3}));
  // A thread busy with the map: heads waits for room and the less critical views does not pass it.
  ready = {4, 2};
  EXPECT_EQ(s.startable(ready, 1, 1, 2, none), 0u);
  // A skipped node (its input failed) holds no thread and always starts.
  std::vector<char> skipped(5, 0);
  skipped[2] = 1;
  ready = {2};
  EXPECT_EQ(s.startable(ready, 1, 2, 2, skipped), 1u);
  // A node measured beside another one keeps what it learnt alone: only its time moves.
  s.learn(2, 0.020, 0.020, 0.020, false);
  EXPECT_EQ(s.holds(2, 2), 2);
  EXPECT_DOUBLE_EQ(s.cost(2), 0.7 * 0.010 + 0.3 * 0.020);
  // A spinning idle worker (under 0.5 ms, or under 30% of the node's time) is no inner work.
  s.learn(3, 0.011, 0.011, 0.0135, true);   // 2.5 ms: under 30%
  s.learn(1, 0.002, 0.002, 0.0024, true);   // 0.4 ms
  EXPECT_EQ(s.holds(3, 2), 1);
  EXPECT_EQ(s.holds(1, 2), 1);
}
