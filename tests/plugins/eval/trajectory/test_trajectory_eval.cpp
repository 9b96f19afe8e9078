#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/eval/trajectory_eval.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {
Trajectory curve(int n, double offset, double warp, const std::string& name = "c") {
  Trajectory t;
  t.name = name;
  t.dims = {"x", "y", "yaw"};
  t.samples.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double u = double(i) / (n - 1);
    const double s = u + warp * std::sin(3.14159265358979 * u) / 3.14159265358979;
    t.t.push_back(i * 0.01);
    t.samples.row(i) << std::cos(3 * s) + offset, std::sin(2 * s), 5.0 * s;
  }
  return t;
}
double value(const Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m.values)
    if (k == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}
}  // namespace

TEST(TrajectoryMetrics, ZeroForIdenticalAndOffsetForShifted) {
  const Trajectory a = curve(300, 0, 0);
  const Metrics same = eval::trajectory_metrics(a, {a}, {"x", "y"}, -1);
  EXPECT_EQ(value(same, "rmse_aligned"), 0.0);
  EXPECT_EQ(value(same, "dtw_distance"), 0.0);
  EXPECT_EQ(value(same, "rmse_time_normalised"), 0.0);
  const Metrics shifted = eval::trajectory_metrics(a, {curve(300, 0.01, 0, "ref")}, {"x", "y"}, -1);
  // DTW may slide along the curve: the aligned error is at most the offset.
  EXPECT_GT(value(shifted, "rmse_aligned"), 0.003);
  EXPECT_LT(value(shifted, "rmse_aligned"), 0.0101);
  EXPECT_NEAR(value(shifted, "rmse_time_normalised"), 0.01, 1e-9);
  EXPECT_NEAR(value(shifted, "rmse_aligned/ref"), value(shifted, "rmse_aligned"), 1e-15);
}

TEST(TrajectoryMetrics, DtwDiscountsTimingTimeNormalisationDoesNot) {
  const Trajectory a = curve(400, 0, 0), b = curve(350, 0, 0.4);
  const Metrics m = eval::trajectory_metrics(a, {b}, {"x", "y"}, -1);
  EXPECT_LT(value(m, "rmse_aligned"), 0.01);
  EXPECT_GT(value(m, "rmse_time_normalised"), 0.1);
  // Averages over several references.
  const Metrics two = eval::trajectory_metrics(a, {a, curve(300, 0.02, 0)}, {"x", "y"}, -1);
  EXPECT_NEAR(value(two, "rmse_time_normalised"), 0.01, 1e-5);   // linear resampling of 300 vs 400 samples
}

TEST(TrajectoryMetrics, ColumnsAndErrors) {
  const Trajectory a = curve(100, 0, 0);
  EXPECT_THROW(eval::trajectory_metrics(a, {}, {}, -1), InvalidInput);
  EXPECT_THROW(eval::trajectory_metrics(a, {a}, {"z"}, -1), InvalidInput);
  const Metrics all = eval::trajectory_metrics(a, {curve(100, 0.03, 0)}, {}, -1);
  EXPECT_NEAR(value(all, "rmse_time_normalised"), 0.03, 1e-9);
}

TEST(TrajectoryEvaluatorNode, ReferenceFirstTrajectoryAtTheEnd) {
  perspecta::testing::Harness h(std::make_unique<eval::TrajectoryEvaluator>(), "eval");
  h.param("columns", ParamValue(std::vector<std::string>{"x", "y"}));
  h.open();
  auto refs = std::make_shared<TrajectorySet>();
  refs->trajectories = {curve(200, 0.01, 0, "held 5"), curve(220, -0.01, 0.2, "held 6")};
  h.push("reference", refs);
  h.tick();
  h.push("trajectory", std::make_shared<Trajectory>(curve(210, 0, 0.1)));
  h.finish();
  auto m = h.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  // A 1 cm offset: DTW may slide along the curve, so the aligned error is at most the offset.
  for (const char* k : {"rmse_aligned/held 5", "rmse_aligned/held 6"}) {
    EXPECT_GT(value(*m, k), 0.004) << k;
    EXPECT_LT(value(*m, k), 0.0105) << k;
  }
  EXPECT_TRUE(std::isfinite(value(*m, "dtw_distance")));
}

TEST(TrajectoryEvaluatorNode, MissingInputsAreClearErrors) {
  perspecta::testing::Harness a(std::make_unique<eval::TrajectoryEvaluator>(), "eval");
  a.open();
  a.tick();
  EXPECT_THROW(a.finish(), InvalidInput);
  perspecta::testing::Harness b(std::make_unique<eval::TrajectoryEvaluator>(), "eval");
  b.open();
  b.push("trajectory", std::make_shared<Trajectory>(curve(50, 0, 0)));
  b.tick();
  EXPECT_THROW(b.finish(), InvalidInput);
}

TEST(TrajectoryMetrics, CandidatesAreMatchedByTheirStart) {
  // Two modes 1 m apart; each reference must be scored against the one it starts next to.
  const Trajectory near0 = curve(200, 0.0, 0, "mode 0"), near1 = curve(200, 1.0, 0, "mode 1");
  const Metrics m = eval::trajectory_metrics(std::vector<Trajectory>{near0, near1},
                                             {curve(200, 1.0, 0.2, "b"), curve(200, 0.0, -0.2, "a")}, {"x", "y"}, -1);
  EXPECT_EQ(value(m, "candidate/b"), 1.0);
  EXPECT_EQ(value(m, "candidate/a"), 0.0);
  EXPECT_LT(value(m, "rmse_aligned"), 0.02);
}

// pairing in_order: candidate i against reference i, even where another candidate starts
// nearer (reproductions made from the references' own starts).
TEST(TrajectoryMetrics, InOrderPairsCandidateIWithReferenceI) {
  const Trajectory near0 = curve(200, 0.0, 0, "rep a"), near1 = curve(200, 0.005, 0, "rep b");
  const std::vector<Trajectory> refs{curve(200, 0.004, 0, "a"), curve(200, 0.005, 0, "b")};
  const Metrics nearest = eval::trajectory_metrics(std::vector<Trajectory>{near0, near1}, refs, {"x", "y"}, -1);
  EXPECT_EQ(value(nearest, "candidate/a"), 1.0);   // rep b starts nearer a
  const Metrics ordered = eval::trajectory_metrics(std::vector<Trajectory>{near0, near1}, refs, {"x", "y"}, -1, true);
  EXPECT_EQ(value(ordered, "candidate/a"), 0.0);
  EXPECT_EQ(value(ordered, "candidate/b"), 1.0);
  EXPECT_NEAR(value(ordered, "rmse_aligned/a"), 0.004, 1e-3);
  try {
    eval::trajectory_metrics(std::vector<Trajectory>{near0}, refs, {"x", "y"}, -1, true);
    FAIL() << "in_order with 1 candidate for 2 references";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("1 candidates for 2 references"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryEvaluator, EmptyCandidatesAreAClearError) {
  perspecta::testing::Harness h(std::make_unique<eval::TrajectoryEvaluator>());
  h.open();
  auto refs = std::make_shared<TrajectorySet>();
  refs->trajectories.push_back(curve(50, 0, 0));
  h.push("candidates", std::make_shared<TrajectorySet>()).push("reference", refs);
  h.tick();
  EXPECT_THROW(h.finish(), InvalidInput);
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp): it
// collects the trajectory and the references and reports at the end only.
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_trajectory(perspecta::testing::Harness& h, int t) {
  if (t == 0) {
    auto refs = std::make_shared<TrajectorySet>();
    refs->trajectories = {curve(120, 0.01, 0, "held 5"), curve(130, -0.01, 0.2, "held 6")};
    h.push("reference", refs);
  }
  h.push("trajectory", std::make_shared<Trajectory>(curve(110 + 5 * t, 0, 0.1)));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Trajectory, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "trajectory", [] { return std::make_unique<eval::TrajectoryEvaluator>(); },
                             feed_trajectory, {}, 3, false}),
                         perspecta::testing::conformance::evaluator_case_name);
