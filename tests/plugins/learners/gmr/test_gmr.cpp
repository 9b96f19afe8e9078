// GMM by EM and Gaussian mixture regression: recovered clusters, exact regression where
// the model is exact, the learner on warped copies of one curve, the role's conformance.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "perspecta/learning/gmr.hpp"
#include "perspecta/learning/gmr_node.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"
#include "perspecta/testing/conformance/trajectory_learner.hpp"

using namespace perspecta::learning;

using perspecta::testing::conformance::LearnerCase;
using perspecta::testing::conformance::TrajectoryLearnerConformance;

INSTANTIATE_TEST_SUITE_P(
    Gmr, TrajectoryLearnerConformance,
    ::testing::Values(LearnerCase{
        "gmr", [] { return std::make_unique<perspecta::GmrLearner>(); }}),
    perspecta::testing::conformance::learner_case_name);

namespace {

// A planar curve sampled at a warped phase: the same path, different timing.
Demonstration warped_curve(double warp, int samples, double offset = 0.0) {
  Demonstration d;
  d.name = "warp " + std::to_string(warp);
  d.t = Eigen::VectorXd::LinSpaced(samples, 0.0, 2.0);
  d.x.resize(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double u = double(i) / (samples - 1);
    const double s = u + warp * std::sin(M_PI * u) / M_PI;
    d.x.row(i) << 0.1 * std::cos(M_PI * s) + offset, 0.05 * std::sin(2 * M_PI * s);
  }
  return d;
}

}  // namespace

TEST(GaussianMixture, RecoversTwoSeparatedClusters) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd X(600, 2);
  std::vector<int> label(600);
  for (int i = 0; i < 600; ++i) {
    const bool first = i < 400;   // weights 2/3 and 1/3
    X.row(i) << (first ? -5.0 : 5.0) + n(rng), (first ? 0.0 : 3.0) + 0.5 * n(rng);
    label[std::size_t(i)] = i % 2;   // a deliberately bad start: EM must separate them
  }
  GmmOptions o;
  o.components = 2;
  const GmmFit f = fit_gmm(X, label, o);
  int left = f.components[0].mean(0) < 0 ? 0 : 1;
  EXPECT_NEAR(f.components[std::size_t(left)].weight, 2.0 / 3, 0.01);
  EXPECT_NEAR(f.components[std::size_t(left)].mean(0), -5.0, 0.15);
  EXPECT_NEAR(f.components[std::size_t(1 - left)].mean(1), 3.0, 0.1);
  // Separated clusters: EM converges to each cluster's own sample covariance.
  const Eigen::MatrixXd second = X.bottomRows(200);
  const Eigen::MatrixXd centred = second.rowwise() - second.colwise().mean();
  const Eigen::MatrixXd sample_cov = centred.transpose() * centred / 200.0;
  EXPECT_NEAR(f.components[std::size_t(1 - left)].cov(1, 1), sample_cov(1, 1), 1e-3);
  EXPECT_NEAR(f.components[std::size_t(1 - left)].cov(0, 1), sample_cov(0, 1), 1e-3);
  // EM with a fixed ridge: the log-likelihood rises (to rounding) at every step.
  for (std::size_t k = 1; k < f.history.size(); ++k) EXPECT_GE(f.history[k], f.history[k - 1] - 1e-6);
}

TEST(GaussianMixture, BadInputIsAClearError) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 2);
  GmmOptions o;
  o.components = 8;
  EXPECT_THROW(fit_gmm(X, std::vector<int>(5, 0), o), perspecta::InvalidInput);
  o.components = 2;
  EXPECT_THROW(fit_gmm(X, std::vector<int>(5, 3), o), perspecta::InvalidInput);
  Eigen::MatrixXd bad = X;
  bad(0, 0) = NAN;
  EXPECT_THROW(fit_gmm(bad, std::vector<int>(5, 0), o), perspecta::InvalidInput);
}

TEST(Gmr, OneComponentIsTheLinearRegression) {
  // y = 2 + 3 s exactly: the conditional mean of one Gaussian is the least-squares line.
  Eigen::MatrixXd X(50, 2);
  for (int i = 0; i < 50; ++i) X.row(i) << i / 49.0, 2.0 + 3.0 * (i / 49.0);
  GmmOptions o;
  o.components = 1;
  o.ridge = 1e-12;
  const GmmFit f = fit_gmm(X, std::vector<int>(50, 0), o);
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  Eigen::MatrixXd var;
  const Eigen::MatrixXd y = gmr_predict(f, s, &var);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(y(i, 0), 2.0 + 3.0 * s(i), 1e-6);
    EXPECT_NEAR(var(i, 0), 0.0, 1e-6);
  }
}

TEST(Gmr, WarpedCopiesOfOneCurveGiveThatCurve) {
  std::vector<Demonstration> demos;
  for (double w : {-0.3, -0.1, 0.0, 0.15, 0.3}) demos.push_back(warped_curve(w, 300));
  const GmrResult r = learn_gmr(demos, {});
  EXPECT_EQ(r.gmm.components.size(), 8u);
  // Along the DTW path, the regression lies on the curve (amplitude 10 cm) to < 2 mm.
  EXPECT_LT(compare_trajectories(r.generalised, warped_curve(0.0, 300)).rmse_aligned, 2e-3);
  // Time normalisation instead of DTW averages points of different phase: worse.
  GmrOptions tn;
  tn.alignment = PhaseMethod::time_normalised;
  EXPECT_GT(compare_trajectories(learn_gmr(demos, tn).generalised, warped_curve(0.0, 300)).rmse_aligned,
            compare_trajectories(r.generalised, warped_curve(0.0, 300)).rmse_aligned);
}

TEST(Gmr, TooFewSamplesForTheComponentsIsAClearError) {
  GmrOptions o;
  o.gmm.components = 50;
  try {
    learn_gmr({warped_curve(0.0, 10)}, o);
    FAIL() << "50 components on 10 samples accepted";
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("too few"), std::string::npos) << e.what();
  }
}
