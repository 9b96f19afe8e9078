// sensor_msgs/msg/Image and CameraInfo (decoded CDR values) to perspecta images and intrinsics.
#pragma once

#include <string>

#include "perspecta/cdr/value.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/image.hpp"

namespace perspecta::sensors {

// rgb8, bgr8 and mono8 to BGR. Throws InvalidInput naming `what` (topic) and the encoding.
ColorImage color_from_ros(const cdr::Value& image, const std::string& what);
// 16UC1 (units of `depth_scale_m` metres, 0.001 in ROS) and 32FC1 (metres; NaN / inf -> 0).
DepthImage depth_from_ros(const cdr::Value& image, double depth_scale_m, const std::string& what);
// fx, fy, cx, cy from K; width and height from the message.
Intrinsics intrinsics_from_ros(const cdr::Value& camera_info, const std::string& what);
// header.stamp in seconds.
double stamp_of(const cdr::Value& message);

}  // namespace perspecta::sensors
