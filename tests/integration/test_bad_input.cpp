// Issue 11, bad input over the whole graph: the markerless demo (configs/perspective_taking.yaml,
// copied with tests/support/config_copy.hpp) on frames with no floor, no table, no person or
// an empty cloud. Each gives empty results with a clear message in the metrics (node
// `objects`: empty_cloud / no_table; `extrinsics`: no_floor; `evaluate`: no_heads /
// no_objects), never a crash or a stale P.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../core/cli_runner.hpp"
#include "../support/config_copy.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const fs::path kConfigs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
const fs::path kScenes = fs::path(PERSPECTA_SOURCE_DIR) / "tests" / "integration" / "scenes";

struct DemoRun {
  int exit_code = -1;
  std::string log;
  // metric[node][name][frame index] (the per-frame lines; final lines are left out).
  std::map<std::string, std::map<std::string, std::map<std::int64_t, double>>> metric;
  std::vector<nlohmann::json> perception;   // P per frame
  std::string objects_log;                  // what objects.tabletop said
};

// The demo graph without its variants on `scene` (tests/integration/scenes/<scene>.yaml).
DemoRun run_demo_on(const std::string& scene, int frames) {
  const fs::path dir = perspecta_test::temp_dir("bad-input-" + scene);
  YAML::Node cfg = YAML::LoadFile((kConfigs / "perspective_taking.yaml").string());
  cfg.remove("variants");
  perspecta::testing::absolutise_parent_paths(cfg["nodes"], kConfigs);
  cfg["nodes"]["camera"]["params"]["scene"] = (kScenes / (scene + ".yaml")).string();
  cfg["nodes"]["camera"]["params"]["frames"] = frames;
  const fs::path config = dir / "demo.yaml";
  std::ofstream(config) << YAML::Dump(cfg) << "\n";
  const auto r = run_perspecta("run " + config.string() + " --quiet --out " + (dir / "run").string(), false);
  DemoRun out;
  out.exit_code = r.exit_code;
  out.log = r.out + r.err;
  std::istringstream m(slurp(dir / "run" / "metrics.jsonl"));
  for (std::string line; std::getline(m, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.value("final", false)) continue;
    const double v = j["value"].is_null() ? std::nan("") : j["value"].get<double>();
    out.metric[j["node"].get<std::string>()][j["metric"].get<std::string>()][j.value("tick", std::int64_t(-1))] = v;
  }
  std::istringstream p(slurp(dir / "run" / "perception" / "perception.jsonl"));
  for (std::string line; std::getline(p, line);) out.perception.push_back(nlohmann::json::parse(line));
  fs::remove_all(dir);
  return out;
}

double at(const DemoRun& r, const std::string& node, const std::string& name, std::int64_t frame) {
  const auto n = r.metric.find(node);
  if (n == r.metric.end()) return std::nan("");
  const auto k = n->second.find(name);
  if (k == n->second.end()) return std::nan("");
  const auto f = k->second.find(frame);
  return f == k->second.end() ? std::nan("") : f->second;
}

// Every per-frame metric in `expected` has its value on frames [from, to).
struct Expected {
  const char* node;
  const char* metric;
  double value;
};
void expect_on_frames(const DemoRun& r, std::int64_t from, std::int64_t to, std::initializer_list<Expected> expected) {
  for (std::int64_t k = from; k < to; ++k)
    for (const Expected& e : expected) EXPECT_EQ(at(r, e.node, e.metric, k), e.value) << e.node << "." << e.metric << ", frame " << k;
}

// P of frames [from, to): `heads` rows (-1: any) and `objects` columns (-1: any).
void expect_p_size(const DemoRun& r, std::size_t from, std::size_t to, int heads, int objects) {
  for (std::size_t k = from; k < to; ++k) {
    if (heads >= 0) EXPECT_EQ(r.perception[k]["heads"].get<int>(), heads) << "frame " << k;
    if (objects >= 0) EXPECT_EQ(r.perception[k]["objects"].get<int>(), objects) << "frame " << k;
  }
}

}  // namespace

TEST(BadInput, EmptyCloudGivesEmptyResultsAndSaysWhy) {
  const DemoRun r = run_demo_on("bad_input_empty", 3);
  ASSERT_EQ(r.exit_code, 0) << r.log;
  ASSERT_EQ(r.perception.size(), 3u) << r.log;
  expect_on_frames(r, 0, 3,
                   {{"objects", "empty_cloud", 1.0}, {"objects", "objects", 0.0}, {"extrinsics", "no_floor", 1.0},
                    {"evaluate", "no_heads", 1.0}, {"evaluate", "no_objects", 1.0}});
  expect_p_size(r, 0, 3, 0, 0);
  EXPECT_NE(r.log.find("the cloud is empty"), std::string::npos) << r.log;
}

TEST(BadInput, NoTableGivesNoObjectsAndSaysWhy) {
  const DemoRun r = run_demo_on("bad_input_no_table", 3);
  ASSERT_EQ(r.exit_code, 0) << r.log;
  ASSERT_EQ(r.perception.size(), 3u) << r.log;
  expect_on_frames(r, 0, 3,
                   {{"objects", "no_table", 1.0}, {"objects", "empty_cloud", 0.0}, {"objects", "objects", 0.0},
                    {"evaluate", "no_objects", 1.0}});
  expect_p_size(r, 0, 3, -1, 0);
  EXPECT_NE(r.log.find("no table"), std::string::npos) << r.log;
}

TEST(BadInput, NoPersonGivesNoHeadsAndAnEmptyP) {
  const DemoRun r = run_demo_on("bad_input_no_person", 3);
  ASSERT_EQ(r.exit_code, 0) << r.log;
  ASSERT_EQ(r.perception.size(), 3u) << r.log;
  // No head, so P is empty; the table and its two objects are still found.
  expect_on_frames(r, 0, 3,
                   {{"evaluate", "no_heads", 1.0}, {"objects", "no_table", 0.0}, {"evaluate", "found_objects", 2.0},
                    {"evaluate", "spurious_objects", 0.0}});
  expect_p_size(r, 0, 3, 0, -1);
}

TEST(BadInput, NoFloorKeepsTheRoughMountingAndSaysSo) {
  const DemoRun r = run_demo_on("bad_input_no_floor", 3);
  ASSERT_EQ(r.exit_code, 0) << r.log;
  ASSERT_EQ(r.perception.size(), 3u) << r.log;
  // The rough mounting is the scene's: the table, its objects and the person are found.
  expect_on_frames(r, 0, 3,
                   {{"extrinsics", "no_floor", 1.0}, {"objects", "no_table", 0.0}, {"evaluate", "found_objects", 2.0},
                    {"evaluate", "found_heads", 1.0}});
}

TEST(BadInput, TurningAwayEmptiesPInsteadOfKeepingTheLastOne) {
  const DemoRun r = run_demo_on("bad_input_turn_away", 6);
  ASSERT_EQ(r.exit_code, 0) << r.log;
  ASSERT_EQ(r.perception.size(), 6u) << r.log;
  // Frames 0-1: the person and the three objects; frames 3-5: floor and wall only.
  expect_p_size(r, 0, 2, 1, 3);
  expect_p_size(r, 3, 6, 0, 0);
  expect_on_frames(r, 3, 6, {{"objects", "no_table", 1.0}, {"evaluate", "no_heads", 1.0}, {"evaluate", "no_objects", 1.0}});
}
