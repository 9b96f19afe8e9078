// Head detection and pose estimation with a forest, as the DAGM 2011 release does it
// (procedure stated in ../shared/data/README.md, "fanelli-forest"):
//  1. depth in mm, pixels beyond max_distance invalid; integral images of depth and mask;
//  2. 80x80 patches on a `stride` grid inside the bounding box of valid pixels; a patch is
//     skipped when its centre has no depth or when at most 10% of its pixels are valid;
//  3. every tree's leaf votes when p_head >= prob_threshold and trace <= max_variance:
//     the 3D point under the patch centre plus the leaf's offset, with the leaf's angles;
//  4. votes are grouped greedily (at most max_clusters groups): a vote joins the first
//     group whose running mean lies within 236.4 mm / larger_radius_ratio;
//  5. groups with more than th = head_threshold * n_trees / stride^2 votes are refined by
//     mean shift (radius 236.4 mm / smaller_radius_ratio, at most 10 iterations, until the
//     mean moves less than 1 mm); groups that still hold at least th votes are heads,
//     each the mean of its votes (position and angles).
// One addition (documented deviation, on by default, `suppress_duplicates`): when two
// heads end closer than the grouping radius the one with fewer votes is dropped (the
// greedy grouping can split one head's votes into two groups).
//
// Against the forest's centre bias (docs/head_pose.md, "The centre bias"), for the angles
// only (detection and the head centre stay the release's):
//  6. a vote's angles count with weight 1 / (s^2 + angle_weight_floor_deg^2), s^2 the sum of
//     its leaf's pitch and yaw variances (forest file version 2), and votes of leaves with
//     s > max_angle_spread_deg are left out (all of them are kept when none is left);
//     off (weight 1) for forests without leaf spreads (version 1, the release's trees);
//  7. with angle_mode_radius_deg > 0, the angles are the mode of the votes' angles found by
//     weighted mean shift (flat kernel of that radius in (pitch, yaw, roll), from the
//     weighted mean, at most mean_shift_iterations, until it moves less than 0.1 deg)
//     instead of their weighted mean;
//  8. the forest's calibration (a linear map of the yaw and pitch relative to a frame facing
//     the camera, fitted by the trainer on its own held-out renders) is applied when the
//     file holds one and `calibrate` is on.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "perspecta/geometry.hpp"
#include "perspecta/head_pose/forest.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/image.hpp"

namespace perspecta::head_pose {

inline constexpr double kAverageFaceDiameterMm = 236.4;

struct EstimatorParams {
  int stride = 5;
  double max_variance = 800.0;        // mm^2, leaves with a larger trace do not vote
  double prob_threshold = 1.0;        // leaves with a smaller p_head do not vote
  double larger_radius_ratio = 1.6;   // grouping radius = 236.4 mm / ratio
  double smaller_radius_ratio = 5.0;  // mean-shift radius = 236.4 mm / ratio
  double head_threshold = 700.0;      // votes per head = head_threshold * n_trees / stride^2
  double max_distance_m = 1.3;        // depth beyond this is ignored (the release: 1.3 m)
  int max_clusters = 20;
  int mean_shift_iterations = 10;
  bool suppress_duplicates = true;
  // Steps 6-7; negative = the forest's own setting (Forest::estimation: what its calibration
  // was fitted with; the release's mean for version 1 files and the release's trees).
  double angle_weight_floor_deg = -1.0;   // 0 = unweighted (every vote weight 1)
  double max_angle_spread_deg = -1.0;     // 0 = no vote left out
  double angle_mode_radius_deg = -1.0;    // 0 = the (weighted) mean of the votes' angles
  bool calibrate = true;                  // step 8
};

struct Vote {
  Eigen::Vector3f centre_mm;    // optical frame
  Eigen::Vector3f angles_deg;   // pitch, yaw, roll
  float angle_spread_deg = 0.f; // sqrt(var pitch + var yaw) of the leaf, 0 when not stored
};

// Step 8 on one head (no change when the calibration is absent).
ReleasePose calibrated(const ReleasePose& pose, const AngleCalibration& c);

struct ForestHead {
  ReleasePose pose;
  int votes = 0;
};

class ForestEstimator {
 public:
  explicit ForestEstimator(std::shared_ptr<const Forest> forest, EstimatorParams params = {});

  // Heads in a depth image (metres, 0 = invalid), sorted by decreasing votes.
  // `all_votes`, when given, receives every vote cast (for inspection and plots).
  std::vector<ForestHead> estimate(const DepthImage& depth_m, const Intrinsics& K,
                                   std::vector<Vote>* all_votes = nullptr) const;

  // Step 1-3 on an image already in millimetres (row-major, 0 = invalid).
  std::vector<Vote> cast_votes(const std::vector<float>& depth_mm, const Intrinsics& K) const;
  // Step 4-8.
  std::vector<ForestHead> cluster_votes(const std::vector<Vote>& votes) const;
  // Steps 6-7: pitch, yaw, roll of a head from the votes `members`.
  Eigen::Vector3d head_angles(const std::vector<Vote>& votes, const std::vector<int>& members) const;

  // Minimum number of votes of a head for the current forest and stride.
  double vote_threshold() const;

  const Forest& forest() const { return *forest_; }
  const EstimatorParams& params() const { return params_; }

 private:
  std::shared_ptr<const Forest> forest_;
  EstimatorParams params_;
};

}  // namespace perspecta::head_pose
