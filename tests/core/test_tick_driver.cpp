// "A node behaves the same in a test and in a graph", by construction: the executor and the
// test harness both run a node's tick through the SDK's tick driver (perspecta/host/tick.hpp).
// Here the same plugins, loaded from their shared libraries, run once in a graph and once
// node by node in the harness on the messages the graph's source emitted; their outputs (a
// writer's file) and metrics (metrics.jsonl against the harness's tick results) are equal.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "plugins/number.hpp"
#include "perspecta/core/executor.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/host/tick.hpp"
#include "perspecta/testing/harness.hpp"

namespace fs = std::filesystem;
using perspecta_test::slurp;

namespace {

const char* kGraph = R"(perspecta: 1
seed: 7
nodes:
  count:
    plugin: test.counter
    params: { frames: 5, start: 0.5, step: 1.25 }
  scale:
    plugin: test.scale
    inputs: { in: count.value }
    params: { factor: -2.5 }
  out:
    plugin: test.writer
    inputs: { in: scale.out }
  metric:
    plugin: test.metric
    inputs: { in: scale.out }
)";

// (tick, metric, value) of every metric line of `node`, in file order.
std::vector<std::string> metric_lines(const std::string& jsonl, const std::string& node) {
  std::vector<std::string> out;
  std::istringstream in(jsonl);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    if (j["node"] != node) continue;
    out.push_back(std::to_string(j["tick"].get<long long>()) + " " + j["metric"].get<std::string>() + " " +
                  j["value"].dump());
  }
  return out;
}

}  // namespace

TEST(ExecutorTickDriver, ANodeBehavesTheSameInAGraphAndInTheHarness) {
  perspecta::core::PluginRegistry registry;
  registry.add_path(TEST_PLUGIN_DIR);
  const fs::path dir = perspecta_test::temp_dir("tick-driver");

  // 1. The graph, recording what its source emitted on each tick.
  perspecta::core::Graph graph =
      perspecta::core::build_graph(perspecta::core::parse_graph(kGraph, "tick_driver.yaml"), registry);
  perspecta::core::Recording recording;
  perspecta::core::RunOptions options;
  options.out_dir = dir / "graph";
  options.record = &recording;
  options.parallel = false;
  const perspecta::core::RunResult result = perspecta::core::Executor(graph, options).run();
  ASSERT_TRUE(result.ok) << result.error;
  ASSERT_EQ(result.ticks, 5);
  ASSERT_EQ(recording.size(), 5u);

  // 2. The same plugins node by node in the harness, fed the recorded source messages.
  perspecta::testing::Harness scale(registry.create("test.scale", "scale"));
  perspecta::testing::Harness out(registry.create("test.writer", "out"));
  perspecta::testing::Harness metric(registry.create("test.metric", "metric"));
  scale.param("factor", -2.5).output_dir(dir / "harness").open();
  out.output_dir(dir / "harness").open();
  metric.output_dir(dir / "harness").open();
  std::vector<std::string> harness_metrics;
  for (std::int64_t t = 0; t < result.ticks; ++t) {
    scale.push("in", recording[std::size_t(t)].outputs.at("count").at(0));
    ASSERT_TRUE(scale.tick());
    ASSERT_TRUE(scale.last_tick().ran);
    out.push("in", scale.output_message("out"));
    metric.push("in", scale.output_message("out"));
    out.tick();
    metric.tick();
    for (const auto& [port, m] : metric.last_tick().metrics)
      for (const auto& [name, v] : m->values)
        harness_metrics.push_back(std::to_string(t) + " " + name + " " + nlohmann::json(v).dump());
  }
  scale.finish();
  out.finish();
  metric.finish();

  // 3. Equal outputs and metrics.
  const std::string graph_values = slurp(dir / "graph" / "out" / "values.txt");
  EXPECT_FALSE(graph_values.empty());
  EXPECT_EQ(graph_values, slurp(dir / "harness" / "out" / "values.txt"));
  const auto graph_metrics = metric_lines(slurp(dir / "graph" / "metrics.jsonl"), "metric");
  EXPECT_EQ(graph_metrics.size(), 10u);
  EXPECT_EQ(graph_metrics, harness_metrics);
}

// The driver's rule for a node whose inputs did not all come: not run, in a graph and in the
// harness alike; the harness names the missing required input.
TEST(ExecutorTickDriver, ANodeWithoutItsRequiredInputDoesNotRun) {
  perspecta::core::PluginRegistry registry;
  registry.add_path(TEST_PLUGIN_DIR);
  auto b = std::make_shared<perspecta_test::Number>();
  b->value = 2;
  // The driver itself: nothing came, not run and nothing missing; only the optional `b`
  // came, not run and `a` named.
  auto inst = registry.create("test.add", "add");
  ASSERT_TRUE(inst->bind({}).empty());
  inst->open();
  auto r = perspecta::host::run_tick(*inst, {0, false, false});
  EXPECT_FALSE(r.ran);
  EXPECT_TRUE(r.missing.empty());
  inst->set_input("b", b);
  r = perspecta::host::run_tick(*inst, {1, false, false});
  EXPECT_FALSE(r.ran);
  EXPECT_EQ(r.missing, "a");
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(inst->has_pending_inputs()) << "the tick's inputs are cleared";
  inst->close();
  // The harness: the same verdict, as an error naming the input.
  perspecta::testing::Harness h(registry.create("test.add", "add"));
  h.open();
  h.push("b", b);
  try {
    h.tick();
    FAIL() << "a tick without the required input ran";
  } catch (const perspecta::RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("add: input 'a' has no message this tick"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(h.last_tick().ran);
  h.finish();
}
