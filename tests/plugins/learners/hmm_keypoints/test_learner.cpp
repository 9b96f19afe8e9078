// The whole learning pipeline on plain classes. Acceptance 3 at the level of plain
// classes: from 5 noisy, time-warped demonstrations of a known 6-D trajectory the
// generalised trajectory is within 1 cm (position RMSE) of the truth.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/model_io.hpp"
#include "perspecta/learning/synthetic.hpp"
#include "perspecta/learning/trajectory_learner.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"

using namespace perspecta::learning;

namespace {
LearnerOptions six_d_options() {
  LearnerOptions o;
  o.angle_columns = {3, 4, 5};
  return o;
}
}  // namespace

TEST(Learner, GeneralisedTrajectoryWithinOneCentimetreOfTruth) {
  const Demonstration truth = synthetic_truth_trajectory(1000, 10.0);
  for (std::uint64_t seed : {1, 2, 3}) {
    SyntheticDemoOptions so;   // 5 demonstrations, ~300 samples, 3 mm noise, 5 mm deviations, warped
    const std::vector<Demonstration> demos = synthetic_demonstrations(so, seed);
    const LearningResult r = learn_generalised_trajectory(demos, six_d_options());
    ASSERT_EQ(r.generalised.x.cols(), 6);
    const TrajectoryComparison pos = compare_trajectories(r.generalised, truth, 0, 3);
    const TrajectoryComparison ang = compare_trajectories(r.generalised, truth, 3, 3);
    std::printf("seed %d: %d states (from demo %d), reference %d, %zu key points, position RMSE %.2f mm, angle RMSE %.2f deg\n",
                int(seed), r.model.hmm.states(), r.minimum_distortion, r.reference, r.keypoints.size(),
                pos.rmse_aligned * 1000, ang.rmse_aligned * 180 / M_PI);
    EXPECT_LT(pos.rmse_aligned, 0.01) << "seed " << seed;
    EXPECT_LT(ang.rmse_aligned, 0.035) << "seed " << seed;   // 2 degrees
    // At the measured level (docs/learning.md, "Plain classes"; deterministic, the tolerance is
    // the doc's rounding): 2.89 / 2.10 / 2.34 mm and 0.34 / 0.35 / 0.40 degrees.
    const double want_mm[] = {2.89, 2.10, 2.34}, want_deg[] = {0.34, 0.35, 0.40};
    EXPECT_NEAR(pos.rmse_aligned * 1000, want_mm[seed - 1], 0.006) << "seed " << seed;
    EXPECT_NEAR(ang.rmse_aligned * 180 / M_PI, want_deg[seed - 1], 0.006) << "seed " << seed;
    // Better than any single noisy demonstration.
    for (const auto& d : demos) EXPECT_LT(pos.rmse_aligned, compare_trajectories(d, truth, 0, 3).rmse_aligned);
    // The generalised trajectory starts and ends where the task does.
    EXPECT_LT((r.generalised.x.row(0).head(3) - truth.x.row(0).head(3)).norm(), 0.015);
    EXPECT_LT((r.generalised.x.bottomRows(1).leftCols(3) - truth.x.bottomRows(1).leftCols(3)).norm(), 0.015);
  }
}

TEST(Learner, ModelIsALeftRightHmmAndKeypointsFollowTheStates) {
  const std::vector<Demonstration> demos = synthetic_demonstrations({}, 4);
  const LearningResult r = learn_generalised_trajectory(demos, six_d_options());
  const DiscreteHmm& h = r.model.hmm;
  h.validate();
  EXPECT_EQ(h.max_jump(), 2);
  EXPECT_EQ(r.model.codebook.size(), 128);
  EXPECT_EQ(h.states(), int(r.initial_keypoints.size()) - 1);
  EXPECT_GE(r.baum_welch.log_likelihood.back(), r.baum_welch.log_likelihood.front());
  for (int k = 0; k < int(demos.size()); ++k) {
    const auto& path = r.state_paths[std::size_t(k)];
    EXPECT_EQ(path.front(), 0);
    EXPECT_EQ(path.back(), h.states() - 1);
    for (std::size_t t = 1; t < path.size(); ++t) {
      EXPECT_GE(path[t], path[t - 1]);
      EXPECT_LE(path[t] - path[t - 1], 2);
    }
  }
  // Key-point times lie on the reference's time vector and keep each demonstration's order.
  const Demonstration& ref = demos[std::size_t(r.reference)];
  for (std::size_t i = 1; i < r.keypoints.size(); ++i) {
    const auto& a = r.keypoints[i - 1];
    const auto& b = r.keypoints[i];
    EXPECT_GE(b.time, ref.t(0));
    EXPECT_LE(b.time, ref.t(ref.t.size() - 1));
    if (a.demonstration == b.demonstration) {
      EXPECT_GE(b.time, a.time);
    }
  }
  EXPECT_EQ(r.generalised.t, ref.t);
}

TEST(Learner, DeterministicAndHandlesOneOrUnequalDemonstrations) {
  SyntheticDemoOptions so;
  so.samples_jitter = 100;   // lengths 200 .. 400
  const std::vector<Demonstration> demos = synthetic_demonstrations(so, 8);
  const LearningResult a = learn_generalised_trajectory(demos, six_d_options());
  const LearningResult b = learn_generalised_trajectory(demos, six_d_options());
  EXPECT_EQ(a.generalised.x, b.generalised.x);
  EXPECT_EQ(a.model.hmm.transition(), b.model.hmm.transition());
  const LearningResult one = learn_generalised_trajectory({demos[0]}, six_d_options());
  EXPECT_EQ(one.generalised.x.rows(), demos[0].x.rows());
  EXPECT_EQ(one.generalised.x.cols(), 6);
  EXPECT_TRUE(one.generalised.x.allFinite());
}

TEST(Learner, OptionsChangeTheModel) {
  const std::vector<Demonstration> demos = synthetic_demonstrations({}, 5);
  LearnerOptions o = six_d_options();
  o.states = 9;
  o.max_jump = 1;
  o.lbg.codebook_size = 32;
  o.output_samples = 100;
  o.weighting = KeypointWeighting::inverse_variance;
  o.dtw_band = 0.2;
  const LearningResult r = learn_generalised_trajectory(demos, o);
  EXPECT_EQ(r.model.hmm.states(), 9);
  EXPECT_EQ(r.model.hmm.max_jump(), 1);
  EXPECT_EQ(r.model.codebook.size(), 32);
  EXPECT_EQ(r.generalised.x.rows(), 100);
  const TrajectoryComparison c =
      compare_trajectories(r.generalised, synthetic_truth_trajectory(1000, 10.0), 0, 3);
  EXPECT_LT(c.rmse_aligned, 0.02);
}

TEST(Learner, TwoDimensionalDemonstrations) {
  std::vector<Demonstration> demos;
  for (int k = 0; k < 3; ++k) {
    Demonstration d;
    const int n = 200 + 20 * k;
    d.t = Eigen::VectorXd::LinSpaced(n, 0, 2.0 + 0.1 * k);
    d.x.resize(n, 2);
    for (int i = 0; i < n; ++i) {
      const double s = double(i) / (n - 1);
      d.x.row(i) << std::cos(M_PI * s), std::sin(M_PI * s) * (1 + 0.02 * k);
    }
    demos.push_back(d);
  }
  const LearningResult r = learn_generalised_trajectory(demos, {});
  EXPECT_EQ(r.generalised.x.cols(), 2);
  Demonstration truth;
  truth.t = Eigen::VectorXd::LinSpaced(500, 0, 1);
  truth.x.resize(500, 2);
  for (int i = 0; i < 500; ++i) truth.x.row(i) << std::cos(M_PI * i / 499.0), std::sin(M_PI * i / 499.0) * 1.02;
  const double rmse = compare_trajectories(r.generalised, truth).rmse_aligned;
  std::printf("2-D: %d states, RMSE %.4f\n", r.model.hmm.states(), rmse);
  EXPECT_LT(rmse, 0.03);
}

TEST(Learner, BaselineMeanOfAlignedDemonstrations) {
  const std::vector<Demonstration> demos = synthetic_demonstrations({}, 6);
  const Demonstration m = dtw_mean_trajectory(demos);
  EXPECT_EQ(m.x.cols(), 6);
  const TrajectoryComparison c = compare_trajectories(m, synthetic_truth_trajectory(1000, 10.0), 0, 3);
  EXPECT_LT(c.rmse_aligned, 0.01);
}

TEST(Learner, RejectsBadDemonstrations) {
  EXPECT_THROW(learn_generalised_trajectory({}, {}), perspecta::InvalidInput);
  Demonstration a, b;
  a.name = "a";
  b.name = "b";
  a.x = Eigen::MatrixXd::Random(20, 2);
  b.x = Eigen::MatrixXd::Random(20, 3);
  try {
    learn_generalised_trajectory({a, b}, {});
    FAIL();
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos) << e.what();
  }
  LearnerOptions o;
  o.states = 50;
  EXPECT_THROW(learn_generalised_trajectory({a}, o), perspecta::InvalidInput);
}

TEST(ModelIo, RoundTripIsExact) {
  const LearningResult r = learn_generalised_trajectory(synthetic_demonstrations({}, 9), six_d_options());
  const auto file = std::filesystem::temp_directory_path() / "perspecta_test_model.yaml";
  save_model(r.model, file);
  const LearnedModel m = load_model(file);
  EXPECT_EQ(m.codebook.codewords(), r.model.codebook.codewords());
  EXPECT_EQ(m.hmm.transition(), r.model.hmm.transition());
  EXPECT_EQ(m.hmm.emission(), r.model.hmm.emission());
  EXPECT_EQ(m.hmm.initial(), r.model.hmm.initial());
  EXPECT_EQ(m.hmm.max_jump(), r.model.hmm.max_jump());
  EXPECT_EQ(m.hmm.end_in_last_state(), r.model.hmm.end_in_last_state());
  EXPECT_EQ(m.encoder.mean(), r.model.encoder.mean());
  EXPECT_EQ(m.encoder.scale(), r.model.encoder.scale());
  // The loaded model scores a demonstration exactly as the trained one.
  const Demonstration d = synthetic_demonstrations({}, 10)[0];
  const SymbolSequence o1 = r.model.codebook.quantise(r.model.encoder.encode(d));
  const SymbolSequence o2 = m.codebook.quantise(m.encoder.encode(d));
  EXPECT_EQ(o1, o2);
  EXPECT_EQ(m.hmm.log_likelihood(o2), r.model.hmm.log_likelihood(o1));
  std::filesystem::remove(file);
}

TEST(ModelIo, CorruptFilesNameTheFileAndKey) {
  const LearningResult r = learn_generalised_trajectory(synthetic_demonstrations({}, 9), six_d_options());
  const std::string good = model_to_yaml(r.model);
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      model_from_yaml(text, "model.yaml");
      FAIL() << "accepted: " << needle;
    } catch (const perspecta::InvalidInput& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("model.yaml"), std::string::npos) << msg;
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    }
  };
  expect_error(good.substr(0, good.size() / 2), "");                       // truncated
  expect_error("format: something.else\nversion: 1\n", "format");
  expect_error("[1, 2", "YAML");
  std::string wrong = good;
  wrong.replace(wrong.find("max_jump: 2"), 11, "max_jump: 0");
  expect_error(wrong, "hmm.max_jump");
  std::string missing = good;
  missing.replace(missing.find("emission:"), 9, "emissions:");
  expect_error(missing, "hmm.emission");
  EXPECT_THROW(load_model("/nonexistent/model.yaml"), perspecta::InvalidInput);
}
