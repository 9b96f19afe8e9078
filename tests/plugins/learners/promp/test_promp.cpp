// ProMP: normalised basis, exact fit of what the basis spans, conditioning that follows the
// correlations of the demonstrations, the role's conformance.
#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/learning/promp.hpp"
#include "perspecta/learning/promp_node.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"
#include "perspecta/testing/conformance/trajectory_learner.hpp"

using namespace perspecta::learning;

using perspecta::testing::conformance::LearnerCase;
using perspecta::testing::conformance::TrajectoryLearnerConformance;

INSTANTIATE_TEST_SUITE_P(
    Promp, TrajectoryLearnerConformance,
    ::testing::Values(LearnerCase{
        "promp", [] { return std::make_unique<perspecta::PrompLearner>(); }}),
    perspecta::testing::conformance::learner_case_name);

namespace {

// One smooth planar path shifted by (dx, dy): the demonstrations differ by where they are.
Demonstration shifted(double dx, double dy, int samples = 200) {
  Demonstration d;
  d.name = "shift";
  d.t = Eigen::VectorXd::LinSpaced(samples, 0.0, 1.0);
  d.x.resize(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double s = double(i) / (samples - 1);
    d.x.row(i) << 0.2 * s + dx, 0.05 * std::sin(M_PI * s) + dy;
  }
  return d;
}

}  // namespace

TEST(Promp, BasisIsNormalised) {
  PrompOptions o;
  const PrompResult r = learn_promp({shifted(0, 0), shifted(0.01, 0)}, o);
  const Eigen::MatrixXd B = r.model.basis(Eigen::VectorXd::LinSpaced(33, 0.0, 1.0));
  EXPECT_EQ(B.cols(), 20);
  for (Eigen::Index i = 0; i < B.rows(); ++i) EXPECT_NEAR(B.row(i).sum(), 1.0, 1e-12);
}

TEST(Promp, MeanOfShiftedCopiesIsTheMeanShift) {
  const std::vector<Demonstration> demos{shifted(0, 0), shifted(0.02, -0.01), shifted(-0.01, 0.01)};
  PrompOptions o;
  o.alignment = PhaseMethod::time_normalised;
  const PrompResult r = learn_promp(demos, o);
  const Demonstration expected = shifted(0.01 / 3, 0.0);
  // A half sine and a line are smooth: 20 normalised basis functions fit them to 0.21 mm
  // at worst (at the ends, where the normalised basis flattens), 0.03 % of the path.
  EXPECT_LT((r.generalised.x - expected.x).rowwise().norm().maxCoeff(), 3e-4);
}

TEST(Promp, ConditioningOnAStartMovesTheWholePath) {
  // The demonstrations differ only by a rigid shift, so the weights are perfectly
  // correlated: conditioning on a new start must shift the whole path, not only its start.
  std::vector<Demonstration> demos;
  for (int k = 0; k < 5; ++k) demos.push_back(shifted(0.01 * k, -0.005 * k));
  PrompOptions o;
  o.alignment = PhaseMethod::time_normalised;
  o.weight_prior = 1e-6;
  const PrompResult r = learn_promp(demos, o);
  const Demonstration target = shifted(0.015, -0.0075);
  const Demonstration c = promp_from_start(r, target.x.row(0), 1e-5);
  EXPECT_LT((c.x.row(0) - target.x.row(0)).norm(), 2e-4);
  EXPECT_LT((c.x - target.x).rowwise().norm().maxCoeff(), 5e-4);
  EXPECT_LT((c.x.bottomRows(1) - target.x.bottomRows(1)).norm(), 5e-4);   // the far end moved too
}

TEST(Promp, BadInputIsAClearError) {
  PrompOptions o;
  o.basis = 1;
  EXPECT_THROW(learn_promp({shifted(0, 0)}, o), perspecta::InvalidInput);
  const PrompResult r = learn_promp({shifted(0, 0), shifted(0.01, 0)}, {});
  EXPECT_THROW(r.model.condition(0.0, Eigen::RowVectorXd::Zero(3), 1e-3), perspecta::InvalidInput);
  EXPECT_THROW(r.model.condition(0.0, Eigen::RowVectorXd::Zero(2), 0.0), perspecta::InvalidInput);
  Demonstration nan = shifted(0, 0);
  nan.x(3, 1) = NAN;
  EXPECT_THROW(learn_promp({nan}, {}), perspecta::InvalidInput);
}
