// The forest trainer on analytically rendered heads: learns head / non-head and the pose,
// deterministically for a seed whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <filesystem>
#include <fstream>
#include <random>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/head_pose/forest_io.hpp"
#include "perspecta/head_pose/forest_trainer.hpp"
#include "perspecta/head_pose/training_samples.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

struct Ellipsoid {
  Eigen::Vector3d c, r;        // centre and semi-axes in the head frame G (x out of the face, z up)
};

// A head (skull, nose) on a torso, posed with release angles, ray-cast into a 640x480 image.
DepthImage render_head(const Intrinsics& K, const ReleasePose& pose) {
  const Eigen::Matrix3d R_opt_G = release_rotation(pose.pitch_deg, pose.yaw_deg, pose.roll_deg) * R_M_H();
  const Eigen::Vector3d c = pose.centre_mm / 1000.0;
  std::vector<std::pair<Ellipsoid, Eigen::Matrix3d>> parts;
  parts.push_back({{{0, 0, 0}, {0.10, 0.078, 0.115}}, R_opt_G});
  parts.push_back({{{0.095, 0, -0.01}, {0.03, 0.012, 0.022}}, R_opt_G});
  // Torso: upright, below the head (optical y is down), not rotated with the head.
  const Eigen::Matrix3d R_torso = R_M_H();
  parts.push_back({{R_torso.transpose() * Eigen::Vector3d(0, 0.33, 0.05), {0.12, 0.21, 0.25}}, R_torso});
  DepthImage img(K.width, K.height, 0.f);
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = K.unproject_optical(u, v, 1.0).normalized();
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [e, R] : parts) {
        // Ray in the part's frame: R^T (t d - c) - e.c, scaled by the semi-axes.
        const Eigen::Vector3d o = (R.transpose() * (-c) - e.c).cwiseQuotient(e.r);
        const Eigen::Vector3d dd = (R.transpose() * d).cwiseQuotient(e.r);
        const double a = dd.squaredNorm(), b = 2 * o.dot(dd), cc = o.squaredNorm() - 1;
        const double disc = b * b - 4 * a * cc;
        if (disc < 0) continue;
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < best) best = t;
      }
      if (std::isfinite(best)) img.at(u, v) = float(best * d.z());
    }
  return img;
}

ReleasePose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> yaw(-45, 45), pitch(-20, 20), xy(-60, 60), z(900, 1100);
  ReleasePose p;
  p.centre_mm = {xy(rng), xy(rng) - 40, z(rng)};
  p.yaw_deg = yaw(rng);
  p.pitch_deg = pitch(rng);
  return p;
}

const Intrinsics kK{575.816, 575.816, 320, 240, 640, 480};

const TrainingSet& training_set() {
  static const TrainingSet set = [] {
    TrainingSet s;
    std::mt19937_64 rng(11);
    SampleOptions o;
    o.positives = 60;
    o.negatives = 40;
    for (int i = 0; i < 70; ++i) {
      const ReleasePose pose = random_pose(rng);
      add_training_image(s, render_head(kK, pose), kK, pose, o, std::uint64_t(i));
    }
    return s;
  }();
  return set;
}

TrainerParams small_params() {
  TrainerParams p;
  p.trees = 3;
  p.max_depth = 10;
  p.min_samples = 8;
  p.tests_per_node = 150;
  p.thresholds_per_test = 8;
  p.seed = 42;
  return p;
}

}  // namespace

TEST(ForestTrainer, SamplesFollowTheEstimatorsRules) {
  TrainingSet s;
  std::mt19937_64 rng(1);
  const ReleasePose pose = random_pose(rng);
  const int n = add_training_image(s, render_head(kK, pose), kK, pose, SampleOptions{}, 5);
  ASSERT_GT(n, 40);
  int heads = 0;
  for (const TrainingSample& t : s.samples) {
    const TrainingImage& im = s.images[std::size_t(t.image)];
    EXPECT_GT(im.depth_mm[std::size_t(t.y + 40) * im.width + t.x + 40], 0.f);
    if (t.head) {
      ++heads;
      EXPECT_LT(t.offset_mm.norm(), 130.f);
      EXPECT_FLOAT_EQ(t.angles_deg.y(), float(pose.yaw_deg));
    }
  }
  EXPECT_EQ(heads, 40);
  EXPECT_NO_THROW(validate_training_set(s));
}

TEST(ForestTrainer, LearnsToFindAndOrientAnalyticHeads) {
  const TrainingSet& set = training_set();
  ASSERT_NO_THROW(validate_training_set(set));
  TrainerParams p = small_params();
  p.threads = 2;
  int calls = 0;
  auto forest = std::make_shared<Forest>(ForestTrainer(p).train(set, [&](const TrainingProgress& pr) {
    ++calls;
    EXPECT_LE(pr.samples_placed, pr.samples_total);
  }));
  EXPECT_GE(calls, 1);
  ASSERT_EQ(forest->trees.size(), 3u);
  for (const Tree& t : forest->trees) EXPECT_NO_THROW(validate_tree(t, 80, 80, "trained"));

  EstimatorParams ep;
  ep.head_threshold = 300;   // 3 trees: 36 votes
  ForestEstimator est(forest, ep);
  std::mt19937_64 rng(99);
  int found = 0;
  double yaw_err = 0, pos_err = 0;
  for (int i = 0; i < 6; ++i) {
    const ReleasePose truth = random_pose(rng);
    const auto heads = est.estimate(render_head(kK, truth), kK);
    if (heads.empty()) continue;
    ++found;
    yaw_err += std::abs(heads[0].pose.yaw_deg - truth.yaw_deg);
    pos_err += (heads[0].pose.centre_mm - truth.centre_mm).norm();
  }
  ASSERT_GE(found, 5);
  EXPECT_LT(yaw_err / found, 12.0);
  EXPECT_LT(pos_err / found, 25.0);
  // Nothing is found in an empty scene.
  EXPECT_TRUE(est.estimate(DepthImage(640, 480, 0.f), kK).empty());
}

TEST(ForestTrainer, DeterministicForASeedWhateverTheThreads) {
  const TrainingSet& set = training_set();
  TrainerParams p = small_params();
  p.max_depth = 6;
  p.tests_per_node = 40;
  p.threads = 1;
  const Forest a = ForestTrainer(p).train(set);
  p.threads = 3;
  const Forest b = ForestTrainer(p).train(set);
  const auto dir = std::filesystem::temp_directory_path();
  write_forest(a, dir / "perspecta-det-a.forest");
  write_forest(b, dir / "perspecta-det-b.forest");
  std::ifstream fa(dir / "perspecta-det-a.forest", std::ios::binary), fb(dir / "perspecta-det-b.forest", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(sa, sb);
  p.seed = 43;
  const Forest c = ForestTrainer(p).train(set);
  EXPECT_NE(c.trees[0].nodes[0].test.threshold, a.trees[0].nodes[0].test.threshold);
}

TEST(ForestTrainer, LeavesStoreTheSpreadOfTheirAngles) {
  // One leaf (too few patches to split): its angle spread is the standard deviation of the
  // head patches' angles around their mean; non-head patches do not count.
  TrainingSet set;
  set.images.push_back({80, 80, std::vector<float>(80 * 80, 1000.f)});
  for (int i = 0; i < 4; ++i) {
    TrainingSample s;
    s.head = true;
    s.angles_deg = {float(10 + 2 * i), float(-20 + 6 * i), 5.f};   // pitch 10..16, yaw -20..-2
    set.samples.push_back(s);
  }
  TrainingSample negative;
  negative.angles_deg = {90.f, 90.f, 90.f};
  set.samples.push_back(negative);
  TrainerParams p;
  p.trees = 1;
  p.min_samples = 10;
  p.threads = 1;
  const Forest f = ForestTrainer(p).train(set);
  EXPECT_TRUE(f.has_angle_spread);
  ASSERT_EQ(f.trees[0].leaves.size(), 1u);
  const Leaf& leaf = f.trees[0].leaves[0];
  // Population sd of {0, 2, 4, 6} offsets: sqrt(5); of {0, 6, 12, 18}: sqrt(45).
  EXPECT_NEAR(leaf.angle_sd_deg[0], std::sqrt(5.0), 1e-5);
  EXPECT_NEAR(leaf.angle_sd_deg[1], std::sqrt(45.0), 1e-5);
  EXPECT_NEAR(leaf.angle_sd_deg[2], 0.0, 1e-6);
  EXPECT_NEAR(leaf.p_head, 0.8f, 1e-6);
}

TEST(ForestTrainer, RejectsBadParametersAndSets) {
  TrainerParams p;
  p.trees = 0;
  EXPECT_THROW(ForestTrainer trainer(p), InvalidInput);
  TrainingSet empty;
  EXPECT_THROW(ForestTrainer(TrainerParams{}).train(empty), InvalidInput);
  TrainingSet bad = training_set();
  bad.samples[0].x = 1000;
  EXPECT_THROW(validate_training_set(bad), InvalidInput);
}
