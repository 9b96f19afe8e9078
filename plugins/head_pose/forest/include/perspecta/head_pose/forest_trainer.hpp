// Training a discriminative random regression forest (Fanelli et al., DAGM 2011 / IJCV 2013).
//
// Samples are 80x80 depth patches labelled head / non-head; head patches carry the
// offset from the 3D point under the patch centre to the head centre (mm, optical) and
// the head's angles (pitch, yaw, roll, the release's convention). Every node tries
// `tests_per_node` random rectangle-difference tests (two rectangles of at most
// `max_rect_size` pixels a side inside the patch) with `thresholds_per_test` random
// thresholds each and keeps the split that maximises
//   U = IG_class + (1 - exp(-depth / lambda)) * IG_regression
// IG_class: information gain of the head / non-head labels (binary entropy);
// IG_regression: gain in differential entropy of the head patches' offsets and angles,
//   H = 0.5 log det(Sigma_offset) + 0.5 log det(Sigma_angles) (Gaussians), weighted by the
//   children's shares of head patches. Near the root the split is mostly classification,
//   deeper it also reduces the pose variance (IJCV 2013, Eq. 4).
// A node becomes a leaf at max_depth, with fewer than 2 * min_samples patches, without
// head patches, or when no split leaves min_samples on both sides. Leaves store the head
// fraction, the head patches' mean offset and angles, the trace of the offsets'
// covariance (the release's leaf format) and the standard deviation of each angle (the
// project's forest format version 2).
//
// Trees are independent: each has its own random stream derived from (seed, tree index)
// and its own subsample of the patches, and trees are trained on `threads` threads, so
// the result depends only on the seed, never on the thread count or scheduling.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perspecta/geometry.hpp"
#include "perspecta/head_pose/depth_integral.hpp"
#include "perspecta/head_pose/forest.hpp"

namespace perspecta::head_pose {

struct TrainingImage {
  int width = 0, height = 0;
  std::vector<float> depth_mm;   // row-major, 0 = invalid
};

struct TrainingSample {
  std::int32_t image = 0;
  std::int16_t x = 0, y = 0;        // top-left corner of the patch in the image
  bool head = false;
  Eigen::Vector3f offset_mm = Eigen::Vector3f::Zero();   // head centre - patch-centre point (optical)
  Eigen::Vector3f angles_deg = Eigen::Vector3f::Zero();  // pitch, yaw, roll
};

struct TrainingSet {
  int patch_width = 80, patch_height = 80;
  std::vector<TrainingImage> images;
  std::vector<TrainingSample> samples;
};

struct TrainerParams {
  int trees = 10;
  int max_depth = 15;
  int min_samples = 20;            // per leaf
  int tests_per_node = 1000;
  int thresholds_per_test = 10;
  int max_rect_size = 40;          // pixels, each side of a test rectangle
  double sample_fraction = 1.0;    // share of the samples each tree sees (without replacement)
  double lambda = 5.0;             // depth scale of the regression term
  double regulariser = 1.0;        // added to covariance diagonals (mm^2, deg^2) before log det
  int threads = 0;                 // 0 = std::thread::hardware_concurrency()
  std::uint64_t seed = 1;
};

struct TrainingProgress {
  int trees_done = 0, trees_total = 0;
  std::size_t samples_placed = 0, samples_total = 0;   // summed over trees: patches that reached a leaf
};

class ForestTrainer {
 public:
  explicit ForestTrainer(TrainerParams params);

  // Trains params.trees trees. `progress` is called from the calling thread about
  // twice a second and once at the end.
  Forest train(const TrainingSet& set, const std::function<void(const TrainingProgress&)>& progress = {}) const;

  // One tree (exposed for tests). `placed` counts samples that reached a leaf.
  Tree train_tree(const TrainingSet& set, const std::vector<DepthIntegral>& integrals, int tree_index,
                  std::atomic<std::size_t>* placed = nullptr) const;

  const TrainerParams& params() const { return params_; }

 private:
  TrainerParams params_;
};

// Checks a training set (patch inside its image, finite labels); throws InvalidInput.
void validate_training_set(const TrainingSet& set);

}  // namespace perspecta::head_pose
