// The multi-modal front end: modes found where the demonstrations draw different patterns
// and not where they draw one, reproduction from a start, the node's outputs and errors.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "perspecta/learning/multimodal_learner.hpp"
#include "perspecta/learning/multimodal_node.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

using namespace perspecta::learning;

namespace {

// Pattern +1 bulges up, pattern -1 down; both from near (0.3, 0) to (0, 0); k varies the
// start a little and the timing.
Demonstration pattern(int sign, int k, int samples = 150) {
  Demonstration d;
  d.name = (sign > 0 ? "up " : "down ") + std::to_string(k);
  d.t = Eigen::VectorXd::LinSpaced(samples, 0.0, 3.0);
  d.x.resize(samples, 2);
  const double warp = 0.1 * std::sin(1.3 * k);
  for (int i = 0; i < samples; ++i) {
    const double u = double(i) / (samples - 1);
    const double s = u + warp * std::sin(M_PI * u) / M_PI;
    d.x.row(i) << (0.3 + 0.005 * k) * (1 - s), sign * 0.1 * std::sin(M_PI * s) + 0.05 * sign * (1 - s);
  }
  return d;
}

}  // namespace

TEST(DemonstrationModes, OnePatternIsOneMode) {
  std::vector<Demonstration> demos;
  for (int k = 0; k < 5; ++k) demos.push_back(pattern(+1, k));
  const DemonstrationModes m = cluster_demonstrations(demos, {});
  EXPECT_EQ(m.members.size(), 1u);
  EXPECT_EQ(m.merge_distances.size(), 4u);
}

TEST(DemonstrationModes, TwoPatternsAreTwoModesLargestFirst) {
  const std::vector<Demonstration> demos{pattern(+1, 0), pattern(-1, 1), pattern(+1, 2), pattern(-1, 3),
                                         pattern(+1, 4)};
  const DemonstrationModes m = cluster_demonstrations(demos, {});
  ASSERT_EQ(m.members.size(), 2u);
  EXPECT_EQ(m.members[0], (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(m.members[1], (std::vector<int>{1, 3}));
  EXPECT_EQ(m.mode_of, (std::vector<int>{0, 1, 0, 1, 0}));
  ModeOptions one;
  one.max_modes = 1;
  EXPECT_EQ(cluster_demonstrations(demos, one).members.size(), 1u);
}

TEST(MultimodalLearner, ReproducesTheModeThatStartsNearest) {
  const std::vector<Demonstration> demos{pattern(+1, 0), pattern(-1, 1), pattern(+1, 2), pattern(-1, 3),
                                         pattern(+1, 4)};
  for (ModeModel model : {ModeModel::dtw_mean, ModeModel::gmr, ModeModel::promp}) {
    MultimodalOptions o;
    o.model = model;
    o.start_sigma = model == ModeModel::promp ? 1e-4 : 0.0;
    const MultimodalResult r = learn_multimodal(demos, o);
    ASSERT_EQ(r.generalised.size(), 2u);
    const Demonstration down = pattern(-1, 5);
    const Demonstration rep = reproduce_from_start(r, o, down.x.row(0));
    // The single-mode mean would be near the x axis, 10 cm away from either pattern.
    EXPECT_LT(compare_trajectories(rep, down).rmse_aligned, 5e-3) << int(model);
  }
}

// shifted_to_start: the first sample moves to the start, the last stays, the weight in
// between falls linearly (docs/learning.md, dtw_mean_from_start).
TEST(MultimodalLearner, ShiftedToStartFadesTheOffsetToTheEnd) {
  const Demonstration d = pattern(+1, 0, 101);
  const Eigen::RowVectorXd start = d.x.row(0) + Eigen::RowVector2d(0.02, -0.01);
  const Demonstration s = shifted_to_start(d, start);
  EXPECT_LT((s.x.row(0) - start).norm(), 1e-12);
  EXPECT_LT((s.x.row(100) - d.x.row(100)).norm(), 1e-12);
  EXPECT_LT((s.x.row(50) - d.x.row(50) - 0.5 * Eigen::RowVector2d(0.02, -0.01)).norm(), 1e-12);
  EXPECT_THROW(shifted_to_start(d, Eigen::RowVectorXd::Zero(3)), perspecta::InvalidInput);
  // Through the learner: a single dtw_mean mode with shift_to_start starts at the start.
  MultimodalOptions o;
  o.model = ModeModel::dtw_mean;
  o.modes.max_modes = 1;
  o.shift_to_start = true;
  const MultimodalResult r = learn_multimodal({pattern(+1, 0), pattern(+1, 1), pattern(+1, 2)}, o);
  const Demonstration rep = reproduce_from_start(r, o, start);
  EXPECT_LT((rep.x.row(0) - start).norm(), 1e-12);
  EXPECT_LT((rep.x.row(rep.x.rows() - 1) - r.generalised[0].x.row(rep.x.rows() - 1)).norm(), 1e-12);
  o.shift_to_start = false;
  EXPECT_GT((reproduce_from_start(r, o, start).x.row(0) - start).norm(), 0.005);
}

TEST(MultimodalLearner, BadOptionsAreClearErrors) {
  MultimodalOptions o;
  o.modes.min_silhouette = 0.0;
  EXPECT_THROW(learn_multimodal({pattern(1, 0), pattern(1, 1)}, o), perspecta::InvalidInput);
  EXPECT_THROW(parse_mode_model("hmm", "learner"), perspecta::InvalidInput);
  EXPECT_THROW(nearest_start({}, Eigen::RowVectorXd::Zero(2)), perspecta::InvalidInput);
}

TEST(MultimodalNode, EmitsModesReproductionsAndWritesModesYaml) {
  const auto dir = perspecta::testing::fresh_test_dir("multimodal", "node");
  perspecta::testing::Harness h(std::make_unique<perspecta::MultimodalLearner>(), "learner");
  h.output_dir(dir).param("model", "promp").param("start_sigma", 1e-4).open();
  auto set = std::make_shared<perspecta::TrajectorySet>();
  for (int k = 0; k < 5; ++k)
    set->trajectories.push_back(to_trajectory(pattern(k % 2 ? -1 : 1, k), {"x", "y"}));
  auto starts = std::make_shared<perspecta::TrajectorySet>();
  starts->trajectories.push_back(to_trajectory(pattern(-1, 6), {"x", "y"}));
  h.push("demonstrations", set).push("starts", starts);
  h.tick();
  h.finish();
  const auto modes = h.output<perspecta::TrajectorySet>("modes");
  const auto reps = h.output<perspecta::TrajectorySet>("reproductions");
  ASSERT_TRUE(modes && reps && h.output<perspecta::Trajectory>("generalised"));
  EXPECT_EQ(modes->trajectories.size(), 2u);
  ASSERT_EQ(reps->trajectories.size(), 1u);
  EXPECT_LT(std::abs(reps->trajectories[0].samples(0, 1) - starts->trajectories[0].samples(0, 1)), 1e-3);
  const auto metrics = h.output<perspecta::Metrics>("metrics");
  ASSERT_TRUE(metrics);
  ASSERT_EQ(metrics->values.size(), 2u);
  EXPECT_EQ(metrics->values[0], (std::pair<std::string, double>{"modes", 2.0}));
  EXPECT_EQ(metrics->values[1].first, "silhouette");
  EXPECT_GE(metrics->values[1].second, 0.5);   // the cut is made only from 0.5 on
  std::ifstream in(dir / "learner" / "modes.yaml");
  if (!in) in.open(dir / "modes.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("members: [\"up 0\", \"up 2\", \"up 4\"]"), std::string::npos) << text.str();
}

TEST(MultimodalNode, StartWithOtherColumnsIsAClearError) {
  perspecta::testing::Harness h(std::make_unique<perspecta::MultimodalLearner>(), "learner");
  h.output_dir(perspecta::testing::fresh_test_dir("multimodal", "columns")).open();
  auto set = std::make_shared<perspecta::TrajectorySet>();
  for (int k = 0; k < 3; ++k) set->trajectories.push_back(to_trajectory(pattern(1, k), {"x", "y"}));
  auto starts = std::make_shared<perspecta::TrajectorySet>();
  starts->trajectories.push_back(to_trajectory(pattern(1, 4), {"a", "b"}));
  h.push("demonstrations", set).push("starts", starts);
  h.tick();
  EXPECT_THROW(h.finish(), perspecta::InvalidInput);
}
