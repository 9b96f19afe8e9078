// The demo (configs/perspective_taking.yaml) recorded by sink.mcap through `perspecta run`;
// every Foxglove message validated against @foxglove/schemas' JSON schemas.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../support/node_client.hpp"
#include "demo_configs.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;

TEST(McapSinkDemo, EveryMessageOfTheDemoRecordingValidates) {
  PERSPECTA_REQUIRE_NODE_PACKAGE("@foxglove/schemas");
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-mcap", "demo");
  fs::create_directories(dir);
  const fs::path file = dir / "demo.mcap";
  YAML::Node cfg = perspecta::testing::demo_graph(3);
  perspecta::testing::add_mcap_sink(cfg, file, "json");
  const std::string failure = perspecta::testing::run_graph(cfg, dir / "demo_mcap.yaml", dir / "run");
  ASSERT_TRUE(failure.empty()) << failure;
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
