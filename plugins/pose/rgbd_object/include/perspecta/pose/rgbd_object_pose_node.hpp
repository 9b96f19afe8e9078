// pose.rgbd_object: the tracked object's 6-D pose per frame (paper B §IV, Eq. 6-8).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/node.hpp"
#include "perspecta/pose/rgbd_object_pose.hpp"

namespace perspecta::pose {

class RgbdObjectPoseNode final : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

  // The pose message for one frame and track (shared with the tools).
  static ObjectPose to_pose(const RgbdFrame& frame, const ObjectTrack& track, const RgbdPoseResult& r);
  // The options the estimator runs with (after open): what the parameters bound.
  const RgbdPoseOptions& options() const { return options_; }

 private:
  RgbdPoseOptions options_;   // the parameters, bound in place (their defaults are the struct's)
  std::unique_ptr<RgbdObjectPoseEstimator> estimator_;
};

}  // namespace perspecta::pose
