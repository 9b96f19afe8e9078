// The trainer's rendered training data: valid patches of both classes, labels consistent
// with the rendered pose, deterministic for a seed whatever the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "head_training_data.hpp"
#include "perspecta/data.hpp"
#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/head_pose/forest_trainer.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/head_pose/viewpoint_normaliser.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

TrainingDataOptions small_options(bool makehuman) {
  TrainingDataOptions o;
  o.images = 6;
  o.seed = 5;
  o.samples.crop = 300;
  if (makehuman && std::filesystem::exists(data_path("makehuman") / "base.obj")) o.makehuman_dir = data_path("makehuman");
  return o;
}

}  // namespace

TEST(TrainingData, PatchesOfBothClassesWithConsistentLabels) {
  TrainingDataOptions o = small_options(true);
  o.threads = 2;
  const TrainingData d = render_training_data(o);
  ASSERT_NO_THROW(validate_training_set(d.set));
  EXPECT_EQ(d.makehuman_heads + d.parametric_heads, 6);
  int heads = 0, others = 0;
  for (const TrainingSample& s : d.set.samples) {
    if (s.head) {
      ++heads;
      EXPECT_LT(s.offset_mm.norm(), 130.f);
      EXPECT_LE(std::abs(s.angles_deg.x()), 60.f);   // pitch
      EXPECT_LE(std::abs(s.angles_deg.y()), 75.f);   // yaw
      EXPECT_LE(std::abs(s.angles_deg.z()), 30.f);   // roll
    } else {
      ++others;
    }
  }
  EXPECT_GT(heads, 6 * 30);
  EXPECT_GT(others, 6 * 20);
  // The nose lies in front of the head centre.
  EXPECT_GT(d.mean_nose_G.x(), 0.05);
  EXPECT_LT(std::abs(d.mean_nose_G.y()), 0.01);
}

TEST(TrainingData, DeterministicWhateverTheThreads) {
  TrainingDataOptions a = small_options(false), b = small_options(false);
  a.threads = 1;
  b.threads = 3;
  const TrainingData da = render_training_data(a), db = render_training_data(b);
  ASSERT_EQ(da.set.samples.size(), db.set.samples.size());
  for (std::size_t i = 0; i < da.set.samples.size(); ++i) {
    EXPECT_EQ(da.set.samples[i].x, db.set.samples[i].x);
    EXPECT_EQ(da.set.samples[i].head, db.set.samples[i].head);
    EXPECT_EQ(da.set.samples[i].offset_mm, db.set.samples[i].offset_mm);
  }
  ASSERT_EQ(da.set.images.size(), db.set.images.size());
  EXPECT_EQ(da.set.images[2].depth_mm, db.set.images[2].depth_mm);
}

TEST(TrainingData, ValidationImagesShowTheHeadWhereTheLabelSays) {
  const auto v = render_validation_images(small_options(false), 3);
  ASSERT_EQ(v.size(), 3u);
  for (const ValidationImage& im : v) {
    const Eigen::Vector2d c = im.K.project_optical(im.truth.centre_mm / 1000.0);
    // Depth near the projected head centre is a little nearer than the centre (the face or skull).
    float nearest = 1e9f;
    for (int dv = -15; dv <= 15; ++dv)
      for (int du = -15; du <= 15; ++du) {
        const int u = int(c.x()) + du, w = int(c.y()) + dv;
        if (im.depth.contains(u, w) && im.depth.at(u, w) > 0) nearest = std::min(nearest, im.depth.at(u, w));
      }
    EXPECT_LT(nearest, im.truth.centre_mm.z() / 1000.0);
    EXPECT_GT(nearest, im.truth.centre_mm.z() / 1000.0 - 0.2);
  }
}

TEST(TrainingData, ATinyForestLearnsFromIt) {
  TrainingDataOptions o = small_options(false);
  o.images = 40;
  o.yaw_deg = 30;
  o.pitch_deg = 20;
  o.roll_deg = 10;
  const TrainingData d = render_training_data(o);
  TrainerParams p;
  p.trees = 2;
  p.max_depth = 10;
  p.tests_per_node = 80;
  p.min_samples = 10;
  p.seed = 3;
  auto forest = std::make_shared<Forest>(ForestTrainer(p).train(d.set));
  EstimatorParams ep;
  ep.head_threshold = 300;
  ForestEstimator est(forest, ep);
  o.seed = 77;   // unseen images
  int found = 0;
  for (const ValidationImage& im : render_validation_images(o, 5)) {
    const auto heads = est.estimate(im.depth, im.K);
    if (!heads.empty() && (heads[0].pose.centre_mm - im.truth.centre_mm).norm() < 40) ++found;
  }
  EXPECT_GE(found, 4);
}

namespace {

TrainingDataOptions normalised_options() {
  TrainingDataOptions o;
  o.views = TrainingViews::normalised;
  o.noise = false;   // the geometry, not the sensor
  o.seed = 11;
  o.samples.crop = 260;
  if (std::filesystem::exists(data_path("makehuman") / "base.obj")) o.makehuman_dir = data_path("makehuman");
  return o;
}

// The nose tip of the true head, in the optical frame of the virtual camera P that the
// sample's anchor defines (Eq. 3: P = anchor - (d, 0, 0), R's axes; d = 1 m by default).
Eigen::Vector3d true_nose_in_virtual_optical(const NormalisedSample& s) {
  const Eigen::Vector3d nose_R = s.T_R_G * s.nose_G;
  return body_to_optical(nose_R - (s.anchor_R - Eigen::Vector3d(NormaliserParams{}.distance_m, 0, 0)));
}

// Depth of the nearest valid pixel within `r` pixels of (u, v) (the splat leaves no holes on
// a surface, but the nose tip can fall between two rendered rows).
float depth_near(const DepthImage& d, const Eigen::Vector2d& px, int r) {
  float best = 0.f;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      const int u = int(std::lround(px.x())) + du, v = int(std::lround(px.y())) + dv;
      if (d.contains(u, v) && d.at(u, v) > 0.f && (best == 0.f || d.at(u, v) < best)) best = d.at(u, v);
    }
  return best;
}

}  // namespace

// Step 1 of the normalised-view forest (issue 11, item 3): the label of a normalised
// training view is the pose of the head the view shows. Geometrically: the true nose tip
// (from the scene: T_R_G, the head's nose, the anchor) is where the virtual image has its
// surface, and the label (release convention in the window's optical frame) puts the nose
// there and the gaze along the true gaze seen from P.
TEST(NormalisedViews, TheLabelIsThePoseOfTheHeadTheVirtualImageShows) {
  const TrainingDataOptions o = normalised_options();
  int nose_seen = 0, nose_on_surface = 0;
  for (int i = 0; i < 12; ++i) {
    SCOPED_TRACE("image " + std::to_string(i));
    const NormalisedSample s = render_normalised_sample(o, i);
    const Eigen::Vector3d nose_V = true_nose_in_virtual_optical(s);
    // The label, as the forest node turns a perfect estimate of it into a head (nose frame).
    const HeadPose h = head_pose_from_release(s.pose, s.nose_G);
    EXPECT_LT((body_to_optical(h.T_K_H.translation()) - nose_V).norm(), 1e-6);
    const Eigen::Matrix3d R_P_H_true = s.T_R_G.linear();   // P has R's axes
    EXPECT_LT(rad2deg(Eigen::AngleAxisd(h.T_K_H.linear().transpose() * R_P_H_true).angle()), 1e-6);
    // The virtual image shows the surface at the nose when the robot's camera saw the nose.
    const Eigen::Vector3d nose_K = s.camera.T_R_K.inverse() * (s.T_R_G * s.nose_G);
    const Eigen::Vector3d nose_C = body_to_optical(nose_K);
    const float seen = depth_near(s.camera.depth, s.camera.intrinsics.project_optical(nose_C), 1);
    if (seen == 0.f || std::abs(seen - nose_C.z()) > 0.01) continue;
    ++nose_seen;
    const float z = depth_near(s.depth, s.K.project_optical(nose_V), 2);
    if (z > 0.f && std::abs(z - nose_V.z()) < 0.01) ++nose_on_surface;
  }
  EXPECT_GE(nose_seen, 8);
  EXPECT_EQ(nose_on_surface, nose_seen);
}

// ... and head_pose.normalise maps a perfect estimate of that label back to the true head:
// the inner estimator, run on the node's virtual image for the sample's anchor (P*, Eq. 3),
// returns the label as the forest node would (head_pose_from_release); the normaliser's
// head (Eq. 4) is the true head in R. The inner estimator also finds the true nose on the
// surface of the full virtual image it is given, where the training window had it.
TEST(NormalisedViews, APerfectEstimateOfTheLabelMapsBackToTheTrueHead) {
  const TrainingDataOptions o = normalised_options();
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE("image " + std::to_string(i));
    const NormalisedSample s = render_normalised_sample(o, i);
    const Eigen::Vector3d nose_V = true_nose_in_virtual_optical(s);
    bool called = false;
    float z_at_nose = 0.f;
    const ViewpointNormaliser normaliser(
        [&](std::shared_ptr<const RgbdFrame> f) {
          called = true;
          z_at_nose = depth_near(f->depth, f->intrinsics.project_optical(nose_V), 2);
          HeadPoses hp;
          HeadPose h = head_pose_from_release(s.pose, s.nose_G);
          h.confidence = 1;
          hp.heads.push_back(h);
          return hp;
        },
        [] {
          NormaliserParams p;
          p.mode = NormaliseMode::skeleton;
          return p;
        }());
    HeadPositions skeleton;
    skeleton.positions_K.push_back(s.camera.T_R_K.inverse() * s.anchor_R);
    const HeadPoses heads = normaliser.estimate(s.camera, &skeleton);
    ASSERT_TRUE(called);
    ASSERT_EQ(heads.heads.size(), 1u);
    const Eigen::Isometry3d T_R_H = s.camera.T_R_K * heads.heads[0].T_K_H;
    EXPECT_LT((T_R_H.translation() - s.T_R_G * s.nose_G).norm(), 1e-6);
    EXPECT_LT(rad2deg(Eigen::AngleAxisd(T_R_H.linear().transpose() * s.T_R_G.linear()).angle()), 1e-6);
    // The same virtual view as the training window (a crop of it).
    const float w = depth_near(s.depth, s.K.project_optical(nose_V), 2);
    EXPECT_NEAR(z_at_nose, w, 1e-4);
  }
}

// Decoy views (the tops of objects on the table, of the body or of clutter, where
// head_pose.normalise also puts anchors) are anchored away from the head: their patches
// are non-head patches from those views (few or no head patches).
TEST(NormalisedViews, DecoyViewsAreAnchoredAwayFromTheHead) {
  TrainingDataOptions o = normalised_options();
  o.makehuman_dir.clear();
  o.normalised.table_probability = 1.0;
  o.normalised.table_objects = 3;
  o.normalised.decoy_fraction = 1.0;
  int decoys = 0;
  for (int i = 0; i < 6; ++i) {
    const NormalisedSample s = render_normalised_sample(o, i);
    if (!s.decoy) continue;
    ++decoys;
    EXPECT_GT((s.anchor_R - s.T_R_G.translation()).norm(), NormaliserParams{}.accept_radius_m + 0.1);
    // The window is centred on the anchor (P's axis), not on the head.
    EXPECT_NEAR(s.K.cx, double(s.K.width) / 2, 1.0);
  }
  EXPECT_GE(decoys, 3);
  o.images = 6;
  const TrainingData with = render_training_data(o);
  o.normalised.decoy_fraction = 0;
  const TrainingData without = render_training_data(o);
  const auto heads = [](const TrainingData& d) {
    int n = 0;
    for (const TrainingSample& s : d.set.samples) n += s.head;
    return n;
  };
  EXPECT_LT(heads(with), heads(without) / 2);
}
