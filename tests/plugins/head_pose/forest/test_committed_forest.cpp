// The committed models/heads.forest (run E's trees of docs/head_pose.md, trained on normalised
// views, with session 4's angle estimation: mode of the votes and the trainer's calibration;
// issue 11's 6 deg is met except on Fig. 8 at 2.5 m, see the docs) behind head_pose.normalise
// (defaults: robot_frame, head-top anchors), from the robot's camera with Kinect-like noise, on the demo scene
// (parametric heads) and the Fig. 8 scene (MakeHuman heads), the robot moved so that the
// first person stands 1.0, 1.5, 2.0 and 2.5 m ahead. The figures of docs/head_pose.md,
// "The committed forest for normalised views", reproduced by
//   perspecta-train-forest --evaluate-scenes models/heads.forest --frame-step 6
// Frames and noise are fixed (seed 1): the run is deterministic, so the bounds are the
// measured values plus 0.3 deg (rounding and float differences between builds); the 95%
// confidence interval of each mean (Student's t over the heads, core/ab) is in the docs.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "perspecta/data.hpp"
#include "perspecta/head_pose/forest_io.hpp"
#include "scene_evaluation.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;
namespace fs = std::filesystem;

namespace {

struct Measured {
  double distance_m, mean_angle_deg, detection;
};

void check(const fs::path& scene, int frame_step, const std::vector<Measured>& measured) {
  SceneEvaluationOptions o;
  o.scene = scene;
  o.frame_step = frame_step;
  const std::vector<DistanceBand> bands = evaluate_on_scene(o);
  ASSERT_EQ(bands.size(), measured.size());
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const DistanceBand& b = bands[i];
    SCOPED_TRACE(scene.filename().string() + " at " + std::to_string(b.distance_m) + " m");
    EXPECT_DOUBLE_EQ(b.distance_m, measured[i].distance_m);
    EXPECT_GE(b.detection(), measured[i].detection);
    EXPECT_LE(b.angle_deg.mean, measured[i].mean_angle_deg + 0.3);
    EXPECT_EQ(b.false_positives, 0);
  }
}

const fs::path kScenes = fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "scenes";

}  // namespace

TEST(CommittedForest, DemoSceneParametricHeadsAtOneToTwoAndAHalfMetres) {
  // Measured 2026-12-22 (session 4): 30/30 heads per band (15 frames x 2 people), no false
  // positive (run E's mean of the votes: 18.30, 11.03, 9.33, 9.91).
  check(kScenes / "two_people_table.yaml", 6, {{1.0, 5.55, 1.0}, {1.5, 4.33, 1.0}, {2.0, 3.86, 1.0}, {2.5, 3.71, 1.0}});
}

TEST(CommittedForest, Fig8SceneMakeHumanHeadsAtOneToTwoAndAHalfMetres) {
  if (!fs::exists(data_path("makehuman") / "base.obj"))
    GTEST_SKIP() << "MakeHuman data missing: " << data_path("makehuman");
  // Measured 2026-12-22 (session 4): 10/10 heads per band, no false positive (run E's mean
  // of the votes: 6.50, 6.40, 6.34, 6.43).
  check(kScenes / "fig8_focal_points.yaml", 6, {{1.0, 4.85, 1.0}, {1.5, 4.46, 1.0}, {2.0, 5.00, 1.0}, {2.5, 6.12, 1.0}});
}

TEST(CommittedForest, HoldsItsCalibrationAndAngleEstimation) {
  // Version 2: the calibration fitted by the trainer on its own held-out renders and the angle
  // estimation it was fitted with (models/README.md), both read by head_pose.forest by default.
  const Forest f = read_forest(fs::path(PERSPECTA_SOURCE_DIR) / "models" / "heads.forest");
  EXPECT_EQ(f.trees.size(), 10u);
  EXPECT_TRUE(f.calibration.present);
  EXPECT_NEAR(f.calibration.pitch_gain, 2.460, 0.001);
  EXPECT_NEAR(f.calibration.yaw_gain, 1.161, 0.001);
  EXPECT_DOUBLE_EQ(f.estimation.mode_radius_deg, 20.0);
  EXPECT_NE(f.description.find("held-out training renders"), std::string::npos);
}
