// The corpus of invalid configs: each gives its expected file:line:column message and
// exit code 2 without running anything (DESIGN.md §3).
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;

namespace {

std::vector<fs::path> invalid_configs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(TEST_CONFIG_DIR) / "invalid"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> expectations(const fs::path& file) {
  std::vector<std::string> out;
  std::istringstream in(perspecta_test::slurp(file));
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("# expect: ", 0) == 0) out.push_back(line.substr(10));
  return out;
}

class InvalidConfig : public ::testing::TestWithParam<fs::path> {};

TEST_P(InvalidConfig, ValidateReportsEveryExpectedMessageWithExitCode2) {
  const fs::path file = GetParam();
  const auto expected = expectations(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";
  const auto r = run_perspecta("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const auto& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << "missing: " << e << "\ngot:\n" << r.err;
  // Every diagnostic names the file.
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
}

TEST_P(InvalidConfig, RunRefusesBeforeRunningAnything) {
  const fs::path file = GetParam();
  const fs::path out = perspecta_test::temp_dir("invalid-run-" + file.stem().string());
  fs::remove_all(out);
  const auto r = run_perspecta("run " + file.string() + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out / "run.json")) << "a run directory was written for an invalid config";
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos) << r.err;
}

std::string test_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = info.param.stem().string();
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidConfig, ::testing::ValuesIn(invalid_configs()), test_name);

TEST(InvalidConfigCorpus, CoversAtLeastTwentyConfigs) { EXPECT_GE(invalid_configs().size(), 20u); }

TEST(Validate, AcceptsTheValidChainAndItsVariants) {
  const auto r = run_perspecta("validate " + std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid (7 nodes, 2 variants)"), std::string::npos) << r.out;
}

TEST(Validate, MissingConfigFileIsNamed) {
  const auto r = run_perspecta("validate /nonexistent/graph.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/graph.yaml: config file does not exist"), std::string::npos) << r.err;
}

TEST(Validate, BadSetOverrideIsReported) {
  const auto r = run_perspecta("run " + std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml --set add.offset=900 --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nodes.add.params.offset: 900 is above the maximum 100"), std::string::npos) << r.err;
}

// One problem, one diagnostic (issue 14): a node whose parameters have a problem is still
// bound with the rest, so sink.json's ports named by a good `ports:` exist, and a bad
// `ports:` does not add "has no input port" errors for the ports it would have named.
const char* kJsonGraph = R"(perspecta: 1
nodes:
  count:
    plugin: test.counter
    params: { frames: 2 }
  json:
    plugin: sink.json
    params: { layout: combined, ports: [left, right] }
    inputs: { right: count.value, left: count.value }
)";

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

void expect_one_diagnostic(const std::string& name, const std::string& from, const std::string& to,
                           const std::string& message) {
  std::string text = kJsonGraph;
  text.replace(text.find(from), from.size(), to);
  const fs::path config = perspecta_test::write_config(name, text);
  const auto r = run_perspecta("validate " + config.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(count_of(r.err, config.string() + ":"), 1u) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("has no input port"), std::string::npos) << r.err;
}

TEST(Validate, ABadPortsParameterGivesOneErrorNotOnePerPort) {
  expect_one_diagnostic("one-error-ports", "[left, right]", "[left, right, left]",
                        ":8:40: nodes.json.params.ports: element 2: the port 'left' is named twice");
}

TEST(Validate, ABadParameterBesidePortsKeepsThePortsItNames) {
  expect_one_diagnostic("one-error-layout", "layout: combined", "layout: sideways",
                        ":8:23: nodes.json.params.layout: 'sideways' is not one of: combined, per_port");
}

}  // namespace
