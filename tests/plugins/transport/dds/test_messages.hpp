// Deterministic messages for the DDS tests, the peer program and the benchmark.
#pragma once

#include <cmath>
#include <memory>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::dds::testing {

// A 640x480 RGB-D frame whose every pixel depends on `index` (so a mix-up shows).
inline std::shared_ptr<RgbdFrame> test_frame(std::int64_t index, int w = 640, int h = 480) {
  auto f = std::make_shared<RgbdFrame>();
  f->index = index;
  f->stamp = 1700000000.0 + double(index) / 30.0;
  f->sequence = 2;
  f->rgb = ColorImage(w, h);
  f->depth = DepthImage(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c) f->rgb.at(u, v, c) = std::uint8_t((u * (c + 1) + v * 3 + index * 7) & 0xff);
      f->depth.at(u, v) = (u + v + index) % 97 == 0 ? 0.f : 0.5f + float((u * 13 + v * 7 + index) % 4000) * 1e-3f;
    }
  f->intrinsics = Intrinsics{525.0, 526.5, 319.5, 239.5, w, h};
  f->T_R_K = camera_mount(0.575, deg2rad(26.0), 0.05, 0.01 * double(index));
  f->has_world_pose = true;
  f->T_W_R = pose_from_ypr({1.0 + 0.01 * double(index), -2.0, 0.0}, 0.3, 0.0, 0.0);
  f->source = "test_frame";
  return f;
}

}  // namespace perspecta::dds::testing
