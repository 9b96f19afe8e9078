#include <random>

#include <gtest/gtest.h>

#include "perspecta/calibration/floor_extrinsics.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::calibration;

namespace {
// A floor (z_W = 0), a table top (z_W = 0.75) and a wall, seen by a camera at T_W_K, as
// points in K with a little noise.
std::vector<Eigen::Vector3f> room(const Eigen::Isometry3d& T_W_K, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 0.003);
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Isometry3d T_K_W = T_W_K.inverse();
  auto add = [&](const Eigen::Vector3d& p) { pts.push_back((T_K_W * (p + Eigen::Vector3d(n(rng), n(rng), n(rng)))).cast<float>()); };
  for (double x = 0.8; x < 4.0; x += 0.02)
    for (double y = -1.5; y < 1.5; y += 0.02)
      if (!(x > 0.5 && x < 1.7 && std::abs(y) < 0.5)) add({x, y, 0.0});   // the floor around the table
  for (double x = 0.5; x < 1.7; x += 0.01)
    for (double y = -0.5; y < 0.5; y += 0.01) add({x, y, 0.75});         // a bigger horizontal surface
  for (double y = -1.5; y < 1.5; y += 0.02)
    for (double z = 0; z < 2.0; z += 0.02) add({4.0, y, z});              // the wall
  return pts;
}
}  // namespace

TEST(FloorExtrinsics, RecoversTiltRollAndHeightFromARoughMounting) {
  const double root = 0.85;
  // The true mounting: 0.60 m above R, 30 degrees down, 2 degrees of roll.
  const Eigen::Isometry3d T_R_K = pose_from_ypr({0.05, 0.0, 0.60}, 0.0, deg2rad(30), deg2rad(2));
  Eigen::Isometry3d T_W_R = Eigen::Isometry3d::Identity();
  T_W_R.translation() = Eigen::Vector3d(0, 0, root);
  const auto pts = room(T_W_R * T_R_K);
  FloorFitOptions o;
  o.root_height_m = root;
  // The rough mounting: the paper's 0.575 m and 26 degrees.
  const auto e = estimate_floor_extrinsics(pts, camera_mount(0.575, deg2rad(26), 0.05), o);
  ASSERT_TRUE(e);
  EXPECT_NEAR(rad2deg(e->tilt_rad), 30.0, 0.1);
  EXPECT_NEAR(rad2deg(e->roll_rad), 2.0, 0.1);
  EXPECT_NEAR(e->camera_height_m, 1.45, 0.003);
  EXPECT_NEAR(e->T_R_K.translation().z(), 0.60, 0.003);
  EXPECT_NEAR(e->T_R_K.translation().x(), 0.05, 1e-9);   // kept from the rough mounting
  EXPECT_LT(e->rms_m, 0.005);
  EXPECT_TRUE(e->T_R_K.linear().isApprox(T_R_K.linear(), 2e-3));
}

TEST(FloorExtrinsics, TheTableIsNotTheFloor) {
  // The table top has more points than the floor, but is 0.75 m above where the floor is expected.
  Eigen::Isometry3d T_W_R = Eigen::Isometry3d::Identity();
  T_W_R.translation() = Eigen::Vector3d(0, 0, 0.85);
  const Eigen::Isometry3d mount = camera_mount(0.575, deg2rad(26));
  const auto e = estimate_floor_extrinsics(room(T_W_R * mount), mount, FloorFitOptions{});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->camera_height_m, 1.425, 0.003);
}

TEST(FloorExtrinsics, NoFloorInViewGivesNothing) {
  std::vector<Eigen::Vector3f> wall;
  for (double y = -1; y < 1; y += 0.01)
    for (double z = -1; z < 1; z += 0.01) wall.emplace_back(2.0f, float(y), float(z));
  EXPECT_FALSE(estimate_floor_extrinsics(wall, camera_mount(0.575, deg2rad(26)), FloorFitOptions{}));
  EXPECT_FALSE(estimate_floor_extrinsics({}, camera_mount(0.575, deg2rad(26)), FloorFitOptions{}));
}

TEST(FloorExtrinsicsNode, EstimatesOnceThenHoldsAndReemitsTheFrame) {
  perspecta::testing::Harness h(std::make_unique<FloorExtrinsicsNode>());
  h.param("tilt_deg", 24.0).open();
  Eigen::Isometry3d T_W_R = Eigen::Isometry3d::Identity();
  T_W_R.translation() = Eigen::Vector3d(0, 0, 0.85);
  const Eigen::Isometry3d truth = camera_mount(0.575, deg2rad(26));
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = room(T_W_R * truth);
  cloud->width = int(cloud->points.size());
  auto frame = std::make_shared<RgbdFrame>();
  h.push("cloud", cloud).push("frame", frame);
  h.tick();
  auto m = h.output<Metrics>("extrinsics");
  ASSERT_TRUE(m);
  std::map<std::string, double> v(m->values.begin(), m->values.end());
  EXPECT_NEAR(v["tilt_deg"], 26.0, 0.1);
  EXPECT_NEAR(v["height_m"], 0.575, 0.003);
  EXPECT_TRUE(h.output<PointCloud>("cloud")->T_R_K.isApprox(h.output<RgbdFrame>("frame")->T_R_K));
  EXPECT_EQ(h.output<PointCloud>("cloud")->size(), cloud->size());
  // Held: an empty cloud later keeps the estimate.
  h.push("cloud", std::make_shared<PointCloud>());
  h.tick();
  std::map<std::string, double> w(h.output<Metrics>("extrinsics")->values.begin(),
                                  h.output<Metrics>("extrinsics")->values.end());
  EXPECT_NEAR(w["tilt_deg"], 26.0, 0.1);
}

TEST(FloorExtrinsicsNode, BeforeAFloorIsFoundTheRoughMountingIsUsed) {
  perspecta::testing::Harness h(std::make_unique<FloorExtrinsicsNode>());
  h.open();
  h.push("cloud", std::make_shared<PointCloud>());
  h.tick();
  auto m = h.output<Metrics>("extrinsics");
  std::map<std::string, double> v(m->values.begin(), m->values.end());
  EXPECT_TRUE(std::isnan(v["tilt_deg"]));
  EXPECT_EQ(v["no_floor"], 1.0);   // an empty cloud shows no floor, and the metrics say so
  EXPECT_TRUE(h.output<PointCloud>("cloud")->T_R_K.isApprox(camera_mount(0.575, deg2rad(26))));
}

// A message that already carries the transform goes on as it is (no copy); one that does not
// is copied with the estimate, the input left as it was.
TEST(FloorExtrinsicsNode, AMessageWithTheTransformIsPassedOnNotCopied) {
  perspecta::testing::Harness h(std::make_unique<FloorExtrinsicsNode>());
  h.open();
  const Eigen::Isometry3d rough = camera_mount(0.575, deg2rad(26));
  auto cloud = std::make_shared<PointCloud>();
  cloud->T_R_K = rough;
  auto frame = std::make_shared<RgbdFrame>();
  frame->T_R_K = rough;
  h.push("cloud", cloud).push("frame", frame);
  h.tick();   // no floor: the rough mounting, which both already carry
  EXPECT_EQ(h.output<PointCloud>("cloud").get(), cloud.get());
  EXPECT_EQ(h.output<RgbdFrame>("frame").get(), frame.get());
  auto other = std::make_shared<RgbdFrame>();
  other->depth = DepthImage(4, 3, 1.5f);
  h.push("cloud", cloud).push("frame", other);
  h.tick();
  auto out = h.output<RgbdFrame>("frame");
  ASSERT_TRUE(out);
  EXPECT_NE(out.get(), other.get());
  EXPECT_TRUE(out->T_R_K.isApprox(rough));
  EXPECT_EQ(out->depth.data, other->depth.data);
  EXPECT_TRUE(other->T_R_K.isApprox(Eigen::Isometry3d::Identity()));
}
