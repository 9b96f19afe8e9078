// What every recording channel shares, whatever its encoding (Foxglove JSON, ROS 2 CDR): the
// split of a stamp into seconds and nanoseconds and the transforms of the frame tree.
//
// Frames: "W" world, "R" robot root, "K" camera body, "K_optical" (the image frame: x right,
// y down, z forward) and "H<id>" each person's head (nose tip, x along the gaze).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/messages.hpp"

namespace perspecta::sinks {

struct StampParts {
  std::int64_t sec = 0;
  std::uint32_t nsec = 0;
};
// A time in seconds as whole seconds and nanoseconds (negative or NaN times clamp to 0).
StampParts split_stamp(double seconds);

struct NamedTransform {
  std::string parent, child;
  Eigen::Isometry3d T_parent_child;  // child coordinates -> parent coordinates (ROS convention)
};
// R <- K, K <- K_optical, W <- R (when the frame has a world pose) and K <- H<id> per head.
std::vector<NamedTransform> recorded_transforms(const RgbdFrame* frame, const HeadPoses* heads);

}  // namespace perspecta::sinks
