// sensor_msgs/msg/Image <-> perspecta images: rgb8 / bgr8 colour, 16UC1 (mm) / 32FC1 (m) depth.
#pragma once

#include <string>

#include "perspecta/dds/borrow.hpp"
#include "perspecta/image.hpp"
#include "ros2_msgs.h"

namespace perspecta::dds {

// bgr8 and 32FC1 borrow the image's pixels; rgb8 and 16UC1 convert into the arena.
void fill_color(sensor_msgs_msg_dds__Image_& out, const ColorImage& img, const std::string& encoding, Arena& arena);
void fill_depth(sensor_msgs_msg_dds__Image_& out, const DepthImage& img, const std::string& encoding, Arena& arena);

// Throw InvalidInput naming `topic` for an unknown encoding or a size that does not add up.
ColorImage read_color(const sensor_msgs_msg_dds__Image_& in, const std::string& topic);
DepthImage read_depth(const sensor_msgs_msg_dds__Image_& in, const std::string& topic);

}  // namespace perspecta::dds
