#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "perspecta/eval/head_pose_eval.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::eval;

namespace {

HeadPose head(int id, const Eigen::Vector3d& centre_K, double yaw, double pitch = 0, double roll = 0) {
  HeadPose h;
  h.id = id;
  h.centre_K = centre_K;
  h.T_K_H.linear() = rotation_from_ypr(yaw, pitch, roll);
  h.T_K_H.translation() = centre_K + h.T_K_H.linear() * Eigen::Vector3d(0.07, 0, 0);
  return h;
}

double metric(const Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m.values)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

}  // namespace

TEST(HeadPoseEval, ErrorsOfAPairedHead) {
  HeadPoses truth, est;
  truth.heads.push_back(head(7, {2.0, 0.0, 0.0}, kPi));
  est.heads.push_back(head(0, {2.0, 0.003, 0.004}, kPi + deg2rad(10), deg2rad(-5)));
  const auto e = compare_head_poses(est, truth, 0.25);
  ASSERT_EQ(e.size(), 1u);
  ASSERT_TRUE(e[0].detected());
  EXPECT_NEAR(e[0].position_mm, 5.0, 1e-9);
  EXPECT_NEAR(e[0].yaw_deg, 10.0, 1e-6);
  EXPECT_NEAR(e[0].yaw_signed_deg, 10.0, 1e-6);
  EXPECT_NEAR(e[0].pitch_deg, 5.0, 1e-6);
  EXPECT_NEAR(e[0].roll_deg, 0.0, 1e-6);
  EXPECT_GT(e[0].angle_deg, 10.0);
  EXPECT_LT(e[0].angle_deg, 11.5);
  const Metrics m = head_pose_metrics(e, est, truth, true);
  EXPECT_EQ(metric(m, "detection"), 1.0);
  EXPECT_EQ(metric(m, "false_positives"), 0.0);
  EXPECT_NEAR(metric(m, "head7.yaw_error_deg"), 10.0, 1e-6);
}

TEST(HeadPoseEval, AnglesAreComparedInTheRobotFrame) {
  // The same physical head, estimated in a camera tilted 26 degrees down: yaw and pitch about R.
  const Eigen::Isometry3d T_R_K = camera_mount(0.575, deg2rad(26));
  HeadPoses truth, est;
  truth.T_R_K = est.T_R_K = T_R_K;
  HeadPose h = head(1, T_R_K.inverse() * Eigen::Vector3d(2, 0, 0), 0);
  h.T_K_H.linear() = T_R_K.linear().transpose() * rotation_from_ypr(kPi - deg2rad(30), 0, 0);
  truth.heads.push_back(h);
  HeadPose g = h;
  g.T_K_H.linear() = T_R_K.linear().transpose() * rotation_from_ypr(kPi - deg2rad(20), deg2rad(3), 0);
  est.heads.push_back(g);
  const auto e = compare_head_poses(est, truth, 0.25);
  ASSERT_TRUE(e[0].detected());
  EXPECT_NEAR(e[0].yaw_signed_deg, 10.0, 1e-6);
  EXPECT_NEAR(e[0].pitch_deg, 3.0, 1e-6);
}

TEST(HeadPoseEval, MissesAndFalsePositives) {
  HeadPoses truth, est;
  truth.heads.push_back(head(1, {2.0, 0.5, 0.0}, kPi));
  truth.heads.push_back(head(2, {2.0, -0.5, 0.0}, kPi));
  est.heads.push_back(head(0, {2.0, -0.48, 0.0}, kPi));
  est.heads.push_back(head(1, {3.0, 0.0, 0.0}, kPi));   // nothing there
  const auto e = compare_head_poses(est, truth, 0.25);
  EXPECT_FALSE(e[0].detected());
  EXPECT_TRUE(e[1].detected());
  EXPECT_EQ(e[1].estimate_index, 0);
  const Metrics m = head_pose_metrics(e, est, truth, false);
  EXPECT_EQ(metric(m, "detection"), 0.5);
  EXPECT_EQ(metric(m, "false_positives"), 1.0);
  EXPECT_NEAR(metric(m, "position_error_mm"), 20.0, 1e-9);
  // No heads at all: detection 0, errors undefined.
  const Metrics none = head_pose_metrics(compare_head_poses(HeadPoses{}, truth, 0.25), HeadPoses{}, truth, false);
  EXPECT_EQ(metric(none, "detection"), 0.0);
  EXPECT_TRUE(std::isnan(metric(none, "yaw_error_deg")));
}

TEST(HeadPoseEval, NearestPairsWin) {
  HeadPoses truth, est;
  truth.heads.push_back(head(1, {2.0, 0.0, 0.0}, kPi));
  est.heads.push_back(head(0, {2.0, 0.2, 0.0}, kPi));
  est.heads.push_back(head(1, {2.0, 0.01, 0.0}, kPi));
  const auto e = compare_head_poses(est, truth, 0.25);
  EXPECT_EQ(e[0].estimate_index, 1);
}

TEST(HeadPoseEval, NodeReadsSceneTruthOrTruthHeads) {
  perspecta::testing::Harness h(std::make_unique<HeadPoseEvaluator>());
  h.open();
  auto est = std::make_shared<HeadPoses>();
  est->index = 4;
  est->heads.push_back(head(0, {2.0, 0.0, 0.0}, kPi));
  auto st = std::make_shared<SceneTruth>();
  st->heads.heads.push_back(head(3, {2.0, 0.0, 0.01}, kPi));
  h.push("heads", est).push("truth", st);
  h.tick();
  auto m = h.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 4);
  EXPECT_EQ(metric(*m, "detection"), 1.0);
  EXPECT_NEAR(metric(*m, "position_error_mm"), 10.0, 1e-9);
  auto th = std::make_shared<HeadPoses>();
  th->heads.push_back(head(3, {2.0, 0.0, 0.02}, kPi));
  h.push("heads", est).push("truth", st).push("truth_heads", th);
  h.tick();
  EXPECT_NEAR(metric(*h.output<Metrics>("metrics"), "position_error_mm"), 20.0, 1e-9);
  h.push("heads", est);
  EXPECT_THROW(h.tick(), RuntimeFailure);
}

TEST(HeadPoseEval, HorizontalErrorOfTheFocalPointLookedAt) {
  // Paper A Fig. 8: a head at 2 m facing the robot (yaw pi) looks at the focal point straight
  // ahead of it; two more focal points 30 degrees to either side and one unrelated object.
  // An estimate turned 10 degrees sees the looked-at point at 10 degrees azimuth.
  HeadPoses truth, est;
  truth.heads.push_back(head(0, {2.0, 0.0, 0.0}, kPi));
  est.heads.push_back(head(0, {2.0, 0.0, 0.0}, kPi + deg2rad(10)));
  const Eigen::Vector3d nose = truth.heads[0].nose_K();
  est.heads[0].T_K_H.translation() = nose;   // the same nose tip: the azimuth is the yaw error alone
  Objects objects;
  const auto add = [&](const std::string& label, double az_deg) {
    Object o;
    o.label = label;
    o.position_R = nose + Eigen::Vector3d(-std::cos(deg2rad(az_deg)), std::sin(deg2rad(az_deg)), 0.0);
    objects.objects.push_back(o);
  };
  add("focal_left", 30);
  add("focal_centre", 0);
  add("focal_right", -30);
  add("cup", 2);
  EXPECT_NEAR(focal_horizontal_error_deg(est.heads[0], est.T_R_K, truth.heads[0], truth.T_R_K, objects, "focal_"),
              10.0, 1e-6);
  EXPECT_NEAR(focal_horizontal_error_deg(truth.heads[0], truth.T_R_K, truth.heads[0], truth.T_R_K, objects, "focal_"),
              0.0, 1e-6);
  EXPECT_TRUE(std::isnan(
      focal_horizontal_error_deg(est.heads[0], est.T_R_K, truth.heads[0], truth.T_R_K, objects, "target_")));

  perspecta::testing::Harness h(std::make_unique<HeadPoseEvaluator>());
  h.param("focal_prefix", std::string("focal_"));
  h.open();
  auto e = std::make_shared<HeadPoses>(est);
  auto st = std::make_shared<SceneTruth>();
  st->heads = truth;
  st->objects = objects;
  h.push("heads", e).push("truth", st);
  h.tick();
  EXPECT_NEAR(metric(*h.output<Metrics>("metrics"), "horizontal_error_deg"), 10.0, 1e-6);
  // Without the scene truth the prefix cannot be resolved: a clear error naming it.
  h.push("heads", e).push("truth_heads", std::make_shared<HeadPoses>(truth));
  try {
    h.tick();
    ADD_FAILURE() << "expected an error";
  } catch (const InvalidInput& x) {
    EXPECT_NE(std::string(x.what()).find("focal_prefix 'focal_'"), std::string::npos) << x.what();
  }
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp).
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_head_poses(perspecta::testing::Harness& h, int t) {
  auto est = std::make_shared<HeadPoses>();
  est->index = t;
  est->heads.push_back(head(0, {2.0, 0.0, 0.01 * t}, kPi));
  est->heads.push_back(head(1, {3.5, 1.0, 0.0}, kPi));   // a false positive
  auto st = std::make_shared<SceneTruth>();
  st->index = t;
  st->heads.heads.push_back(head(3, {2.0, 0.0, 0.0}, kPi - 0.1));
  h.push("heads", est).push("truth", st);
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(HeadPose, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "head_pose", [] { return std::make_unique<HeadPoseEvaluator>(); }, feed_head_poses}),
                         perspecta::testing::conformance::evaluator_case_name);
