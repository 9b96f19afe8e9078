// A head-pose forest judged where it is used: head_pose.normalise around head_pose.forest on
// a synthetic scene seen from the robot's camera (noise on), with the robot moved so that
// the scene's first person stands at each distance, scored by eval.head_pose's pairing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/ab/descriptive.hpp"
#include "perspecta/params.hpp"

namespace perspecta::head_pose {

struct SceneEvaluationOptions {
  std::filesystem::path scene;                   // a synthetic_world scene file
  std::filesystem::path forest;                  // empty = the committed models/heads.forest
  ParamTable forest_params;                      // further parameters of the inner head_pose.forest
  std::vector<double> distances_m = {1.0, 1.5, 2.0, 2.5};   // first person's x in R
  int frame_step = 1;                            // every n-th frame of the scene
  std::uint64_t seed = 1;                        // sensor noise and skeleton noise
  std::string mode = "robot_frame";              // head_pose.normalise mode
  double radius_m = 0.25;                        // detection radius (eval.head_pose)
  bool smooth = false;                           // score head_pose.smooth's output (defaults) instead
};

struct DistanceBand {
  double distance_m = 0;
  int truths = 0, detected = 0, false_positives = 0;
  ab::Descriptive angle_deg, yaw_deg, pitch_deg, position_mm;   // over the detected heads
  double detection() const { return truths ? double(detected) / truths : 0.0; }
};

// One band per distance. Needs the scene's MakeHuman data when its heads use it.
std::vector<DistanceBand> evaluate_on_scene(const SceneEvaluationOptions& options);

// Markdown table of the bands (one row each).
std::string bands_table(const std::string& scene_name, const std::vector<DistanceBand>& bands);

}  // namespace perspecta::head_pose
