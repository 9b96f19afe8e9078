#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/eval/visibility_eval.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::eval;

namespace {
VisibilityMatrix matrix(std::vector<int> heads, std::vector<int> objects, std::vector<bool> vis,
                        std::vector<Eigen::Vector3d> noses = {}) {
  VisibilityMatrix m;
  m.heads = int(heads.size());
  m.objects = int(objects.size());
  m.head_ids = heads;
  m.object_ids = objects;
  m.object_labels.resize(objects.size(), "x");
  m.traces.resize(vis.size());
  for (std::size_t k = 0; k < vis.size(); ++k) {
    m.traces[k].visible = vis[k];
    if (!noses.empty()) m.traces[k].from_K = noses[k / objects.size()];
  }
  return m;
}
}  // namespace

TEST(VisibilityEval, CountsTheConfusionById) {
  // Truth: head 1 sees object 5, not 6; head 2 sees both.
  const VisibilityMatrix truth = matrix({1, 2}, {5, 6}, {true, false, true, true});
  // Estimate with heads and objects in another order: head 2 first, objects 6, 5.
  const VisibilityMatrix est = matrix({2, 1}, {6, 5}, {false, true, true, true});
  const VisibilityCounts c = compare_visibility(est, truth);
  // head 2: obj 6 est occluded / true visible (fn); obj 5 visible/visible (tp).
  // head 1: obj 6 est visible / true occluded (fp); obj 5 visible/visible (tp).
  EXPECT_EQ(c.tp, 2);
  EXPECT_EQ(c.fn, 1);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.tn, 0);
  EXPECT_DOUBLE_EQ(c.accuracy(), 0.5);
  EXPECT_EQ(c.unmatched, 0);
  EXPECT_EQ(c.missed, 0);
}

TEST(VisibilityEval, UnmatchedAndMissedPairs) {
  const VisibilityMatrix truth = matrix({1, 2}, {5, 6}, {true, false, true, true});
  const VisibilityMatrix est = matrix({1, 7}, {5}, {true, false});
  const VisibilityCounts c = compare_visibility(est, truth);
  EXPECT_EQ(c.total(), 1);
  EXPECT_EQ(c.tp, 1);
  EXPECT_EQ(c.unmatched, 1);   // head 7 does not exist
  EXPECT_EQ(c.missed, 3);      // head 2 and object 6 never estimated
  EXPECT_TRUE(std::isnan(compare_visibility(matrix({}, {}, {}), matrix({}, {}, {})).accuracy()));
}

TEST(VisibilityEval, MatchesEstimatedHeadsByNosePosition) {
  const VisibilityMatrix truth = matrix({1, 2}, {5}, {true, false}, {{2, 0.5, 0}, {2, -0.5, 0}});
  // An estimator numbering heads 0, 1 in the other order, 3 cm off.
  const VisibilityMatrix est = matrix({0, 1}, {5}, {false, true}, {{2.02, -0.48, 0}, {2.0, 0.53, 0}});
  EXPECT_EQ(compare_visibility(est, truth).total(), 1);   // by id: only "1" pairs, wrongly
  const VisibilityCounts c = compare_visibility(est, truth, {HeadPairing::position, 0.1});
  EXPECT_EQ(c.total(), 2);
  EXPECT_DOUBLE_EQ(c.accuracy(), 1.0);
  const VisibilityCounts far = compare_visibility(est, truth, {HeadPairing::position, 0.01});
  EXPECT_EQ(far.total(), 0);
  EXPECT_EQ(far.unmatched, 2);
}

TEST(VisibilityEval, NodeEmitsMetricsPerFrame) {
  perspecta::testing::Harness h(std::make_unique<VisibilityEvaluator>());
  h.open();
  auto truth = std::make_shared<SceneTruth>();
  truth->index = 3;
  truth->visibility = matrix({1}, {5, 6, 7}, {true, false, true});
  h.push("truth", truth);
  h.push("visibility", std::make_shared<VisibilityMatrix>(matrix({1}, {5, 6, 7}, {true, true, true})));
  h.tick();
  auto m = h.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 3);
  std::map<std::string, double> v(m->values.begin(), m->values.end());
  EXPECT_NEAR(v["accuracy"], 2.0 / 3.0, 1e-12);
  EXPECT_EQ(v["false_visible"], 1);
  EXPECT_EQ(v["pairs"], 3);
  h.finish();
  EXPECT_EQ(static_cast<VisibilityEvaluator&>(h.node()).totals().total(), 3);
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp).
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_visibility(perspecta::testing::Harness& h, int t) {
  auto truth = std::make_shared<SceneTruth>();
  truth->index = t;
  truth->visibility = matrix({1, 2}, {5, 6}, {true, false, t % 2 == 0, true});
  h.push("truth", truth);
  h.push("visibility", std::make_shared<VisibilityMatrix>(matrix({1, 2}, {5, 6}, {true, true, true, true})));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Visibility, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "visibility", [] { return std::make_unique<VisibilityEvaluator>(); }, feed_visibility}),
                         perspecta::testing::conformance::evaluator_case_name);
