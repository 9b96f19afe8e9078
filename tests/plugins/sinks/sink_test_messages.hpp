// One tick of the messages the recording sinks' tests feed (sink.mcap, sink.foxglove): a tiny
// 8x6 RGB-D frame on the paper's mount, its cloud, one head, two objects with their lines of
// sight, one person's view and a metric.
#pragma once

#include <memory>

#include "perspecta/geometry.hpp"
#include "perspecta/messages.hpp"

namespace perspecta_test {

struct SinkTick {
  std::shared_ptr<perspecta::RgbdFrame> frame;
  std::shared_ptr<perspecta::PointCloud> cloud;
  std::shared_ptr<perspecta::HeadPoses> heads;
  std::shared_ptr<perspecta::Objects> objects;
  std::shared_ptr<perspecta::VisibilityMatrix> visibility;
  std::shared_ptr<perspecta::ImageSet> views;
  std::shared_ptr<perspecta::Metrics> metrics;
};

// `world_pose`: the frame says its T_W_K is known (a world frame in the recording).
inline SinkTick sink_tick(int i, bool world_pose = true) {
  using namespace perspecta;
  SinkTick t;
  t.frame = std::make_shared<RgbdFrame>();
  t.frame->index = i;
  t.frame->stamp = 10.0 + i / 30.0;
  t.frame->rgb = ColorImage(8, 6, 100);
  t.frame->depth = DepthImage(8, 6, 1.5f);
  t.frame->intrinsics = {6, 6, 3.5, 2.5, 8, 6};
  t.frame->T_R_K = camera_mount(0.575, deg2rad(26));
  t.frame->has_world_pose = world_pose;
  t.cloud = std::make_shared<PointCloud>(cloud_from_frame(*t.frame));
  t.heads = std::make_shared<HeadPoses>();
  HeadPose hp;
  hp.id = 3;
  hp.centre_K = {2.0, 0.1, 0.0};
  hp.T_K_H = pose_from_ypr({1.9, 0.1, 0.0}, kPi, 0.1, 0);
  t.heads->heads = {hp};
  t.objects = std::make_shared<Objects>();
  t.objects->objects = {{1, "mug", {1.0, 0.2, 0.8}, 0.05, 1.0}, {2, "book", {1.2, -0.3, 0.8}, 0.1, 1.0}};
  t.visibility = std::make_shared<VisibilityMatrix>();
  t.visibility->heads = 1;
  t.visibility->objects = 2;
  t.visibility->traces = {{true, {1.9, 0.1, 0}, {1, 0.2, 0.3}, {1, 0.2, 0.3}},
                          {false, {1.9, 0.1, 0}, {1.2, -0.3, 0.3}, {1.5, 0, 0.1}}};
  t.views = std::make_shared<ImageSet>();
  t.views->names = {"person_3"};
  t.views->images = {ColorImage(4, 3, 50)};
  t.metrics = std::make_shared<Metrics>();
  t.metrics->set("accuracy", 0.75);
  return t;
}

}  // namespace perspecta_test
