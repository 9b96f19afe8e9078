// The viewpoint normaliser's geometry (Eq. 1-4), anchors and fallbacks, with a fake inner estimator.
#include <gtest/gtest.h>

#include "perspecta/head_pose/viewpoint_normaliser.hpp"
#include "scene.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

const Eigen::Isometry3d kMount = camera_mount(0.575, deg2rad(26.0));   // paper A §VI

// An inner estimator that reports one head exactly at the anchor (1 m straight ahead of P)
// looking back along -x of P, and records what it saw.
struct FakeInner {
  std::vector<std::shared_ptr<const RgbdFrame>> seen;
  HeadPoses operator()(std::shared_ptr<const RgbdFrame> f) {
    seen.push_back(f);
    HeadPoses out;
    HeadPose h;
    h.centre_K = Eigen::Vector3d(1.0, 0, 0);
    h.T_K_H.linear() = rotation_from_ypr(kPi, 0, 0);
    h.T_K_H.translation() = Eigen::Vector3d(0.93, 0, 0);
    h.confidence = 100;
    out.heads.push_back(h);
    return out;
  }
};

}  // namespace

TEST(ViewpointNormaliser, FrameP_PutsTheHeadOneMetreAheadAndMapsBack) {
  const Eigen::Vector3d head_R(2.2, 0.15, 0.05);
  auto frame = test::person_scene(kMount, head_R);
  auto fake = std::make_shared<FakeInner>();
  NormaliserParams p;
  p.mode = NormaliseMode::skeleton;
  ViewpointNormaliser n([fake](std::shared_ptr<const RgbdFrame> f) { return (*fake)(f); }, p);
  HeadPositions skeleton;
  skeleton.positions_K.push_back(kMount.inverse() * head_R);
  std::vector<NormalisedView> views;
  const HeadPoses out = n.estimate(*frame, &skeleton, &views);

  // Eq. 3: P* is R translated so that the head is 1 m ahead along x.
  const Eigen::Isometry3d T_R_P = n.T_R_P(head_R);
  EXPECT_TRUE(T_R_P.linear().isIdentity());
  EXPECT_TRUE((T_R_P.inverse() * head_R).isApprox(Eigen::Vector3d(1.0, 0, 0)));

  // The virtual camera sees the head's front 1 m - 10 cm ahead, centred and level.
  ASSERT_EQ(fake->seen.size(), 1u);
  const RgbdFrame& virt = *fake->seen[0];
  // The default virtual image is a 320x320 window of the training camera around P's axis.
  EXPECT_EQ(virt.depth.width, 320);
  EXPECT_EQ(virt.depth.height, 320);
  EXPECT_EQ(virt.intrinsics.cx, 160);
  EXPECT_NEAR(virt.depth.at(160, 160), 0.90, 0.01);
  // Left and right of the head at the same height: symmetric silhouette (the camera is level).
  int left = 0, right = 0;
  for (int u = 0; u < 320; ++u) (u < 160 ? left : right) += virt.depth.at(u, 160) > 0;
  EXPECT_NEAR(left, right, 4);

  // Eq. 4: heads come back into K.
  ASSERT_EQ(out.heads.size(), 1u);
  const Eigen::Isometry3d T_K_R = kMount.inverse();
  EXPECT_LT((out.heads[0].centre_K - T_K_R * head_R).norm(), 1e-9);
  const Eigen::Matrix3d expected = T_K_R.linear() * rotation_from_ypr(kPi, 0, 0);
  EXPECT_TRUE(out.heads[0].T_K_H.linear().isApprox(expected, 1e-9));
  EXPECT_LT((out.heads[0].nose_K() - T_K_R * (head_R - Eigen::Vector3d(0.07, 0, 0))).norm(), 1e-9);
  ASSERT_EQ(views.size(), 1u);
  EXPECT_TRUE(views[0].anchor_R.isApprox(head_R));
}

// axis line_of_sight: P turned by the anchor's azimuth from the camera; the head is still 1 m
// ahead of P, the virtual camera sees it centred, and the inner estimate maps back into K.
TEST(ViewpointNormaliser, LineOfSightAxisTurnsPToTheCameraAndMapsBack) {
  const Eigen::Vector3d head_R(1.6, -0.8, 0.05);
  auto frame = test::person_scene(kMount, head_R);
  auto fake = std::make_shared<FakeInner>();
  NormaliserParams p;
  p.mode = NormaliseMode::skeleton;
  p.axis = ViewAxis::line_of_sight;
  ViewpointNormaliser n([fake](std::shared_ptr<const RgbdFrame> f) { return (*fake)(f); }, p);
  HeadPositions skeleton;
  skeleton.positions_K.push_back(kMount.inverse() * head_R);
  const HeadPoses out = n.estimate(*frame, &skeleton);

  const Eigen::Vector3d camera_R = kMount.translation();
  const double azimuth = std::atan2(head_R.y() - camera_R.y(), head_R.x() - camera_R.x());
  const Eigen::Isometry3d T_R_P = n.T_R_P(head_R, camera_R);
  EXPECT_NEAR(ypr_from_rotation(T_R_P.linear())[0], azimuth, 1e-12);
  EXPECT_TRUE((T_R_P.inverse() * head_R).isApprox(Eigen::Vector3d(1.0, 0, 0)));
  // The robot_x axis (the default) keeps R's axes for the same anchor.
  ViewpointNormaliser plain([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, NormaliserParams{});
  EXPECT_TRUE(plain.T_R_P(head_R, camera_R).linear().isIdentity());

  ASSERT_EQ(fake->seen.size(), 1u);
  EXPECT_NEAR(fake->seen[0]->depth.at(160, 160), 0.90, 0.01);   // the head's front, centred
  // Eq. 4: the fake head (looking back along -x of P) is the head facing the camera.
  ASSERT_EQ(out.heads.size(), 1u);
  const Eigen::Isometry3d T_K_R = kMount.inverse();
  EXPECT_LT((out.heads[0].centre_K - T_K_R * head_R).norm(), 1e-9);
  const Eigen::Matrix3d expected = T_K_R.linear() * rotation_from_ypr(azimuth + kPi, 0, 0);
  EXPECT_TRUE(out.heads[0].T_K_H.linear().isApprox(expected, 1e-9));
}

TEST(ViewpointNormaliser, HeadTopsFindTheHeadNotTheWallOrTable) {
  for (const Eigen::Vector3d& head_R : {Eigen::Vector3d(1.5, 0.0, 0.1), Eigen::Vector3d(2.4, -0.3, 0.0)}) {
    auto frame = test::person_scene(kMount, head_R);
    ViewpointNormaliser n([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, NormaliserParams{});
    const auto tops = n.head_tops(*frame);
    ASSERT_EQ(tops.size(), 1u) << head_R.transpose();
    EXPECT_LT((tops[0] - head_R).norm(), 0.08) << tops[0].transpose();
  }
}

TEST(ViewpointNormaliser, TwoPeopleGiveTwoAnchorsAndTwoHeads) {
  const Eigen::Isometry3d T_K_R = kMount.inverse();
  std::vector<test::Ellipsoid> parts;
  for (double y : {0.45, -0.45}) {
    const Eigen::Vector3d h(2.0, y, 0.05);
    parts.push_back({T_K_R * h, {0.10, 0.078, 0.115}});
    parts.push_back({T_K_R * (h + Eigen::Vector3d(0.03, 0, -0.45)), {0.12, 0.21, 0.28}});
  }
  auto frame = test::render(parts, kMount);
  auto fake = std::make_shared<FakeInner>();
  ViewpointNormaliser n([fake](std::shared_ptr<const RgbdFrame> f) { return (*fake)(f); }, NormaliserParams{});
  const HeadPoses out = n.estimate(*frame, nullptr);
  EXPECT_EQ(fake->seen.size(), 2u);
  ASSERT_EQ(out.heads.size(), 2u);
  EXPECT_NE(out.heads[0].id, out.heads[1].id);
  EXPECT_GT((out.heads[0].centre_K - out.heads[1].centre_K).norm(), 0.6);
}

TEST(ViewpointNormaliser, SkeletonModeFallsBackWithoutASkeleton) {
  const Eigen::Vector3d head_R(1.8, 0.0, 0.05);
  auto frame = test::person_scene(kMount, head_R);
  NormaliserParams p;
  p.mode = NormaliseMode::skeleton;
  ViewpointNormaliser n([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, p);
  HeadPositions empty;
  const auto a = n.anchors(*frame, &empty);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_LT((a[0] - head_R).norm(), 0.08);
  EXPECT_EQ(n.anchors(*frame, nullptr).size(), 1u);
  // With a skeleton, its positions are the anchors (in R).
  HeadPositions s;
  s.positions_K = {kMount.inverse() * Eigen::Vector3d(1.0, 2.0, 3.0)};
  const auto b = n.anchors(*frame, &s);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(b[0].isApprox(Eigen::Vector3d(1.0, 2.0, 3.0)));
  // robot_frame mode ignores the skeleton.
  p.mode = NormaliseMode::robot_frame;
  p.anchor = AnchorMode::fixed;
  ViewpointNormaliser fixed([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, p);
  const auto c = fixed.anchors(*frame, &s);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].isApprox(p.origin_R + Eigen::Vector3d(1.0, 0, 0)));
}

TEST(ViewpointNormaliser, HeadsFarFromTheirAnchorAreDropped) {
  const Eigen::Vector3d head_R(1.8, 0.0, 0.05);
  auto frame = test::person_scene(kMount, head_R);
  ViewpointNormaliser n(
      [](std::shared_ptr<const RgbdFrame>) {
        HeadPoses out;
        HeadPose h;
        h.centre_K = Eigen::Vector3d(1.6, 0.0, 0.0);   // 60 cm beyond the anchor
        out.heads.push_back(h);
        return out;
      },
      NormaliserParams{});
  EXPECT_TRUE(n.estimate(*frame, nullptr).heads.empty());
}

TEST(ViewpointNormaliser, EmptyOrInvalidDepthGivesNoHeads) {
  auto frame = std::make_shared<RgbdFrame>();
  int calls = 0;
  ViewpointNormaliser n([&](std::shared_ptr<const RgbdFrame>) { ++calls; return HeadPoses{}; }, NormaliserParams{});
  EXPECT_TRUE(n.estimate(*frame, nullptr).heads.empty());
  frame->depth = DepthImage(640, 480, std::numeric_limits<float>::quiet_NaN());
  EXPECT_TRUE(n.estimate(*frame, nullptr).heads.empty());
  EXPECT_EQ(calls, 0);
}
