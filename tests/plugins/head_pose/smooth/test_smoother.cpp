// head_pose.smooth: the Kalman smoother reduces measurement noise on still and turning
// heads, follows a constant turn without lag, keeps ids across frames whatever the input
// order, and rejects bad parameters; the node runs through the harness.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/head_pose_smoother.hpp"
#include "perspecta/head_pose/smooth_node.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

// A head at centre_R turned by yaw (Eq. 10, facing the robot at 180 deg), nose 10 cm ahead.
HeadPose head_at(const Eigen::Vector3d& centre_R, double yaw_rad, double pitch_rad = 0) {
  HeadPose h;
  h.centre_K = centre_R;   // frames below use T_R_K = identity
  h.T_K_H = pose_from_ypr(centre_R, kPi + yaw_rad, pitch_rad, 0) * Eigen::Translation3d(0.1, 0, 0);
  return h;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return rad2deg(Eigen::AngleAxisd(a.transpose() * b).angle());
}

// Measurement noise: a random small rotation of sigma deg per axis and sigma_m per axis of centre.
HeadPose noisy(const HeadPose& h, std::mt19937_64& g, double sigma_deg, double sigma_m) {
  std::normal_distribution<double> n(0, 1);
  HeadPose m = h;
  const Eigen::Vector3d w(n(g), n(g), n(g));
  const Eigen::Vector3d dp(n(g), n(g), n(g));
  const Eigen::Matrix3d dR = Eigen::AngleAxisd(deg2rad(sigma_deg) * w.norm(), w.normalized()).toRotationMatrix();
  m.centre_K += sigma_m * dp;
  m.T_K_H.linear() = dR * h.T_K_H.linear();
  m.T_K_H.translation() = m.centre_K + m.T_K_H.linear() * Eigen::Vector3d(0.1, 0, 0);
  return m;
}

struct Errors {
  double raw = 0, smoothed = 0;
};

// Mean angle error of the raw and the smoothed poses over frames [skip, frames).
Errors run(HeadPoseSmoother& s, int frames, int skip, const std::function<HeadPose(int)>& truth, double sigma_deg) {
  std::mt19937_64 g(7);
  Errors e;
  for (int k = 0; k < frames; ++k) {
    HeadPoses in;
    in.index = k;
    const HeadPose t = truth(k);
    in.heads.push_back(noisy(t, g, sigma_deg, 0.01));
    const HeadPoses out = s.update(in);
    EXPECT_EQ(out.heads.size(), 1u);
    if (k < skip || out.heads.empty()) continue;
    e.raw += angle_between(in.heads[0].T_K_H.linear(), t.T_K_H.linear()) / (frames - skip);
    e.smoothed += angle_between(out.heads[0].T_K_H.linear(), t.T_K_H.linear()) / (frames - skip);
  }
  return e;
}

}  // namespace

TEST(HeadPoseSmoother, StillHeadNoiseIsReduced) {
  HeadPoseSmoother s(SmootherParams{});
  const HeadPose still = head_at({2.0, 0.4, 0.35}, deg2rad(20));
  const Errors e = run(s, 150, 30, [&](int) { return still; }, 5.0);
  // 5 deg per axis: the raw mean angle error is about 8 deg. With the default angular
  // acceleration (400 deg/s^2, fast enough for a head turning to the next object) the
  // steady-state gain keeps about 54% of it (measured 4.3 of 7.9 deg).
  EXPECT_GT(e.raw, 6.0);
  EXPECT_LT(e.smoothed, 0.65 * e.raw);
}

TEST(HeadPoseSmoother, ConstantTurnIsFollowedWithoutLag) {
  HeadPoseSmoother s(SmootherParams{});
  // 60 deg/s, the speed of a person turning from one object on the table to the next.
  const auto turning = [](int k) { return head_at({2.0, 0.0, 0.35}, deg2rad(-40 + 2.0 * k)); };
  const Errors e = run(s, 40, 15, turning, 5.0);
  EXPECT_LT(e.smoothed, 0.75 * e.raw);
  // Noise-free, the constant-velocity model has no steady-state lag.
  HeadPoseSmoother exact(SmootherParams{});
  double last = 0;
  for (int k = 0; k < 40; ++k) {
    HeadPoses in;
    in.index = k;
    in.heads.push_back(turning(k));
    last = angle_between(exact.update(in).heads.at(0).T_K_H.linear(), turning(k).T_K_H.linear());
  }
  EXPECT_LT(last, 0.2);
}

TEST(HeadPoseSmoother, IdsStayWithThePersonWhateverTheOrder) {
  HeadPoseSmoother s(SmootherParams{});
  const HeadPose alice = head_at({2.0, 0.42, 0.33}, 0.3), bob = head_at({1.95, -0.45, 0.39}, -0.5);
  int alice_id = -1, bob_id = -1;
  for (int k = 0; k < 20; ++k) {
    HeadPoses in;
    in.index = k;
    // The estimator reports them in either order, with its own (meaningless) ids.
    in.heads = k % 2 ? std::vector<HeadPose>{alice, bob} : std::vector<HeadPose>{bob, alice};
    in.heads[0].id = 0;
    in.heads[1].id = 1;
    const HeadPoses out = s.update(in);
    ASSERT_EQ(out.heads.size(), 2u);
    for (const HeadPose& h : out.heads) {
      int& id = h.centre_K.y() > 0 ? alice_id : bob_id;
      if (k == 0) id = h.id;
      EXPECT_EQ(h.id, id) << "frame " << k;
    }
  }
  EXPECT_NE(alice_id, bob_id);
  // Bob leaves for longer than max_missed frames and comes back: a new id; Alice keeps hers.
  for (int k = 20; k < 30; ++k) {
    HeadPoses in;
    in.index = k;
    in.heads = {alice};
    const HeadPoses out = s.update(in);
    ASSERT_EQ(out.heads.size(), 1u);
    EXPECT_EQ(out.heads[0].id, alice_id);
  }
  HeadPoses in;
  in.index = 30;
  in.heads = {bob, alice};
  const HeadPoses out = s.update(in);
  ASSERT_EQ(out.heads.size(), 2u);
  EXPECT_EQ(out.heads[0].id, alice_id);
  EXPECT_GT(out.heads[1].id, bob_id);
}

TEST(HeadPoseSmoother, FramesAreInTheInputCameraFrame) {
  HeadPoseSmoother s(SmootherParams{});
  HeadPoses in;
  in.T_R_K = camera_mount(0.575, deg2rad(26));
  const HeadPose h_R = head_at({2.0, 0.1, 0.35}, 0.2);
  HeadPose h_K = h_R;
  h_K.centre_K = in.T_R_K.inverse() * h_R.centre_K;
  h_K.T_K_H = in.T_R_K.inverse() * h_R.T_K_H;
  in.heads = {h_K};
  const HeadPoses out = s.update(in);
  ASSERT_EQ(out.heads.size(), 1u);
  EXPECT_LT((out.heads[0].centre_K - h_K.centre_K).norm(), 1e-9);
  EXPECT_LT((out.heads[0].T_K_H.matrix() - h_K.T_K_H.matrix()).norm(), 1e-9);
  EXPECT_TRUE(out.T_R_K.isApprox(in.T_R_K));
}

TEST(HeadPoseSmoother, ANewSequenceStartsOver) {
  HeadPoseSmoother s(SmootherParams{});
  HeadPoses in;
  in.index = 5;
  in.heads = {head_at({2.0, 0.0, 0.35}, 0.0)};
  const int first = s.update(in).heads.at(0).id;
  in.index = 0;   // index went back: a new sequence, the old track is gone
  in.heads = {head_at({2.0, 0.0, 0.35}, 1.0)};
  const HeadPoses out = s.update(in);
  ASSERT_EQ(out.heads.size(), 1u);
  EXPECT_NE(out.heads[0].id, first);
  EXPECT_LT(angle_between(out.heads[0].T_K_H.linear(), in.heads[0].T_K_H.linear()), 1e-6);
  EXPECT_EQ(s.tracks().size(), 1u);
}

TEST(HeadPoseSmoother, NonFiniteHeadsAreIgnored) {
  HeadPoseSmoother s(SmootherParams{});
  HeadPoses in;
  HeadPose bad = head_at({2.0, 0.0, 0.35}, 0.0);
  bad.centre_K.x() = NAN;
  in.heads = {bad};
  EXPECT_TRUE(s.update(in).heads.empty());
  EXPECT_TRUE(s.tracks().empty());
}

TEST(HeadPoseSmoother, BadParametersAreClearErrors) {
  SmootherParams p;
  p.fps = 0;
  try {
    HeadPoseSmoother s(p);
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("fps"), std::string::npos) << e.what();
  }
  p = SmootherParams{};
  p.max_missed = -1;
  EXPECT_THROW(HeadPoseSmoother{p}, InvalidInput);
}

TEST(SmoothNode, SmoothsThroughTheHarness) {
  perspecta::testing::Harness h(std::make_unique<SmoothNode>(), "smooth");
  h.param("angle_noise_deg", 5.0).open();
  HeadPoseSmoother reference(SmootherParams{});
  std::mt19937_64 g(3);
  for (int k = 0; k < 10; ++k) {
    auto in = std::make_shared<HeadPoses>();
    in->index = k;
    in->heads = {noisy(head_at({2.0, 0.0, 0.35}, 0.1), g, 5.0, 0.01)};
    h.push("heads", in);
    h.tick();
    const auto out = h.output<HeadPoses>("heads");
    ASSERT_TRUE(out);
    const HeadPoses want = reference.update(*in);
    ASSERT_EQ(out->heads.size(), 1u);
    EXPECT_LT((out->heads[0].T_K_H.matrix() - want.heads[0].T_K_H.matrix()).norm(), 1e-12);
  }
}

TEST(SmoothNode, OutOfRangeParameterIsRejected) {
  perspecta::testing::Harness h(std::make_unique<SmoothNode>(), "smooth");
  h.param("fps", -1.0);
  EXPECT_THROW(h.open(), InvalidInput);
}
