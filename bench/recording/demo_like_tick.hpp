// A demo-like tick for the recording benchmarks: 640x480 colour and depth, the frame's full
// cloud (307 200 points with colours), calibration, TF, a scene with two heads, two objects and
// two lines of sight, and optionally two people's rendered views.
#pragma once

#include <memory>
#include <string>

#include "perspecta/geometry.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"

namespace perspecta::bench {

inline sinks::FoxgloveTick demo_like_tick(bool views = false) {
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = 1.0;
  f->rgb = ColorImage(640, 480, 0);
  for (std::size_t i = 0; i < f->rgb.data.size(); ++i) f->rgb.data[i] = static_cast<std::uint8_t>(i * 7);
  f->depth = DepthImage(640, 480, 0.0f);
  for (std::size_t i = 0; i < f->depth.data.size(); ++i) f->depth.data[i] = 1.0f + float(i % 640) / 640.0f;
  f->intrinsics = {525, 525, 319.5, 239.5, 640, 480};
  f->T_R_K = camera_mount(0.575, deg2rad(26));
  auto heads = std::make_shared<HeadPoses>();
  for (int id : {0, 1}) {
    HeadPose h;
    h.id = id;
    h.centre_K = {2.0, id ? 0.4 : -0.4, 0.3};
    h.T_K_H = pose_from_ypr(h.centre_K, kPi, 0.1, 0);
    heads->heads.push_back(h);
  }
  auto objects = std::make_shared<Objects>();
  objects->objects = {{1, "cup", {1.0, 0.2, 0.8}, 0.04, 1.0}, {2, "book", {1.2, -0.3, 0.8}, 0.1, 1.0}};
  auto vis = std::make_shared<VisibilityMatrix>();
  vis->heads = 2;
  vis->objects = 2;
  vis->traces = {{true, {1.9, 0.4, 0.3}, {1, 0.2, 0.3}, {1, 0.2, 0.3}}, {false, {1.9, -0.4, 0.3}, {1.2, -0.3, 0.3}, {1.5, 0, 0.1}}};
  sinks::FoxgloveTick t;
  t.frame = f;
  t.cloud = std::make_shared<PointCloud>(cloud_from_frame(*f));
  t.heads = heads;
  t.objects = objects;
  t.visibility = vis;
  if (views) {  // two people's rendered views, as the demo's mental rotation draws them
    auto v = std::make_shared<ImageSet>();
    for (int id : {0, 1}) {
      ColorImage img(640, 480, 0);
      for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<std::uint8_t>((i / 3) % 640 / (3 + id));
      v->names.push_back("person_" + std::to_string(id));
      v->images.push_back(std::move(img));
    }
    t.views = v;
  }
  return t;
}

}  // namespace perspecta::bench
