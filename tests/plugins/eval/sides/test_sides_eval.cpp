#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/eval/sides_eval.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::eval;

namespace {
SideMatrix sides(std::vector<int> heads, std::vector<int> objects, std::vector<Side> s, std::vector<double> az_deg) {
  SideMatrix m;
  m.heads = int(heads.size());
  m.objects = int(objects.size());
  m.head_ids = heads;
  m.object_ids = objects;
  m.object_labels.resize(objects.size(), "x");
  m.sides = s;
  for (double a : az_deg) m.azimuth_rad.push_back(deg2rad(a));
  return m;
}
}  // namespace

TEST(SidesEval, ConfusionAndAzimuthError) {
  const SideMatrix truth = sides({1}, {5, 6, 7}, {Side::left, Side::central, Side::right}, {30, 2, -179});
  const SideMatrix est = sides({1}, {7, 6, 5}, {Side::right, Side::left, Side::left}, {179, 10, 34});
  const SideCounts c = compare_sides(est, truth);
  EXPECT_EQ(c.total(), 3);
  EXPECT_EQ(c.correct(), 2);
  EXPECT_EQ(c.confusion[std::size_t(Side::central)][std::size_t(Side::left)], 1);
  // errors: object 7 -179 vs 179 -> 2 deg (wraps), object 6 8 deg, object 5 4 deg.
  EXPECT_NEAR(c.mean_abs_azimuth_error_deg(), 14.0 / 3.0, 1e-9);
}

TEST(SidesEval, PositionMatchingNeedsTheHeads) {
  perspecta::testing::Harness h(std::make_unique<SidesEvaluator>());
  h.param("match", "position").open();
  auto truth = std::make_shared<SceneTruth>();
  truth->sides = sides({1}, {5}, {Side::left}, {20});
  HeadPose th;
  th.id = 1;
  th.T_K_H.translation() = Eigen::Vector3d(2, 0, 0);
  truth->heads.heads.push_back(th);
  h.push("truth", truth);
  h.push("sides", std::make_shared<SideMatrix>(sides({0}, {5}, {Side::left}, {22})));
  EXPECT_THROW(h.tick(), InvalidInput);
  auto heads = std::make_shared<HeadPoses>();
  HeadPose eh;
  eh.id = 0;
  eh.T_K_H.translation() = Eigen::Vector3d(2.05, 0, 0);
  heads->heads.push_back(eh);
  h.push("truth", truth);
  h.push("sides", std::make_shared<SideMatrix>(sides({0}, {5}, {Side::left}, {22})));
  h.push("heads", heads);
  h.tick();
  auto m = h.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  std::map<std::string, double> v(m->values.begin(), m->values.end());
  EXPECT_DOUBLE_EQ(v["accuracy"], 1.0);
  EXPECT_NEAR(v["mean_abs_azimuth_error_deg"], 2.0, 1e-9);
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp).
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_sides(perspecta::testing::Harness& h, int t) {
  auto truth = std::make_shared<SceneTruth>();
  truth->index = t;
  truth->sides = sides({1}, {5, 6, 7}, {Side::left, Side::central, Side::right}, {30, 2, -40});
  h.push("truth", truth);
  h.push("sides", std::make_shared<SideMatrix>(sides({1}, {5, 6, 7}, {Side::left, Side::left, Side::right},
                                                     {28.0 + t, 12, -41})));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Sides, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "sides", [] { return std::make_unique<SidesEvaluator>(); }, feed_sides}),
                         perspecta::testing::conformance::evaluator_case_name);
