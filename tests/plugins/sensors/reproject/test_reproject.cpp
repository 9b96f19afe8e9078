// sensor.reproject: a frame and its truth moved into a virtual robot camera (virtual_camera.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/reproject_node.hpp"
#include "perspecta/sensors/virtual_camera.hpp"
#include "perspecta/testing/harness.hpp"

namespace {

using namespace perspecta;
using namespace perspecta::sensors;

// A fronto-parallel wall 2 m ahead of a level source camera (Biwi-like intrinsics) and one
// true head whose centre is the wall point on the optical axis, facing the camera.
struct Scene {
  std::shared_ptr<RgbdFrame> frame = std::make_shared<RgbdFrame>();
  std::shared_ptr<HeadPoses> truth = std::make_shared<HeadPoses>();
};

Scene wall_scene() {
  Scene s;
  s.frame->intrinsics = Intrinsics{575.816, 575.816, 320.0, 240.0, 640, 480};
  s.frame->depth = DepthImage(640, 480);
  for (int v = 140; v < 340; ++v)
    for (int u = 220; u < 420; ++u) s.frame->depth.at(u, v) = 2.0f;
  s.frame->source = "wall.bin";
  s.frame->index = 7;
  HeadPose h;
  h.centre_K = Eigen::Vector3d(2.0, 0.0, 0.0);
  h.T_K_H = pose_from_ypr(Eigen::Vector3d(1.94, 0.0, 0.0), kPi, 0.0, 0.0);
  s.truth->heads.push_back(h);
  s.truth->index = 7;
  return s;
}

TEST(VirtualCamera, MountBehindTheHeadAtTheSourcesHeight) {
  VirtualCameraParams p;
  p.distance_m = 1.5;
  Eigen::Isometry3d T_R_Kv;
  const Eigen::Isometry3d T_Kv_Ks = virtual_camera_from_source(Eigen::Vector3d(2.0, 0.3, -0.1), p, &T_R_Kv);
  EXPECT_TRUE(T_R_Kv.isApprox(camera_mount(0.575, deg2rad(26.0))));
  // The root is 1.5 m behind the head along x, on its line, at the source camera's height:
  // the virtual camera centre is (0.5, 0.3, 0.575) in the source camera.
  EXPECT_TRUE((T_Kv_Ks.inverse().translation() - Eigen::Vector3d(0.5, 0.3, 0.575)).norm() < 1e-12);
}

TEST(VirtualCamera, FrameAndTruthMoveTogether) {
  const Scene s = wall_scene();
  VirtualCameraParams p;
  p.distance_m = 2.0;
  const VirtualView v = view_from_virtual_camera(*s.frame, *s.truth, p);
  EXPECT_EQ(v.frame.depth.width, 640);
  EXPECT_EQ(v.frame.depth.height, 480);
  EXPECT_EQ(v.frame.index, 7);
  EXPECT_EQ(v.truth.index, 7);
  EXPECT_TRUE(v.frame.T_R_K.isApprox(camera_mount(0.575, deg2rad(26.0))));
  EXPECT_TRUE(v.truth.T_R_K.isApprox(v.frame.T_R_K));
  ASSERT_EQ(v.truth.heads.size(), 1u);
  // The head stays where it was in the world: 2 m ahead of the root, 57.5 cm below the camera.
  const Eigen::Vector3d c_R = v.truth.T_R_K * v.truth.heads[0].centre_K;
  EXPECT_LT((c_R - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 1e-9);
  const Eigen::Vector3d nose_R = v.truth.T_R_K * v.truth.heads[0].nose_K();
  EXPECT_LT((nose_R - Eigen::Vector3d(1.94, 0.0, 0.0)).norm(), 1e-9);
  // The depth image shows the wall at the head centre's pixel, at its depth along the optical axis.
  const Eigen::Vector3d c_opt = body_to_optical(v.truth.heads[0].centre_K);
  const Eigen::Vector2d px = p.intrinsics.project_optical(c_opt);
  const float d = v.frame.depth.at(int(std::lround(px.x())), int(std::lround(px.y())));
  EXPECT_NEAR(d, c_opt.z(), 0.01);
  // Pitched 26° down from 57.5 cm, the axis passes under the head 2 m ahead: the head is
  // 26° - atan(0.575 / 2) above it, v = cy - f tan(that).
  EXPECT_NEAR(px.y(), 240.0 - 575.816 * std::tan(deg2rad(26.0) - std::atan(0.575 / 2.0)), 1e-6);
  EXPECT_NEAR(px.x(), 320.0, 0.5);
}

TEST(ReprojectNode, EmitsTheVirtualFrameAndTruth) {
  const Scene s = wall_scene();
  perspecta::testing::Harness h(std::make_unique<ReprojectNode>());
  h.param("distance_m", 2.5).param("width", 320).param("height", 240)
      .param("intrinsics", ParamValue(std::vector<double>{287.9, 287.9, 160.0, 120.0}))
      .open();
  h.push("frame", s.frame).push("truth", s.truth);
  h.tick();
  auto f = h.output<RgbdFrame>("frame");
  auto t = h.output<HeadPoses>("truth");
  ASSERT_TRUE(f && t);
  EXPECT_EQ(f->depth.width, 320);
  EXPECT_EQ(f->intrinsics.fx, 287.9);
  const Eigen::Vector3d c_R = t->T_R_K * t->heads[0].centre_K;
  EXPECT_LT((c_R - Eigen::Vector3d(2.5, 0.0, 0.0)).norm(), 1e-9);
}

TEST(ReprojectNode, BadInputIsAClearError) {
  Scene s = wall_scene();
  s.truth->heads.clear();
  try {
    view_from_virtual_camera(*s.frame, *s.truth, VirtualCameraParams{});
    FAIL() << "no error without a true head";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("wall.bin: no true head"), std::string::npos) << e.what();
  }
  Scene empty = wall_scene();
  empty.frame->depth = DepthImage();
  EXPECT_THROW(view_from_virtual_camera(*empty.frame, *empty.truth, VirtualCameraParams{}), InvalidInput);
  perspecta::testing::Harness h(std::make_unique<ReprojectNode>());
  h.param("intrinsics", ParamValue(std::vector<double>{0.0, 575.0, 320.0, 240.0}));
  try {
    h.open();
    FAIL() << "fx = 0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("fx, fy (the first two of [fx, fy, cx, cy]) must be positive, got [0, 575]"),
              std::string::npos)
        << e.what();
  }
  perspecta::testing::Harness far(std::make_unique<ReprojectNode>());
  far.param("distance_m", 50.0);
  EXPECT_THROW(far.open(), InvalidInput);
}

}  // namespace
