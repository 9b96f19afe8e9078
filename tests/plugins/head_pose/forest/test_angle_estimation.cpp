// Steps 6-8 of forest_estimator.hpp against the forest's centre bias: votes weighted by
// their leaf's angle spread or left out, the mode of the angle votes instead of their mean,
// and the calibration the forest file holds; and the release's procedure left as it was.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/head_pose/release_convention.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

std::shared_ptr<Forest> one_leaf_forest(bool spreads) {
  auto f = std::make_shared<Forest>();
  Tree t;
  t.nodes.resize(1);
  t.nodes[0].leaf = 0;
  t.leaves.resize(1);
  f->trees = {t};
  f->has_angle_spread = spreads;
  return f;
}

// 62 votes at one head centre: 42 agree on yaw 30 deg (29, 30, 31; leaf spread 3 deg), 20 from
// wide leaves (spread 25 deg) say yaw 0, as a centre-biased forest would.
std::vector<Vote> biased_votes() {
  std::vector<Vote> v;
  for (int i = 0; i < 42; ++i) v.push_back({{0, 0, 1000}, {10.f, 30.f + float(i % 3 - 1), 0.f}, 3.f});
  for (int i = 0; i < 20; ++i) v.push_back({{0, 0, 1000}, {10.f, 0.f, 0.f}, 25.f});
  return v;
}

EstimatorParams few_votes(double floor, double max_spread, double radius) {
  EstimatorParams p;
  p.head_threshold = 25.0;   // 25 * 1 tree / 25 = 1 vote
  p.angle_weight_floor_deg = floor;
  p.max_angle_spread_deg = max_spread;
  p.angle_mode_radius_deg = radius;
  return p;
}

double yaw_of(const std::vector<ForestHead>& heads) {
  EXPECT_EQ(heads.size(), 1u);
  return heads.empty() ? 0.0 : heads[0].pose.yaw_deg;
}

}  // namespace

TEST(AngleEstimation, MeanWeightsSpreadsAndModeOnBiasedVotes) {
  const auto votes = biased_votes();
  const auto f = one_leaf_forest(true);
  const double mean = 42.0 * 30.0 / 62.0;
  // The release's mean.
  EXPECT_NEAR(yaw_of(ForestEstimator(f, few_votes(0, 0, 0)).cluster_votes(votes)), mean, 1e-4);
  // Inverse-variance weights (floor 1 deg): 42/10 against 20/626.
  const double w1 = 1.0 / (9 + 1), w2 = 1.0 / (625 + 1);
  EXPECT_NEAR(yaw_of(ForestEstimator(f, few_votes(1, 0, 0)).cluster_votes(votes)), 42 * w1 * 30 / (42 * w1 + 20 * w2),
              1e-3);
  // Wide leaves left out: exactly the agreeing votes.
  EXPECT_NEAR(yaw_of(ForestEstimator(f, few_votes(0, 10, 0)).cluster_votes(votes)), 30.0, 1e-4);
  // The mode (mean shift, 15 deg): from the mean (20.3) to the 42 votes at 30.
  EXPECT_NEAR(yaw_of(ForestEstimator(f, few_votes(0, 0, 15)).cluster_votes(votes)), 30.0, 1e-4);
  // Pitch, on which all votes agree, and the detection (all 60 votes) are unchanged.
  const auto heads = ForestEstimator(f, few_votes(1, 10, 15)).cluster_votes(votes);
  ASSERT_EQ(heads.size(), 1u);
  EXPECT_NEAR(heads[0].pose.pitch_deg, 10.0, 1e-4);
  EXPECT_EQ(heads[0].votes, 62);
}

TEST(AngleEstimation, WithoutStoredSpreadsEveryVoteCounts) {
  // Version 1 files and the release's trees: the spread settings have nothing to act on.
  const auto votes = biased_votes();
  const auto f = one_leaf_forest(false);
  const double mean = 42.0 * 30.0 / 62.0;
  EXPECT_NEAR(yaw_of(ForestEstimator(f, few_votes(1, 10, 0)).cluster_votes(votes)), mean, 1e-4);
  // Leaving out every vote falls back to all of them.
  EXPECT_NEAR(yaw_of(ForestEstimator(one_leaf_forest(true), few_votes(0, 1, 0)).cluster_votes(votes)), mean, 1e-4);
}

TEST(AngleEstimation, NegativeSettingsTakeTheForestsOwn) {
  auto f = one_leaf_forest(true);
  f->estimation = {0.0, 10.0, 0.0};
  EstimatorParams p = few_votes(-1, -1, -1);
  const ForestEstimator est(f, p);
  EXPECT_DOUBLE_EQ(est.params().max_angle_spread_deg, 10.0);
  EXPECT_DOUBLE_EQ(est.params().angle_mode_radius_deg, 0.0);
  EXPECT_NEAR(yaw_of(est.cluster_votes(biased_votes())), 30.0, 1e-4);
  // The release's trees carry no settings: the release's mean (default parameters).
  const ForestEstimator release(one_leaf_forest(false), few_votes(-1, -1, -1));
  EXPECT_DOUBLE_EQ(release.params().angle_weight_floor_deg, 0.0);
  EXPECT_DOUBLE_EQ(release.params().max_angle_spread_deg, 0.0);
  EXPECT_DOUBLE_EQ(release.params().angle_mode_radius_deg, 0.0);
}

TEST(AngleEstimation, CalibrationMapsFacingYawAndPitchAndKeepsRoll) {
  ReleasePose p;
  p.centre_mm = {10, 20, 1200};
  p = with_facing_ypr_deg(p, {20.0, 5.0, 3.0});
  const Eigen::Vector3d before = facing_ypr_deg(p);
  EXPECT_NEAR(before[0], 20.0, 1e-9);
  EXPECT_NEAR(before[1], 5.0, 1e-9);
  EXPECT_NEAR(before[2], 3.0, 1e-9);
  // A head facing the camera has facing yaw and pitch 0 (release angles 0).
  EXPECT_TRUE(facing_ypr_deg(ReleasePose{}).isZero(1e-9));
  const AngleCalibration c{true, -10.0, 2.5, 1.0, 1.2};
  const ReleasePose q = calibrated(p, c);
  const Eigen::Vector3d after = facing_ypr_deg(q);
  EXPECT_NEAR(after[0], 1.0 + 1.2 * 20.0, 1e-9);
  EXPECT_NEAR(after[1], -10.0 + 2.5 * 5.0, 1e-9);
  EXPECT_NEAR(after[2], 3.0, 1e-9);
  EXPECT_TRUE(q.centre_mm.isApprox(p.centre_mm));
  // Absent: no change; in the estimator, switchable by `calibrate`.
  const ReleasePose same = calibrated(p, AngleCalibration{});
  EXPECT_DOUBLE_EQ(same.yaw_deg, p.yaw_deg);
  auto f = one_leaf_forest(true);
  f->calibration = c;
  EstimatorParams on = few_votes(0, 0, 0), off = on;
  off.calibrate = false;
  const auto votes = biased_votes();
  const ReleasePose raw = ForestEstimator(f, off).cluster_votes(votes)[0].pose;
  const ReleasePose cal = ForestEstimator(f, on).cluster_votes(votes)[0].pose;
  EXPECT_NEAR(facing_ypr_deg(cal)[0], 1.0 + 1.2 * facing_ypr_deg(raw)[0], 1e-6);
  EXPECT_NEAR(facing_ypr_deg(cal)[1], -10.0 + 2.5 * facing_ypr_deg(raw)[1], 1e-6);
}

TEST(AngleEstimation, NonFiniteSettingsAreRejected) {
  EstimatorParams p;
  p.angle_mode_radius_deg = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ForestEstimator(one_leaf_forest(true), p), InvalidInput);
}
