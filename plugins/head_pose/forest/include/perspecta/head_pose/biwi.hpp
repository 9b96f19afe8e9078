// The Biwi Kinect Head Pose frames shipped with the release
// (../shared/data/fanelli-forest/biwi-frames, formats in ../shared/data/README.md) in the
// forest's units: sensor.biwi's reader (perspecta/sensors/biwi_reader.hpp, library
// biwi_algo, which a target including this header links), its pose as a ReleasePose.
#pragma once

#include <filesystem>

#include "perspecta/geometry.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/image.hpp"
#include "perspecta/sensors/biwi_reader.hpp"

namespace perspecta::head_pose {

// Compressed Biwi depth (`*_depth.bin`) -> depth image in metres (0 = invalid).
inline DepthImage read_biwi_depth(const std::filesystem::path& file) {
  return sensors::biwi_depth_to_metres(sensors::read_biwi_depth_mm(file));
}

// `*_pose.bin`: head centre (mm, optical) and pitch, yaw, roll (degrees).
inline ReleasePose read_biwi_pose(const std::filesystem::path& file) {
  const sensors::BiwiPose b = sensors::read_biwi_pose(file);
  return ReleasePose{b.centre_mm_optical, b.pitch_deg, b.yaw_deg, b.roll_deg};
}

// `depth.cal`: intrinsics of the depth camera.
using sensors::read_biwi_calibration;

}  // namespace perspecta::head_pose
