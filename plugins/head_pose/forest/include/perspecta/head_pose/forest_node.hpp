// head_pose.forest: the release's estimation procedure on any forest (release trees or
// the project's own), heads reported in the camera body frame K (paper A §III-D-1).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/roles/head_pose_estimator.hpp"

namespace perspecta::head_pose {

class ForestHeadPoseNode final : public HeadPoseEstimator {
 public:
  void configure(Spec& s) override;
  void open(Context&) override;
  HeadPoses estimate(const RgbdFrame& frame, const HeadPositions* skeleton) override;

  const ForestEstimator& estimator() const { return *estimator_; }
  // What the parameters bound: what the estimator is made with at open.
  const EstimatorParams& options() const { return params_; }

 private:
  std::string forest_path_;
  int trees_ = 0;
  EstimatorParams params_;   // bound in configure (defaults: the struct's)
  std::vector<double> nose_offset_;
  Eigen::Vector3d nose_H_ = default_nose_offset_H();
  std::unique_ptr<ForestEstimator> estimator_;
};

}  // namespace perspecta::head_pose
