#include "perspecta/head_pose/forest_node.hpp"

#include <filesystem>

#include "perspecta/head_pose/forest_cache.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

void ForestHeadPoseNode::configure(Spec& s) {
  s.describe(
      "Head detection and pose from depth with Fanelli et al.'s random regression forest, estimated as the "
      "DAGM 2011 release does (patch votes, greedy grouping, mean shift). Reads the release's trees (a folder "
      "of treeNNN.bin) or the project's .forest files. Heads are reported in the camera body frame K with the "
      "nose-tip frame H placed at `nose_offset_m` from the estimated head centre.");
  s.param(forest_path_, "forest",
          "forest: a .forest file, a release tree folder (tree000.bin ...); empty = the committed "
          "models/heads.forest",
          "")
      .input_path();
  s.param(trees_, "trees", "use only the first N trees (0 = all)", 0).range(0, 1000);
  EstimatorParams& o = params_;
  const EstimatorParams d;
  s.param(o.stride, "stride", "patch grid step in pixels", d.stride).range(1, 64);
  s.param(o.max_variance, "max_variance", "leaves with a larger offset variance (mm^2) do not vote",
          d.max_variance)
      .range(0, 1e9);
  s.param(o.prob_threshold, "prob_threshold", "leaves with a smaller head probability do not vote",
          d.prob_threshold)
      .range(0, 1);
  s.param(o.larger_radius_ratio, "larger_radius_ratio", "vote grouping radius = 236.4 mm / ratio",
          d.larger_radius_ratio)
      .range(0.1, 100);
  s.param(o.smaller_radius_ratio, "smaller_radius_ratio", "mean-shift radius = 236.4 mm / ratio",
          d.smaller_radius_ratio)
      .range(0.1, 100);
  s.param(o.head_threshold, "head_threshold", "votes a head needs = head_threshold * trees / stride^2",
          d.head_threshold)
      .range(0, 1e9);
  s.param(o.max_distance_m, "max_distance_m", "depth beyond this distance is ignored (release: 1.3 m)",
          d.max_distance_m)
      .range(0.1, 20);
  s.param(o.suppress_duplicates, "suppress_duplicates",
          "drop a head closer than the grouping radius to one with more votes", d.suppress_duplicates);
  s.param(o.angle_weight_floor_deg, "angle_weight_floor_deg",
          "a vote's angles weigh 1 / (s^2 + floor^2), s = its leaf's pitch-yaw spread (forests that store "
          "spreads, file version 2); 0 = every vote weighs 1; -1 = the forest file's setting",
          d.angle_weight_floor_deg)
      .range(-1, 180);
  s.param(o.max_angle_spread_deg, "max_angle_spread_deg",
          "votes of leaves with a larger pitch-yaw spread (deg) do not vote on the angles (forests that store "
          "spreads); 0 = none left out; -1 = the forest file's setting",
          d.max_angle_spread_deg)
      .range(-1, 180);
  s.param(o.angle_mode_radius_deg, "angle_mode_radius_deg",
          "head angles = the mode of the votes' angles (mean shift, this radius in degrees); 0 = their mean (the "
          "release); -1 = the forest file's setting (the release's trees and version 1 files: 0)",
          d.angle_mode_radius_deg)
      .range(-1, 180);
  s.param(o.calibrate, "calibrate",
          "apply the pitch / yaw calibration the forest file holds (fitted by the trainer on its held-out renders)",
          d.calibrate);
  s.param(nose_offset_, "nose_offset_m",
          "nose tip relative to the head centre in head axes (forward, left, up), metres; empty = the offset the "
          "forest file records (trained forests: their heads' mean), else the one measured on the Biwi frames "
          "(0.064, 0, 0.005)",
          std::vector<double>{})
      .range(-0.5, 0.5);
}

void ForestHeadPoseNode::open(Context&) {
  const std::filesystem::path path = forest_path_.empty() ? default_forest_path() : std::filesystem::path(forest_path_);
  estimator_ = std::make_unique<ForestEstimator>(shared_forest(path, trees_), params_);
  if (nose_offset_.size() == 3) {
    nose_H_ = Eigen::Vector3d(nose_offset_[0], nose_offset_[1], nose_offset_[2]);
  } else if (!nose_offset_.empty()) {
    throw InvalidInput("nose_offset_m: expected 3 values (forward, left, up) or none, got " +
                       std::to_string(nose_offset_.size()));
  } else {
    nose_H_ = forest_nose_offset(estimator_->forest()).value_or(default_nose_offset_H());
  }
}

HeadPoses ForestHeadPoseNode::estimate(const RgbdFrame& frame, const HeadPositions*) {
  HeadPoses out;
  const std::vector<ForestHead> heads = estimator_->estimate(frame.depth, frame.intrinsics);
  for (std::size_t i = 0; i < heads.size(); ++i) {
    HeadPose h = head_pose_from_release(heads[i].pose, nose_H_);
    h.id = int(i);
    h.confidence = heads[i].votes;
    out.heads.push_back(h);
  }
  return out;
}

}  // namespace perspecta::head_pose
