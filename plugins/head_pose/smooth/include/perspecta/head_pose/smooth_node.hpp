// head_pose.smooth: per-person smoothing of any head-pose estimator's output over time
// (HeadPoseSmoother: constant-velocity Kalman filter on centre and orientation, track ids
// kept across frames). A thin adapter; the filter is head_pose_smoother.hpp.
#pragma once

#include <memory>

#include "perspecta/head_pose/head_pose_smoother.hpp"
#include "perspecta/node.hpp"

namespace perspecta::head_pose {

class SmoothNode final : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context&) override;
  void process(Context& c) override;

  // What the smoother is made with at open: the parameters, bound in place (their defaults are
  // SmootherParams').
  const SmootherParams& options() const { return params_; }

 private:
  SmootherParams params_;
  std::unique_ptr<HeadPoseSmoother> smoother_;
};

}  // namespace perspecta::head_pose
