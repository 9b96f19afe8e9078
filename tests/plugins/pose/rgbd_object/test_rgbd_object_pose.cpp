// pose.rgbd_object: Eq. 6-8 against analytically rendered planar faces, errors and the node.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "perspecta/pose/rgbd_object_pose.hpp"
#include "perspecta/pose/rgbd_object_pose_node.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::pose;

namespace {

const Intrinsics kK{525, 525, 319.5, 239.5, 640, 480};

// Object frame in the optical frame: x right, y up, z toward the camera when all angles are 0.
Eigen::Isometry3d face_pose(const Eigen::Vector3d& origin, double roll_deg, double tilt_deg, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix() *
               Eigen::AngleAxisd(deg2rad(yaw_deg), Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(deg2rad(tilt_deg), Eigen::Vector3d::UnitX()).toRotationMatrix() *
               Eigen::AngleAxisd(deg2rad(roll_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = origin;
  return T;
}

// Depth of a 12 x 8 cm face at T_opt_O in front of a wall 2 m away; optional noise.
DepthImage render_face(const Eigen::Isometry3d& T_opt_O, double noise_m = 0.0, std::uint64_t seed = 1) {
  DepthImage d(kK.width, kK.height, 2.0f);
  const Eigen::Vector3d n = T_opt_O.linear().col(2), o = T_opt_O.translation();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> N(0.0, noise_m > 0 ? noise_m : 1.0);
  for (int v = 0; v < kK.height; ++v)
    for (int u = 0; u < kK.width; ++u) {
      const Eigen::Vector3d ray((u - kK.cx) / kK.fx, (v - kK.cy) / kK.fy, 1.0);
      const double t = o.dot(n) / ray.dot(n);
      const Eigen::Vector3d q = T_opt_O.inverse() * (t * ray);
      double z = (t > 0 && std::abs(q.x()) <= 0.06 && std::abs(q.y()) <= 0.04) ? t : 2.0;
      if (noise_m > 0) z += N(rng);
      d.at(u, v) = float(z);
    }
  return d;
}

Rect box_around(const Eigen::Isometry3d& T_opt_O, Eigen::Vector2d* point) {
  *point = kK.project_optical(T_opt_O.translation());
  return {point->x() - 40, point->y() - 30, 80, 60};
}

}  // namespace

struct FaceCase {
  double roll, tilt, yaw;
};
class PlanarFace : public ::testing::TestWithParam<FaceCase> {};

TEST_P(PlanarFace, RecoversPositionNormalAndAxis) {
  const auto c = GetParam();
  const Eigen::Isometry3d T = face_pose({0.05, -0.03, 0.8}, c.roll, c.tilt, c.yaw);
  const DepthImage depth = render_face(T);
  Eigen::Vector2d point;
  const Rect box = box_around(T, &point);
  RgbdObjectPoseEstimator est;
  const auto r = est.estimate(depth, kK, box, point);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.normals_used, 5);
  EXPECT_EQ(r.axes_used, 5);
  EXPECT_LT((r.p_optical - T.translation()).norm(), 0.001) << "Eq. 6 position";
  EXPECT_LT(rad2deg(std::acos(std::clamp(r.R_optical_O.col(2).dot(T.linear().col(2)), -1.0, 1.0))), 1.0)
      << "Eq. 7 normal";
  // The mask's image axis follows the long edge exactly for a face parallel to the image;
  // foreshortening by tilt and yaw turns it by a few degrees (the paper's method).
  const bool frontal = c.tilt == 0 && c.yaw == 0;
  EXPECT_LT(rad2deg(rotation_angle_between(r.R_optical_O, T.linear())), frontal ? 1.5 : 8.0) << "image axis";
  // Measured on the back-projected surface, the axis is free of foreshortening.
  RgbdPoseOptions surface;
  surface.axis = PoseAxis::surface;
  const auto s = RgbdObjectPoseEstimator(surface).estimate(depth, kK, box, point);
  ASSERT_TRUE(s.valid) << s.reason;
  EXPECT_LT(rad2deg(rotation_angle_between(s.R_optical_O, T.linear())), 1.5) << "surface axis";
  // The body-frame pose is the optical one re-expressed.
  EXPECT_LT((r.T_K_O.translation() - R_body_optical() * T.translation()).norm(), 0.001);
  EXPECT_NEAR((r.T_K_O.linear() - R_body_optical() * r.R_optical_O).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(r.T_K_O.linear().determinant()), 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Poses, PlanarFace,
                         ::testing::Values(FaceCase{0, 0, 0}, FaceCase{25, 0, 0}, FaceCase{-35, 0, 0},
                                           FaceCase{10, 20, 0}, FaceCase{-15, -15, 20}, FaceCase{30, 10, -25}));

TEST(RgbdObjectPose, AveragingOverZetasTamesKinectNoise) {
  const Eigen::Isometry3d T = face_pose({0.0, 0.0, 0.9}, 20, 10, -10);
  Eigen::Vector2d point;
  const Rect box = box_around(T, &point);
  RgbdObjectPoseEstimator est;
  RgbdPoseOptions single;
  single.zetas = {2};
  single.gaussian_sigma_px = 0;
  RgbdObjectPoseEstimator raw(single);
  double sum_avg = 0, sum_raw = 0;
  for (int k = 0; k < 10; ++k) {
    const DepthImage depth = render_face(T, 0.002, std::uint64_t(k + 1));
    const auto a = est.estimate(depth, kK, box, point);
    const auto b = raw.estimate(depth, kK, box, point);
    ASSERT_TRUE(a.valid) << a.reason;
    ASSERT_TRUE(b.valid) << b.reason;
    sum_avg += rad2deg(std::acos(std::clamp(a.R_optical_O.col(2).dot(T.linear().col(2)), -1.0, 1.0)));
    sum_raw += rad2deg(std::acos(std::clamp(b.R_optical_O.col(2).dot(T.linear().col(2)), -1.0, 1.0)));
    EXPECT_LT((a.p_optical - T.translation()).norm(), 0.006);
  }
  EXPECT_LT(sum_avg / 10, 6.0) << "filtered and averaged normal error (deg)";
  EXPECT_GT(sum_raw / 10, 2 * sum_avg / 10) << "a single zeta = 2 on raw depth should be much noisier";
}

TEST(RgbdObjectPose, InvalidWithAReasonWhenThereIsNoDepth) {
  const Eigen::Isometry3d T = face_pose({0.0, 0.0, 0.8}, 0, 0, 0);
  DepthImage depth = render_face(T);
  Eigen::Vector2d point;
  const Rect box = box_around(T, &point);
  for (int v = int(point.y()) - 8; v <= int(point.y()) + 8; ++v)
    for (int u = int(point.x()) - 8; u <= int(point.x()) + 8; ++u) depth.at(u, v) = 0.0f;
  RgbdObjectPoseEstimator est;
  const auto r = est.estimate(depth, kK, box, point);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("no depth"), std::string::npos) << r.reason;
  EXPECT_FALSE(est.estimate(depth, kK, box, {-5, 10}).valid);
  EXPECT_THROW(est.estimate(DepthImage(), kK, box, point), InvalidInput);
  EXPECT_THROW(est.estimate(DepthImage(320, 240, 1.0f), kK, box, {10, 10}), InvalidInput);
  RgbdPoseOptions bad;
  bad.zetas = {};
  EXPECT_THROW(RgbdObjectPoseEstimator{bad}, InvalidInput);
}

TEST(RgbdObjectPose, NormalNeedsTheObjectNotItsBorder) {
  // A face so small that zeta = 14 and 20 leave it: those are skipped, the rest still work.
  const Eigen::Isometry3d T = face_pose({0.0, 0.0, 1.6}, 0, 15, 0);
  const DepthImage depth = render_face(T);
  Eigen::Vector2d point;
  const Rect box = box_around(T, &point);
  RgbdObjectPoseEstimator est;
  const auto r = est.estimate(depth, kK, box, point);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_LT(r.normals_used, 5);
  EXPECT_LT(rad2deg(std::acos(std::clamp(r.R_optical_O.col(2).dot(T.linear().col(2)), -1.0, 1.0))), 3.0);
}

TEST(RgbdObjectPoseNode, EmitsPosePerTrackAndInvalidForALostTrack) {
  const Eigen::Isometry3d T = face_pose({0.02, 0.01, 0.85}, 15, 0, 0);
  auto frame = std::make_shared<RgbdFrame>();
  frame->index = 12;
  frame->stamp = 0.4;
  frame->sequence = 3;
  frame->intrinsics = kK;
  frame->depth = render_face(T);
  frame->rgb = ColorImage(640, 480, 128);
  Eigen::Vector2d point;
  auto track = std::make_shared<ObjectTrack>();
  track->box = box_around(T, &point);
  track->point = point;
  track->valid = true;
  perspecta::testing::Harness h(std::make_unique<RgbdObjectPoseNode>());
  h.open();
  h.push("frame", frame).push("track", track);
  h.tick();
  auto p = h.output<ObjectPose>("pose");
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->valid);
  EXPECT_EQ(p->index, 12);
  EXPECT_EQ(p->sequence, 3);
  EXPECT_DOUBLE_EQ(p->stamp, 0.4);
  EXPECT_LT((p->T_K_O.translation() - R_body_optical() * T.translation()).norm(), 0.001);
  const Eigen::Vector3d ypr = ypr_from_rotation(p->T_K_O.linear());
  EXPECT_NEAR(p->rpy.x(), ypr.z(), 1e-12);
  EXPECT_NEAR(p->rpy.z(), ypr.x(), 1e-12);

  auto lost = std::make_shared<ObjectTrack>(*track);
  lost->valid = false;
  h.push("frame", frame).push("track", lost);
  h.tick();
  EXPECT_FALSE(h.output<ObjectPose>("pose")->valid);
}

TEST(RgbdObjectPoseNode, RejectsBadParameters) {
  perspecta::testing::Harness h(std::make_unique<RgbdObjectPoseNode>());
  h.param("zetas", std::vector<double>{0.5, 300}).param("gaussian_sigma_px", -1.0);
  EXPECT_THROW(h.open(), InvalidInput);
}
