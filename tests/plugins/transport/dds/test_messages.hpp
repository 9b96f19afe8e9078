// Deterministic messages for the DDS tests, the peer program and the benchmark.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/image_message.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/messages/trajectory.hpp"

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

// A perception matrix of 2 heads x 3 objects, every field set.
inline std::shared_ptr<PerceptionMatrix> test_perception() {
  auto p = std::make_shared<PerceptionMatrix>();
  p->index = 17;
  p->heads = 2;
  p->objects = 3;
  p->head_ids = {4, 9};
  p->object_ids = {1, 2, 3};
  p->object_labels = {"cup", "cereal box", "ball"};
  for (int k = 0; k < 6; ++k)
    p->entries.push_back(PerceptionEntry{Eigen::Vector3d(0.1 * k, -0.3 + k, 1.0 / 3.0 * k), k % 2 == 0, Side(k % 3)});
  return p;
}

// One message of every other mapped type (not RgbdFrame, PerceptionMatrix), every field set.
inline std::vector<MessagePtr> every_other_mapped_message() {
  std::vector<MessagePtr> msgs;
  {
    auto h = std::make_shared<HeadPoses>();
    h->index = 4;
    HeadPose a;
    a.id = 7;
    a.centre_K = {2.0, 0.1, 0.3};
    a.T_K_H = pose_from_ypr({1.9, 0.1, 0.35}, 2.9, -0.1, 0.05);
    a.confidence = 0.75;
    h->heads = {a, a};
    h->heads[1].id = 8;
    h->T_R_K = camera_mount(0.575, deg2rad(26.0));
    msgs.push_back(h);
  }
  {
    auto h = std::make_shared<HeadPositions>();
    h->index = 4;
    h->positions_K = {{2.0, 0.3, 0.4}, {2.5, -0.3, 0.45}};
    h->T_R_K = camera_mount(0.5, 0.2);
    msgs.push_back(h);
  }
  {
    auto o = std::make_shared<Objects>();
    o->index = 4;
    o->objects = {Object{1, "cup", {1.0, 0.2, 0.7}, 0.05, 0.9}, Object{2, "box", {1.2, -0.2, 0.8}, 0.12, 1.0}};
    msgs.push_back(o);
  }
  {
    auto s = std::make_shared<VisibilityMatrix>();
    s->index = 2;
    s->heads = 1;
    s->objects = 2;
    s->head_ids = {1};
    s->object_ids = {1, 2};
    s->object_labels = {"a", "b"};
    s->traces = {LineOfSight{true, {1, 2, 3}, {4, 5, 6}, {4, 5, 6}}, LineOfSight{false, {1, 2, 3}, {7, 8, 9}, {5, 6, 7}}};
    msgs.push_back(s);
  }
  {
    auto l = std::make_shared<SideMatrix>();
    l->index = 2;
    l->heads = 1;
    l->objects = 2;
    l->head_ids = {1};
    l->object_ids = {1, 2};
    l->object_labels = {"a", "b"};
    l->sides = {Side::left, Side::right};
    l->azimuth_rad = {0.4, -0.3};
    msgs.push_back(l);
  }
  {
    auto m = std::make_shared<Metrics>();
    m->index = 9;
    m->set("accuracy", 0.875);
    m->set("undefined", std::nan(""));
    msgs.push_back(m);
  }
  {
    auto c = std::make_shared<PointCloud>();
    c->index = 3;
    c->width = 4;
    c->points = {{0.1f, 0.2f, 0.3f}, {1, 2, 3}, {std::nanf(""), 0, 0}, {-1, -2, -3}};
    c->colors = {{{1, 2, 3}}, {{4, 5, 6}}, {{7, 8, 9}}, {{250, 251, 252}}};
    c->T_R_K = camera_mount(0.5, 0.3);
    msgs.push_back(c);
  }
  {
    auto t = std::make_shared<ObjectTrack>();
    t->index = 11;
    t->sequence = 2;
    t->valid = true;
    t->box = Rect{10, 20, 30, 40};
    t->point = {25, 35};
    t->score = 0.93;
    t->depth_m = 0.8;
    msgs.push_back(t);
  }
  {
    auto tr = std::make_shared<Trajectory>();
    tr->name = "demo";
    tr->dims = {"x", "y"};
    tr->t = {0, 0.1, 0.2};
    tr->samples.resize(3, 2);
    tr->samples << 1, 2, 3, 4, 5, 6;
    msgs.push_back(tr);
  }
  {
    auto im = std::make_shared<ImageMessage>();
    im->index = 6;
    im->name = "view_1";
    im->image = ColorImage(8, 4);
    for (std::size_t i = 0; i < im->image.data.size(); ++i) im->image.data[i] = std::uint8_t(i * 7);
    msgs.push_back(im);
  }
  {
    auto s = std::make_shared<SceneTruth>();
    s->index = 5;
    s->heads = *std::static_pointer_cast<const HeadPoses>(msgs[0]);
    s->objects = *std::static_pointer_cast<const Objects>(msgs[2]);
    s->visibility = *std::static_pointer_cast<const VisibilityMatrix>(msgs[3]);
    s->sides = *std::static_pointer_cast<const SideMatrix>(msgs[4]);
    s->skeleton.positions_K = {{1, 2, 3}};
    s->object_poses_K = {camera_mount(1, 0.2), camera_mount(2, 0.1)};
    s->T_W_R = pose_from_ypr({3, 2, 1}, 0.1, 0.2, 0.3);
    msgs.push_back(s);
  }
  return msgs;
}

}  // namespace perspecta::dds::testing
