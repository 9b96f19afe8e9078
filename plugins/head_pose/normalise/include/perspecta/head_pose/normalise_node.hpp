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
  // The options the normaliser runs with (at open): what the parameters bound, with the
  // virtual camera made from virtual_focal_px and virtual_size.
  NormaliserParams options() const;

 private:
  std::string inner_kind_;
  ParamTable inner_params_;
  NormaliserParams params_;           // the parameters, bound in place (their defaults are the struct's)
  std::vector<double> virtual_size_;  // width, height of params_.virtual_K (options())
  // Copies of the inner estimator (one per thread the run may use, at most one per anchor):
  // the anchors' passes run in parallel, each copy on one thread at a time.
  std::vector<std::unique_ptr<EmbeddedNode>> inners_;
  std::unique_ptr<ViewpointNormaliser> normaliser_;
};

}  // namespace perspecta::head_pose
