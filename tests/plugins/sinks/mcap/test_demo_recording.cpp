// The demo (configs/perspective_taking.yaml) recorded by sink.mcap through `perspecta run`;
// every Foxglove message validated against @foxglove/schemas' JSON schemas.
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../support/config_copy.hpp"
#include "../../../support/node_client.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

// The demo graph without its variants, with a sink.mcap node recording it to `file`.
fs::path demo_config_with_mcap_sink(const fs::path& dir, const fs::path& file, int frames) {
  const fs::path configs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
  YAML::Node cfg = YAML::LoadFile((configs / "perspective_taking.yaml").string());
  cfg.remove("variants");
  perspecta::testing::absolutise_parent_paths(cfg["nodes"], configs);
  cfg["nodes"]["camera"]["params"]["scene"] = (configs / "scenes" / "two_people_table.yaml").string();
  cfg["nodes"]["camera"]["params"]["frames"] = frames;
  YAML::Node sink;
  sink["plugin"] = "sink.mcap";
  sink["inputs"]["frame"] = "camera.frame";
  sink["inputs"]["cloud"] = "camera.cloud";
  sink["inputs"]["heads"] = "heads.heads";
  sink["inputs"]["objects"] = "objects.objects";
  sink["inputs"]["visibility"] = "visibility.visibility";
  sink["inputs"]["views"] = "views.views";
  sink["inputs"]["perception"] = "perception.perception";
  sink["inputs"]["metrics"] = "evaluate.metrics";
  sink["inputs"]["metrics2"] = "objects.metrics";
  sink["params"]["path"] = file.string();
  cfg["nodes"]["mcap"] = sink;
  const fs::path out = dir / "demo_mcap.yaml";
  std::ofstream(out) << YAML::Dump(cfg) << "\n";
  return out;
}

}  // namespace

TEST(McapSinkDemo, EveryMessageOfTheDemoRecordingValidates) {
  PERSPECTA_REQUIRE_NODE_PACKAGE("@foxglove/schemas");
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-mcap", "demo");
  fs::create_directories(dir);
  const fs::path file = dir / "demo.mcap";
  const fs::path config = demo_config_with_mcap_sink(dir, file, 3);
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta run " + config.string() + " --out " +
                          (dir / "run").string() + " --quiet > " + (dir / "run.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(dir / "run.log").rdbuf();
  const fs::path report = dir / "report.json";
  EXPECT_EQ(perspecta::testing::run_node("foxglove_validate.mjs", file.string() + " " + report.string()), 0);
  std::ifstream in(report);
  const auto r = nlohmann::json::parse(in);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  // 3 ticks: rgb, depth, calibration, tf, cloud, scene, P, two metrics, two rendered views.
  for (const char* topic : {"/camera/rgb", "/camera/depth", "/camera/calibration", "/tf", "/cloud", "/scene",
                            "/perception", "/metrics", "/metrics2"}) {
    EXPECT_TRUE(r["topics"].contains(topic)) << topic << " in " << r["topics"].dump();
  }
  int views = 0;
  for (auto it = r["topics"].begin(); it != r["topics"].end(); ++it) views += it.key().rfind("/views/", 0) == 0;
  EXPECT_EQ(views, 2);  // the scene's two people
  EXPECT_EQ(r["validated"]["foxglove.SceneUpdate"], 3);
  EXPECT_EQ(r["validated"]["foxglove.RawImage"], 3 * 4);
}
