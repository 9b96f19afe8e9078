// A DDS sample in memory we own, kept while the reader waits for the message's other parts,
// with the storage its pixels may be deserialised into (receiving without a copy: see
// image_encoding.hpp, prime_color / prime_depth).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <dds/dds.h>

namespace perspecta::dds {

// Storage for one sensor_msgs/msg/Image's pixels that a perspecta image can take over: Cyclone
// deserialises the `data` sequence into it when the sample points there (and `taken` says the
// image did take it over).
struct PixelBuffer {
  std::vector<std::uint8_t> bytes;   // colour (bgr8 / rgb8)
  std::vector<float> floats;         // depth (32FC1 in place, 16UC1 widened in place)
  bool taken = false;
  bool recycled = false;             // the storage of an earlier message (BridgeReader's pool)
};

// The size of a received image's pixel data: what the next sample of its part is primed for.
struct PixelSize {
  std::size_t bytes = 0;    // of the `data` sequence (step * height)
  std::size_t pixels = 0;   // width * height
};

class OwnedSample {
 public:
  explicit OwnedSample(const dds_topic_descriptor_t* d);
  ~OwnedSample();
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  void* get() const { return p_; }
  PixelBuffer& pixels() { return pixels_; }
  // When dds_take filled it (steady clock, seconds): how long a part waited for its partners.
  void set_taken_s(double t) { taken_s_ = t; }
  double taken_s() const { return taken_s_; }
  const PixelBuffer& pixels() const { return pixels_; }

 private:
  const dds_topic_descriptor_t* d_;
  void* p_;
  double taken_s_ = 0;
  PixelBuffer pixels_;   // destroyed after the sample: a primed sequence never owns it (_release false)
};

}  // namespace perspecta::dds
