// sink.json in a graph run by `perspecta`: inputs of any name through the `ports` parameter,
// the existing port names unchanged, and a located error for a port it does not have.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../../../core/cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;
using perspecta_test::write_config;

const char* kGraph = R"(perspecta: 1
nodes:
  count:
    plugin: test.counter
    params: { frames: 2 }
  twice:
    plugin: test.counter
    params: { frames: 2, step: 2 }
  json:
    plugin: sink.json
    params: { ports: [left, right] }
    inputs: { right: twice.value, left: count.value, in: count.value }
)";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1) out.push_back(text.substr(at, nl - at));
  return out;
}

TEST(JsonSinkGraph, PortsParameterTakesAnyInputNames) {
  const fs::path config = write_config("sink-json-ports", kGraph);
  const fs::path out = config.parent_path() / "run";
  const auto r = run_perspecta("run " + config.string() + " --out " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = lines(slurp(out / "json" / "records.jsonl"));
  ASSERT_EQ(records.size(), 6u) << slurp(out / "json" / "records.jsonl");
  // Declared ports first (in), then the named ones in the order of `ports`.
  EXPECT_EQ(records[0], R"({"tick":0,"port":"in","type":"test.Number","message":{"tick":0,"value":0.0}})");
  EXPECT_EQ(records[1], R"({"tick":0,"port":"left","type":"test.Number","message":{"tick":0,"value":0.0}})");
  EXPECT_EQ(records[2], R"({"tick":0,"port":"right","type":"test.Number","message":{"tick":0,"value":0.0}})");
  EXPECT_EQ(records[5], R"({"tick":1,"port":"right","type":"test.Number","message":{"tick":1,"value":2.0}})");
  // run.json records the edges into the named ports.
  const std::string run = slurp(out / "run.json");
  EXPECT_NE(run.find("json.left"), std::string::npos) << run;
  EXPECT_NE(run.find("json.right"), std::string::npos) << run;
}

// Validates kGraph with `from` replaced by `to`: exit code 2 and `message` at line `line`.
void expect_located_error(const std::string& name, const std::string& from, const std::string& to, int line,
                          const std::string& message) {
  std::string text = kGraph;
  text.replace(text.find(from), from.size(), to);
  const fs::path config = write_config(name, text);
  const auto r = run_perspecta("validate " + config.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(config.string() + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

TEST(JsonSinkGraph, AnInputNotNamedInPortsIsALocatedError) {
  expect_located_error("sink-json-unnamed", "left: count.value", "lift: count.value", 12,
                       "has no input port 'lift'");
}

TEST(JsonSinkGraph, ABadPortNameIsALocatedError) {
  expect_located_error("sink-json-twice", "[left, right]", "[left, right, left]", 11,
                       "the port 'left' is named twice");
}

}  // namespace
