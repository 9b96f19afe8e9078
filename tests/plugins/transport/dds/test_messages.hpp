// Deterministic messages for the DDS tests, the peer program and the benchmark.
#pragma once

#include <cmath>
#include <memory>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::dds::testing {

// The pixels of test frame `index`: one of 8 patterns (made once: the peers must keep 30 Hz
// on a loaded machine), so frames next to each other differ in every pixel.
inline std::shared_ptr<const RgbdFrame> test_pattern(std::int64_t index, int w, int h) {
  static std::shared_ptr<const RgbdFrame> cache[8];
  const int p = int(index % 8);
  if (cache[p] && cache[p]->rgb.width == w && cache[p]->rgb.height == h) return cache[p];
  auto f = std::make_shared<RgbdFrame>();
  f->rgb = ColorImage(w, h);
  f->depth = DepthImage(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c) f->rgb.at(u, v, c) = std::uint8_t((u * (c + 1) + v * 3 + p * 7) & 0xff);
      f->depth.at(u, v) = (u + v + p) % 97 == 0 ? 0.f : 0.5f + float((u * 13 + v * 7 + p) % 4000) * 1e-3f;
    }
  cache[p] = f;
  return f;
}

// A 640x480 RGB-D frame: pattern index % 8, with index, stamp and poses of its own.
inline std::shared_ptr<RgbdFrame> test_frame(std::int64_t index, int w = 640, int h = 480) {
  auto f = std::make_shared<RgbdFrame>(*test_pattern(index, w, h));
  f->index = index;
  f->stamp = 1700000000.0 + double(index) / 30.0;
  f->sequence = 2;
  f->intrinsics = Intrinsics{525.0, 526.5, 319.5, 239.5, w, h};
  f->T_R_K = camera_mount(0.575, deg2rad(26.0), 0.05, 0.01 * double(index));
  f->has_world_pose = true;
  f->T_W_R = pose_from_ypr({1.0 + 0.01 * double(index), -2.0, 0.0}, 0.3, 0.0, 0.0);
  f->source = "test_frame";
  return f;
}

}  // namespace perspecta::dds::testing
