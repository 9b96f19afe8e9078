#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/eval/tracking_metrics.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {
std::shared_ptr<ObjectTrack> track(double x, double y, bool valid = true, std::int64_t index = 0) {
  auto t = std::make_shared<ObjectTrack>();
  t->index = index;
  t->valid = valid;
  t->box = {x, y, 40, 30};
  t->point = {x + 20, y + 15};
  t->score = 0.9;
  return t;
}
std::shared_ptr<ObjectPose> pose(const Eigen::Vector3d& t, double yaw_deg, bool valid = true) {
  auto p = std::make_shared<ObjectPose>();
  p->valid = valid;
  p->T_K_O = pose_from_ypr(t, deg2rad(yaw_deg), 0, 0);
  return p;
}
double metric(const Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m.values)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return 0;
}
}  // namespace

TEST(TrackingErrors, CentrePointPositionAndOrientation) {
  auto t = track(103, 104);
  t->point = {120, 119};
  const auto truth = track(100, 100);
  const auto p = pose({1.0, 0.2, 0.1}, 30), q = pose({1.003, 0.2, 0.104}, 20);
  const auto e = eval::tracking_errors(*t, *truth, p.get(), q.get(), 10);
  EXPECT_NEAR(e.centre_error_px, 5.0, 1e-12);
  EXPECT_NEAR(e.point_error_px, std::hypot(0, 4), 1e-12);
  EXPECT_FALSE(e.lost);
  EXPECT_NEAR(e.position_error_mm, 5.0, 1e-9);
  EXPECT_NEAR(e.orientation_error_deg, 10.0, 1e-9);
  EXPECT_TRUE(eval::tracking_errors(*track(120, 100), *truth, nullptr, nullptr, 10).lost);
  EXPECT_TRUE(eval::tracking_errors(*track(100, 100, false), *truth, nullptr, nullptr, 10).lost);
  EXPECT_TRUE(std::isnan(eval::tracking_errors(*t, *truth, nullptr, q.get(), 10).position_error_mm));
  EXPECT_TRUE(std::isnan(eval::tracking_errors(*t, *truth, pose({1, 0, 0}, 0, false).get(), q.get(), 10).orientation_error_deg));
  EXPECT_TRUE(std::isnan(eval::tracking_errors(*t, *track(0, 0, false), nullptr, nullptr, 10).centre_error_px));
}

TEST(TrackingEvaluator, EmitsNamedMetricsPerFrame) {
  perspecta::testing::Harness h(std::make_unique<eval::TrackingEvaluator>());
  h.param("lost_px", 4.0).open();
  h.push("track", track(103, 104, true, 5)).push("truth_track", track(100, 100, true, 5));
  h.push("pose", pose({1, 0, 0}, 0)).push("truth_pose", pose({1, 0, 0.002}, 3));
  h.tick();
  auto m = h.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 5);
  EXPECT_NEAR(metric(*m, "centre_error_px"), 5.0, 1e-12);
  EXPECT_EQ(metric(*m, "lost"), 1.0);
  EXPECT_NEAR(metric(*m, "position_error_mm"), 2.0, 1e-9);
  EXPECT_NEAR(metric(*m, "orientation_error_deg"), 3.0, 1e-9);
  EXPECT_NEAR(metric(*m, "score"), 0.9, 1e-12);
  EXPECT_EQ(metric(*m, "demonstration"), 0.0);
  // The demonstration is the true track's sequence number, also where the truth is not visible.
  auto later = track(100, 100, true, 7);
  later->sequence = 3;
  h.push("track", track(100, 100, true, 7)).push("truth_track", later);
  h.tick();
  EXPECT_EQ(metric(*h.output<Metrics>("metrics"), "demonstration"), 3.0);
  // Without poses the pose errors are NaN; an invisible truth makes everything NaN.
  h.push("track", track(100, 100, true, 8)).push("truth_track", track(100, 100, false, 8));
  h.tick();
  m = h.output<Metrics>("metrics");
  EXPECT_TRUE(std::isnan(metric(*m, "centre_error_px")));
  EXPECT_TRUE(std::isnan(metric(*m, "lost")));
  EXPECT_TRUE(std::isnan(metric(*m, "position_error_mm")));
}

TEST(TrackingEvaluator, MismatchedFramesAreAnError) {
  perspecta::testing::Harness h(std::make_unique<eval::TrackingEvaluator>());
  h.open();
  h.push("track", track(0, 0, true, 1)).push("truth_track", track(0, 0, true, 2));
  EXPECT_THROW(h.tick(), RuntimeFailure);
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp).
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_tracking(perspecta::testing::Harness& h, int t) {
  h.push("track", track(100 + 2 * t, 50, true, t)).push("truth_track", track(101 + t, 50, true, t));
  h.push("pose", pose({0.5, 0.0, 1.0}, 10.0 + t)).push("truth_pose", pose({0.5, 0.01, 1.0}, 12.0));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Tracking, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "tracking", [] { return std::make_unique<eval::TrackingEvaluator>(); }, feed_tracking}),
                         perspecta::testing::conformance::evaluator_case_name);
