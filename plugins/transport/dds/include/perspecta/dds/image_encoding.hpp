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
// for an image of size `last` and _release false, so that Cyclone deserialises the pixels into `b`.
// A larger image does not fit: Cyclone 0.10 neither grows a sequence it does not own nor fails,
// it fills the room and skips the rest (dds_stream_read_seq), so a take must be checked with
// unprime_if_cut_short.
void prime_color(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last);
void prime_depth(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last);
PixelSize pixel_size(const sensor_msgs_msg_dds__Image_& s);
// After a take into primed storage: true when the image's pixels did not fit (its step * height
// is more than the room primed), with `s.data` detached from the storage (empty, not owned), so
// that deserialising the same sample again gives the pixels a buffer of Cyclone's (read with
// one copy; the storage is primed for the new size from the next take on).
bool unprime_if_cut_short(sensor_msgs_msg_dds__Image_& s, const PixelBuffer& b);

// Throw InvalidInput naming `topic` for an unknown encoding or a size that does not add up.
// With `b`, pixels deserialised into it are taken over (rows packed, rgb8 swapped, 16UC1 widened
// and invalid depth zeroed in place; `b->taken` set) instead of copied.
ColorImage read_color(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b = nullptr);
DepthImage read_depth(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b = nullptr);

}  // namespace perspecta::dds
