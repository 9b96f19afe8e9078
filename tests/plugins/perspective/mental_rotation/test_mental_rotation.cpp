#include <gtest/gtest.h>

#include "perspecta/perspective/mental_rotation.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::perspective;

namespace {
HeadPose head(int id, const Eigen::Vector3d& nose, double yaw_deg, double pitch_deg = 0) {
  HeadPose h;
  h.id = id;
  h.T_K_H = head_transform(nose, deg2rad(yaw_deg), deg2rad(pitch_deg), 0.0);   // Eq. 9-11
  h.centre_K = h.T_K_H * Eigen::Vector3d(-0.1, 0, 0);
  return h;
}
// A small square patch of points around `c` facing the viewer.
void patch(std::vector<Eigen::Vector3f>& pts, std::vector<std::array<std::uint8_t, 3>>& col, const Eigen::Vector3d& c,
           std::array<std::uint8_t, 3> bgr, double half = 0.05) {
  for (double a = -half; a <= half; a += 0.005)
    for (double b = -half; b <= half; b += 0.005) {
      pts.push_back((c + Eigen::Vector3d(0, a, b)).cast<float>());
      col.push_back(bgr);
    }
}
}  // namespace

TEST(MentalRotation, Equation12TakesPointsIntoTheHeadFrame) {
  // A person 2 m ahead of the camera facing it (yaw 180), looking 20 degrees down.
  const HeadPose h = head(0, {2.0, 0.3, 0.1}, 180.0, 20.0);
  const Eigen::Vector3d in_front_K = h.T_K_H * Eigen::Vector3d(1.0, 0.2, -0.1);
  std::vector<Eigen::Vector3f> out;
  to_head_frame({in_front_K.cast<float>(), Eigen::Vector3f(NAN, 0, 0)}, h.T_K_H.inverse(), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].cast<double>().isApprox(Eigen::Vector3d(1.0, 0.2, -0.1), 1e-5)) << out[0].transpose();
  EXPECT_FALSE(out[1].allFinite());
}

TEST(MentalRotation, RendersLeftOnTheLeftAndUpAtTheTop) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::array<std::uint8_t, 3>> col;
  patch(pts, col, {2.0, 0.0, 0.0}, {0, 255, 0});     // straight ahead: green
  patch(pts, col, {2.0, 0.8, 0.0}, {0, 0, 255});     // to the left: red
  patch(pts, col, {2.0, 0.0, 0.6}, {255, 0, 0});     // above: blue
  patch(pts, col, {-1.0, 0.0, 0.0}, {255, 255, 255});  // behind: never drawn
  ViewOptions o;
  const RenderedView v = render_view(pts, col, o);
  ASSERT_EQ(v.image.width, 640);
  const auto px = [&](int u, int w) {
    return std::array<int, 3>{v.image.at(u, w, 0), v.image.at(u, w, 1), v.image.at(u, w, 2)};
  };
  EXPECT_EQ(px(320, 240), (std::array<int, 3>{0, 255, 0}));
  const Eigen::Vector2d left = v.intrinsics.project_optical(body_to_optical({2.0, 0.8, 0.0}));
  const Eigen::Vector2d up = v.intrinsics.project_optical(body_to_optical({2.0, 0.0, 0.6}));
  EXPECT_LT(left.x(), 200);
  EXPECT_LT(up.y(), 150);
  EXPECT_EQ(px(int(left.x()), int(left.y())), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(px(int(up.x()), int(up.y())), (std::array<int, 3>{255, 0, 0}));
  EXPECT_EQ(px(5, 5), (std::array<int, 3>{40, 40, 40}));   // background
  EXPECT_NEAR(v.depth.at(320, 240), 2.0f, 1e-4);
  EXPECT_GT(v.points_drawn, 3u * 21 * 21 / 2);   // points that won a pixel when drawn
  EXPECT_LE(v.points_drawn, 3u * 21 * 21);
}

TEST(MentalRotation, NearerPointsHideFartherOnes) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::array<std::uint8_t, 3>> col;
  patch(pts, col, {1.0, 0.0, 0.0}, {0, 0, 255});
  patch(pts, col, {3.0, 0.0, 0.0}, {0, 255, 0}, 0.5);   // a wall behind, drawn after
  const RenderedView v = render_view(pts, col, ViewOptions{});
  EXPECT_EQ(v.image.at(320, 240, 2), 255);
  EXPECT_EQ(v.image.at(320, 240, 1), 0);
  EXPECT_NEAR(v.depth.at(320, 240), 1.0f, 1e-4);
  // The wall shows around the near patch.
  EXPECT_EQ(v.image.at(320, 200, 1), 255);
}

// The node renders the people it emits no cloud for straight from the cloud (the points taken
// into H while drawn): the very image, depth and count of render_view on to_head_frame's points.
TEST(MentalRotation, TheViewFromAnotherFrameIsTheViewOfItsHeadFramePoints) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::array<std::uint8_t, 3>> col;
  const HeadPose h = head(0, {2.0, 0.3, 0.1}, 170.0, 15.0);
  // Patches at several depths in front of the person (given in K), some overlapping, a sparse
  // wall behind them (holes to fill) and a point without a value.
  for (int k = 0; k < 6; ++k)
    patch(pts, col, h.T_K_H * Eigen::Vector3d(0.8 + 0.3 * k, 0.25 * (k - 2.5), 0.1 * (k % 3) - 0.1),
          {std::uint8_t(40 * k), std::uint8_t(255 - 40 * k), 128}, 0.04 + 0.02 * k);
  for (double a = -1.0; a <= 1.0; a += 0.013)
    for (double b = -0.6; b <= 0.6; b += 0.017) {
      pts.push_back((h.T_K_H * Eigen::Vector3d(3.0, a, b)).cast<float>());
      col.push_back({200, 200, 200});
    }
  pts.emplace_back(NAN, 0.0f, 0.0f);
  col.push_back({1, 2, 3});
  std::vector<Eigen::Vector3f> pts_H;
  to_head_frame(pts, h.T_K_H.inverse(), pts_H);
  for (const bool coloured : {true, false}) {
    const std::vector<std::array<std::uint8_t, 3>> c = coloured ? col : std::vector<std::array<std::uint8_t, 3>>{};
    const RenderedView a = render_view(pts_H, c, ViewOptions{});
    const RenderedView b = render_view(pts, h.T_K_H.inverse(), c, ViewOptions{});
    EXPECT_GT(a.points_drawn, 1000u);
    EXPECT_EQ(a.points_drawn, b.points_drawn);
    EXPECT_EQ(a.image.data, b.image.data) << "coloured " << coloured;
    EXPECT_EQ(a.depth.data, b.depth.data) << "coloured " << coloured;
  }
}

TEST(MentalRotation, OwnFaceAndBadOptions) {
  std::vector<Eigen::Vector3f> pts{{0.03f, 0.0f, 0.0f}};   // 3 cm ahead: the nose
  EXPECT_EQ(render_view(pts, {}, ViewOptions{}).points_drawn, 0u);
  ViewOptions bad;
  bad.horizontal_fov_deg = 180;
  EXPECT_THROW(render_view(pts, {}, bad), InvalidInput);
}

TEST(MentalRotationNode, OneViewPerPersonAndTheChosenPersonsCloud) {
  perspecta::testing::Harness h(std::make_unique<MentalRotationNode>());
  h.param("person_id", 7).param("width", 160).param("height", 120).open();
  auto cloud = std::make_shared<PointCloud>();
  std::vector<std::array<std::uint8_t, 3>> col;
  patch(cloud->points, col, {1.0, 0.0, 0.0}, {0, 0, 255});
  cloud->width = int(cloud->points.size());
  cloud->T_R_K = camera_mount(0.575, deg2rad(26));
  auto heads = std::make_shared<HeadPoses>();
  heads->index = 4;
  heads->heads = {head(3, {2.0, 0.0, 0.0}, 180.0), head(7, {2.0, -0.5, 0.0}, 160.0)};
  h.push("cloud", cloud).push("heads", heads);
  h.tick();
  auto views = h.output<ImageSet>("views");
  ASSERT_TRUE(views);
  EXPECT_EQ(views->index, 4);
  EXPECT_EQ(views->names, (std::vector<std::string>{"person_3", "person_7"}));
  ASSERT_EQ(views->images.size(), 2u);
  EXPECT_EQ(views->images[0].width, 160);
  auto c = h.output<PointCloud>("cloud_H");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->frame, "H7");
  ASSERT_EQ(c->size(), cloud->size());
  const Eigen::Vector3d expect = heads->heads[1].T_K_H.inverse() * cloud->points[0].cast<double>();
  EXPECT_TRUE(c->points[0].cast<double>().isApprox(expect, 1e-5));
  // A cloud in R gives the same head-frame points.
  auto cloud_R = std::make_shared<PointCloud>(*cloud);
  cloud_R->frame = "R";
  for (auto& p : cloud_R->points) p = (cloud->T_R_K * p.cast<double>()).cast<float>();
  h.push("cloud", cloud_R).push("heads", heads);
  h.tick();
  EXPECT_TRUE(h.output<PointCloud>("cloud_H")->points[0].cast<double>().isApprox(expect, 1e-4));
  auto bad = std::make_shared<PointCloud>(*cloud);
  bad->frame = "W";
  h.push("cloud", bad).push("heads", heads);
  EXPECT_THROW(h.tick(), InvalidInput);
}
