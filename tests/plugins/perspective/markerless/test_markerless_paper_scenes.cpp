// Issue 11: the markerless demo graph (configs/perspective_taking.yaml: floor extrinsics,
// map, head_pose.normalise with the committed forest, objects.tabletop with the committed
// classifier, voxel traversal, left/right judge) on the paper's scenes, noise on, scored by
// eval.perception against the scene's truth. Each asserted level is one named constant:
// the measured figure less the stated margin. Re-measure with the command in its comment
// (the lead re-measures after merging a new head-pose forest).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "final_metrics.hpp"
#include "perspecta/data.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const fs::path kConfig = fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "perspective_taking.yaml";

struct SceneRun {
  std::map<std::string, double> final;   // eval.perception's whole-run figures
  std::vector<nlohmann::json> perception;   // P per frame
  std::string log;
};

// perspecta run configs/perspective_taking.yaml --set camera.scene=scenes/<scene>.yaml --frames <n> [--variant v]
SceneRun run_scene(const std::string& scene, int frames, const std::string& variant = "") {
  const auto dir = perspecta_test::temp_dir("markerless-" + scene + variant);
  std::string args = "run " + kConfig.string() + " --set camera.scene=scenes/" + scene + ".yaml --frames " +
                     std::to_string(frames) + " --quiet --out " + (dir / "run").string();
  if (!variant.empty()) args += " --variant " + variant;
  const auto r = run_perspecta(args, false);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  SceneRun out;
  out.log = r.out + r.err;
  out.final = perspecta_test::final_metrics(dir / "run");
  std::istringstream p(slurp(dir / "run" / "perception" / "perception.jsonl"));
  for (std::string line; std::getline(p, line);) out.perception.push_back(nlohmann::json::parse(line));
  fs::remove_all(dir);
  return out;
}

// Frames in which person 0's row of P puts each labelled object on the given side.
int frames_with_sides(const SceneRun& r, const std::map<std::string, std::string>& want) {
  int n = 0;
  for (const auto& f : r.perception) {
    if (f["heads"].get<int>() < 1) continue;
    std::map<std::string, std::string> seen;
    const auto& labels = f["object_labels"];
    for (std::size_t i = 0; i < labels.size(); ++i) seen[labels[i].get<std::string>()] = f["P"][0][i]["side"];
    bool ok = true;
    for (const auto& [label, side] : want) ok = ok && seen.count(label) && seen[label] == side;
    n += ok;
  }
  return n;
}

void print(const std::string& scene, const SceneRun& r) {
  std::printf("%s:", scene.c_str());
  for (const char* k : {"head_detection", "head_angle_error_deg", "head_yaw_error_deg", "object_recall",
                        "object_precision", "label_accuracy", "person_parts", "S_accuracy", "L_accuracy", "P_accuracy",
                        "central_recall"})
    std::printf(" %s %.3f", k, r.final.count(k) ? r.final.at(k) : NAN);
  std::printf("\n");
}

}  // namespace

// Measured (5 frames each) with
//   build/bin/perspecta run configs/perspective_taking.yaml --set camera.scene=scenes/<scene>.yaml --frames 5
// with session 4's models/heads.forest (run E's trees trained on normalised views, the mode of
// the angle votes and the trainer's calibration; 2026-12-22) and objects.tabletop of session 3:
// fig6a/b/c: heads 5/5 (angle error 5.7-6.0 deg, yaw 1.2-1.4 deg; run E's mean: 13.8-13.9,
// 1.2-1.3), objects 15/15 labelled right, S, L, P 15/15. fig7: heads 5/5 (5.1 deg, yaw 1.2 deg;
// run E's mean: 13.0, 1.3), no spurious head at the toy (the camera-view forest found one
// there; the person filter also ignores a head low over the table, person_min_head_height_m),
// objects 15/15, S, L, P 15/15.
constexpr double kFig6P = 1.0;
constexpr double kFig7P = 1.0;
constexpr double kFig7ObjectRecall = 1.0;

TEST(MarkerlessPaperScenes, Figure6ScenesGiveTheRightPerceptionMatrix) {
  for (const char* scene : {"fig6a_all_visible", "fig6b_one_hidden", "fig6c_two_hidden"}) {
    const SceneRun r = run_scene(scene, 5);
    print(scene, r);
    EXPECT_GE(r.final.at("P_accuracy"), kFig6P) << scene;
    EXPECT_EQ(r.final.at("head_detection"), 1.0) << scene;
    EXPECT_EQ(r.final.at("object_recall"), 1.0) << scene;
    EXPECT_EQ(r.final.at("label_accuracy"), 1.0) << scene;
  }
}

// Paper §VI-C with the estimated head: pen left, joystick central, clock right (all 5 frames).
TEST(MarkerlessPaperScenes, SectionVICHoldsWithTheEstimatedHead) {
  const SceneRun r = run_scene("fig6a_all_visible", 5);
  EXPECT_EQ(frames_with_sides(r, {{"pen", "left"}, {"joystick", "central"}, {"clock", "right"}}), 5);
}

TEST(MarkerlessPaperScenes, Figure7GivesTheRightPerceptionMatrix) {
  const SceneRun r = run_scene("fig7_left_centre_right", 5);
  print("fig7_left_centre_right", r);
  EXPECT_GE(r.final.at("P_accuracy"), kFig7P - 1e-9);
  EXPECT_GE(r.final.at("object_recall"), kFig7ObjectRecall - 1e-9);
  // What is found is placed and labelled right: joystick left, toy central, cup right.
  EXPECT_EQ(frames_with_sides(r, {{"joystick", "left"}, {"toy", "central"}, {"cup", "right"}}), 5);
}
