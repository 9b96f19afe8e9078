// head_pose.normalise: wraps any head-pose estimator with the viewpoint normalisation of
// paper A §III-D-2 (frames P / P*, Eq. 1-4); see viewpoint_normaliser.hpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/head_pose/viewpoint_normaliser.hpp"
#include "perspecta/roles/head_pose_estimator.hpp"

namespace perspecta::head_pose {

class NormaliseNode final : public HeadPoseEstimator {
 public:
  void configure(Spec& s) override;
  void open(Context& c) override;
  HeadPoses estimate(const RgbdFrame& frame, const HeadPositions* skeleton) override;

  const ViewpointNormaliser& normaliser() const { return *normaliser_; }

 private:
  std::string inner_kind_;
  ParamTable inner_params_;
  std::string mode_, anchor_;
  double distance_m_ = 1.0;
  std::string axis_ = "robot_x";
  std::vector<double> origin_R_;
  double crop_radius_m_ = 0.6, accept_radius_m_ = 0.3;
  double min_head_height_m_ = -0.4, max_head_height_m_ = 1.5, max_range_m_ = 4.0;
  int max_anchors_ = 6;
  double virtual_focal_px_ = 575.816;
  std::vector<double> virtual_size_;
  int fill_holes_px_ = 2;
  // Copies of the inner estimator (one per thread the run may use, at most one per anchor):
  // the anchors' passes run in parallel, each copy on one thread at a time.
  std::vector<std::unique_ptr<EmbeddedNode>> inners_;
  std::unique_ptr<ViewpointNormaliser> normaliser_;
};

}  // namespace perspecta::head_pose
