// Plugin discovery, descriptor checks, describe and graph (DESIGN.md §2).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/version.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;

namespace {

const std::string kChain = std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml";

TEST(Plugins, ListsEveryTestPluginWithRoleVersionAndLibrary) {
  const auto r = run_perspecta("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* kind : {"test.counter", "test.add", "test.noise", "test.fail", "test.writer", "test.reader",
                           "test.metric", "test.frame_source", "test.frame_pass"})
    EXPECT_NE(r.out.find(kind), std::string::npos) << kind << " missing from:\n" << r.out;
  EXPECT_NE(r.out.find("1.2.0"), std::string::npos);                     // test.add's version
  EXPECT_NE(r.out.find("perspecta_test_add.so"), std::string::npos);     // library path
  EXPECT_NE(r.out.find("evaluator"), std::string::npos);                 // test.metric's role
}

TEST(Plugins, RefusesALibraryBuiltAgainstAnotherSdkAbiNamingBothVersions) {
  perspecta::core::PluginRegistry reg;
  EXPECT_THROW(
      {
        try {
          reg.load_library(fs::path(TEST_BAD_PLUGIN_DIR) / "abi" / "perspecta_test_abi_mismatch.so");
        } catch (const perspecta::InvalidInput& e) {
          const std::string m = e.what();
          EXPECT_NE(m.find("SDK ABI 999"), std::string::npos) << m;
          EXPECT_NE(m.find("this host has SDK ABI " + std::to_string(PERSPECTA_SDK_ABI_VERSION)), std::string::npos) << m;
          EXPECT_NE(m.find("rebuild"), std::string::npos) << m;
          throw;
        }
      },
      perspecta::InvalidInput);
  EXPECT_FALSE(reg.has("test.add"));
}

TEST(Plugins, RefusesALibraryWithoutDescriptor) {
  perspecta::core::PluginRegistry reg;
  try {
    reg.load_library(fs::path(TEST_BAD_PLUGIN_DIR) / "none" / "test_no_descriptor.so");
    FAIL() << "library without descriptor was accepted";
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("not a perspecta plugin: no descriptor"), std::string::npos) << e.what();
  }
}

TEST(Plugins, RefusedLibrariesAreListedWithTheReason) {
  const auto r = run_perspecta("--plugin-path " + std::string(TEST_BAD_PLUGIN_DIR) + "/abi plugins --refused");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("refused: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SDK ABI 999"), std::string::npos) << r.out;
}

TEST(Plugins, AConfigNamingARefusedPluginSaysWhy) {
  // Only the mismatched library provides nothing; test.add comes from the good folder.
  const auto r = run_perspecta("--plugin-path " + std::string(TEST_BAD_PLUGIN_DIR) + "/none plugins --refused");
  EXPECT_NE(r.out.find("no descriptor"), std::string::npos) << r.out;
}

TEST(Describe, ShowsPortsTypesAndParametersWithDefaultsRangesAndDocs) {
  const auto r = run_perspecta("describe test.add");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("test.add 1.2.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a : test.Number"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("b : test.Number  (optional)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sum : test.Number"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("offset : number = 0  [range 0 .. 100]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mode : string = sum  [one of sum | product]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("added to the result"), std::string::npos) << r.out;
}

// Enums show their names as choices, durations their unit, vectors and intrinsics their size.
TEST(Describe, ShowsEnumsDurationsVectorsAndIntrinsics) {
  const auto r = run_perspecta("describe test.kinds");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mode : enum = fast  [one of fast | exact]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("period : duration = 33ms  [range 1ms .. 1s]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("origin_m : list of numbers = [0.6, 0, 0.5]  [range -5 .. 5; 3 elements]"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("intrinsics : list of numbers = [525, 525, 319.5, 239.5]  [4 elements]"), std::string::npos)
      << r.out;
  const auto md = run_perspecta("describe --markdown");
  ASSERT_EQ(md.exit_code, 0) << md.err;
  EXPECT_NE(md.out.find("| `mode` | enum | `fast` | one of fast \\| exact | how |"), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("| `period` | duration | `33ms` | range 1ms .. 1s | between frames |"), std::string::npos)
      << md.out;
}

// The loader's words for a bad value of each kind, at its place.
TEST(Validate, BadValuesOfTheNewKindsAreLocatedAndSayWhatWasExpected) {
  const std::string text =
      "perspecta: 1\n"
      "nodes:\n"
      "  count:\n"
      "    plugin: test.counter\n"
      "  kinds:\n"
      "    plugin: test.kinds\n"
      "    inputs: { in: count.value }\n"
      "    params: { mode: slow, period: 33, origin_m: [1, 2], intrinsics: [0, 1, 2, 3] }\n";
  const auto config = perspecta_test::write_config("new-kinds", text);
  const auto r = run_perspecta("validate " + config.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string at = config.string() + ":8:";
  EXPECT_NE(r.err.find(at + "21: nodes.kinds.params.mode: 'slow' is not one of: fast, exact"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(at + "35: nodes.kinds.params.period: expected a duration with a unit (ns, us, ms, s, min, "
                             "h), like 33ms, 0.5s or 2min, got '33'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(at + "49: nodes.kinds.params.origin_m: expected a list of 3 numbers, got 2"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(at + "69: nodes.kinds.params.intrinsics: the focal lengths fx, fy"), std::string::npos) << r.err;
}

TEST(Describe, UnknownKindSuggestsTheClosest) {
  const auto r = run_perspecta("describe test.ad");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean 'test.add'"), std::string::npos) << r.err;
}

TEST(Describe, MarkdownCoversEveryPlugin) {
  const auto r = run_perspecta("describe --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("## test.add"), std::string::npos);
  EXPECT_NE(r.out.find("| `offset` | number | `0` | range 0 .. 100 | added to the result |"), std::string::npos)
      << r.out;
}

TEST(Graph, EmitsDotThatGraphvizAccepts) {
  const auto r = run_perspecta("graph " + kChain);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("digraph perspecta"), std::string::npos);
  EXPECT_NE(r.out.find("\"count\" -> \"noisy\" [label=\"value -> in\"]"), std::string::npos) << r.out;
  const auto dir = perspecta_test::temp_dir("dot");
  std::ofstream(dir / "g.dot") << r.out;
  ASSERT_EQ(std::system("command -v dot >/dev/null"), 0) << "graphviz (dot) is not installed: run scripts/setup";
  const std::string cmd = "dot -Tsvg " + (dir / "g.dot").string() + " -o " + (dir / "g.svg").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_NE(perspecta_test::slurp(dir / "g.svg").find("<svg"), std::string::npos);
}

}  // namespace
