// sensor_msgs/msg/Image <-> perspecta images: rgb8 / bgr8 colour, 16UC1 (mm) / 32FC1 (m) depth.
#pragma once

#include <string>

#include "perspecta/dds/borrow.hpp"
#include "perspecta/dds/owned_sample.hpp"
#include "perspecta/image.hpp"
#include "ros2_msgs.h"

namespace perspecta::dds {

// bgr8 and 32FC1 borrow the image's pixels; rgb8 and 16UC1 convert into the arena.
void fill_color(sensor_msgs_msg_dds__Image_& out, const ColorImage& img, const std::string& encoding, Arena& arena);
void fill_depth(sensor_msgs_msg_dds__Image_& out, const DepthImage& img, const std::string& encoding, Arena& arena);

// Receiving without a copy: points `s.data` at `b` (bytes for colour, floats for depth) with room
// for an image of size `last` and _release false, so that Cyclone deserialises the pixels into `b`
// (it does when they fit; a larger image gets a buffer of Cyclone's, read with one copy).
void prime_color(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last);
void prime_depth(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last);
PixelSize pixel_size(const sensor_msgs_msg_dds__Image_& s);

// Throw InvalidInput naming `topic` for an unknown encoding or a size that does not add up.
// With `b`, pixels deserialised into it are taken over (rows packed, rgb8 swapped, 16UC1 widened
// and invalid depth zeroed in place; `b->taken` set) instead of copied.
ColorImage read_color(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b = nullptr);
DepthImage read_depth(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b = nullptr);

}  // namespace perspecta::dds
