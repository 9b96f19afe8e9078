// A nested plugin's parameters (ParamSpec::nested_params) are a typed table whose values keep
// their place in the config file (issue 14, step 1): the graph loader reports a bad nested value
// at its own file:line:column, and the table it hands to the node (for NodeHost::create_node)
// holds the values as written, each with that place, not text to be parsed again.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"
#include "perspecta/core/diagnostics.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "yaml_place.hpp"

namespace {

using namespace perspecta;
using perspecta_test::place_of;

// head_pose.normalise wraps head_pose.forest; its inner_params are the forest node's.
std::string config(const std::string& forest, const std::string& threshold) {
  return "perspecta: 1\n"
         "nodes:\n"
         "  frames:\n"
         "    plugin: test.frame_source\n"
         "  heads:\n"
         "    plugin: head_pose.normalise\n"
         "    inputs: { frame: frames.frame }\n"
         "    params:\n"
         "      inner_params:\n"
         "        forest: " + forest + "\n"
         "        head_threshold: " + threshold + "\n";
}

core::PluginRegistry registry() {
  core::PluginRegistry r;
  r.add_path(TEST_PLUGIN_DIR);
  for (const auto& p : core::PluginRegistry::default_search_path()) r.add_path(p);
  return r;
}

// The config with this head_threshold, written as g.yaml in a fresh folder beside a forest
// file (any readable file passes the forest parameter's check: nothing is run here).
struct Written {
  std::filesystem::path file;
  std::string text, forest;
};
Written write(const std::string& name, const std::string& threshold) {
  const auto dir = perspecta_test::temp_dir(name);
  Written w;
  w.forest = (dir / "x.forest").string();
  std::ofstream(w.forest) << "x\n";
  w.text = config(w.forest, threshold);
  w.file = dir / "g.yaml";
  std::ofstream(w.file) << w.text;
  return w;
}

TEST(NestedParams, ALoadedTableHoldsTypedValuesWithTheirPlaceInTheFile) {
  const Written w = write("nested-params-typed", "0.12345678901234567");
  auto reg = registry();
  core::Graph g = core::build_graph(core::load_graph_file(w.file), reg);
  const NodeInstance* heads = nullptr;
  for (const auto& n : g.nodes)
    if (n.name == "heads") heads = n.instance.get();
  ASSERT_TRUE(heads);
  const auto& table = std::get<ParamTable>(heads->resolved().at("inner_params"));
  ASSERT_TRUE(table.find("head_threshold") && table.find("forest"));
  const ParamTableEntry& t = *table.find("head_threshold");
  // A real with more digits than a formatted number keeps arrives bit for bit.
  EXPECT_EQ(std::get<double>(t.value), 0.12345678901234567);
  EXPECT_EQ(t.mark.origin, w.file.string());
  EXPECT_EQ(std::to_string(t.mark.line) + ":" + std::to_string(t.mark.column), place_of(w.text, "0.1234"));
  EXPECT_EQ(std::get<std::string>(table.find("forest")->value), w.forest);
}

TEST(NestedParams, ABadNestedValueIsReportedAtItsFileLineAndColumn) {
  const Written w = write("nested-params-bad", "lots");
  auto reg = registry();
  try {
    core::build_graph(core::load_graph_file(w.file), reg);
    ADD_FAILURE() << "a text for the nested head_threshold was accepted";
  } catch (const core::ConfigErrors& e) {
    EXPECT_NE(std::string(e.what()).find(w.file.string() + ":" + place_of(w.text, "lots") +
                                         ": nodes.heads.params.inner_params.head_threshold: expected a number, got "
                                         "'lots'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
