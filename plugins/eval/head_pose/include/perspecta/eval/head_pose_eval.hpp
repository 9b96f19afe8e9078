// eval.head_pose: estimated head poses against ground truth (a synthetic scene's SceneTruth
// or a reader's truth HeadPoses), per frame.
//
// Each true head is paired with the nearest unpaired estimated head whose centre lies
// within `radius_m` of the true centre (greedy, nearest pairs first). Errors of a pair:
// - position: distance of the head centres (mm); nose: distance of the nose tips (mm)
//   (centres are defined differently by different head models, the nose tip is the paper's
//   head position h_j);
// - yaw, pitch, roll: |difference| of the Eq. 10 angles of the head frames in the robot
//   frame R (yaw = horizontal angle about R's vertical, pitch = vertical angle);
//   yaw_signed: estimated minus true yaw (a centre bias shows as a sign that follows the
//   true yaw);
// - angle: the rotation angle between the two head frames (deg).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/roles/evaluator.hpp"

namespace perspecta::eval {

struct HeadPoseError {
  int truth_index = 0;
  int estimate_index = -1;          // -1: not detected
  double position_mm = 0, nose_mm = 0;
  double yaw_deg = 0, pitch_deg = 0, roll_deg = 0, yaw_signed_deg = 0, angle_deg = 0;
  bool detected() const { return estimate_index >= 0; }
};

// Pairs and compares; one entry per true head. T_R_K of each message maps its heads into R.
std::vector<HeadPoseError> compare_head_poses(const HeadPoses& estimate, const HeadPoses& truth, double radius_m);

// Per-frame metrics: detection (share of true heads detected), false_positives (estimated
// heads left unpaired), and the errors' means over the detected heads (NaN when none);
// with `per_head`, also head<id>.<metric> for every true head.
Metrics head_pose_metrics(const std::vector<HeadPoseError>& errors, const HeadPoses& estimate, const HeadPoses& truth,
                          bool per_head);

// Paper A Fig. 8, horizontal error of spatial perspective taking: of the objects whose
// label starts with `prefix`, the one the true head looks at (nearest the true gaze, the x
// axis of the true H_j in R); its |azimuth| (Eq. 13) in the estimated head frame (Eq. 14).
// NaN when no object carries the prefix.
double focal_horizontal_error_deg(const HeadPose& estimate, const Eigen::Isometry3d& est_T_R_K, const HeadPose& truth,
                                  const Eigen::Isometry3d& truth_T_R_K, const Objects& objects,
                                  const std::string& prefix);

class HeadPoseEvaluator : public Evaluator {
 public:
  HeadPoseEvaluator() : Evaluator("per-frame metrics") {}

 protected:
  void configure(Spec& s) override;
  std::optional<Metrics> evaluate(Context& c) override;
  std::optional<Metrics> final_metrics(Context& c) override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  double radius_m_{};
  bool per_head_{};
  std::string focal_prefix_;
  std::int64_t truths_ = 0, detected_ = 0, false_positives_ = 0;
  double sum_position_ = 0, sum_yaw_ = 0, sum_pitch_ = 0, sum_angle_ = 0;
};

}  // namespace perspecta::eval
