// The LASA handwriting evaluation behind docs/learning.md: per shape, every learner variant
// learns from the training demonstrations and is compared with the held-out ones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/learning/observations.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"

namespace perspecta::lasa {

// The variants, in table order. "from start" variants reproduce from each held-out
// demonstration's first sample (the robot knows where it starts; dtw_mean_from_start is the
// DTW mean moved there, the offset fading to 0 at the common end); the others emit one
// trajectory (or one per mode, picked by the nearest start) without looking at held-out data.
const std::vector<std::string>& variant_names();

struct ShapeResult {
  std::string shape;
  int modes = 1;                          // found by the multi-modal front end (GMR per mode)
  std::vector<double> rmse;               // per variant: rmse_aligned, mean over held out (metres)
  std::vector<std::vector<double>> rmse_per_held_out;   // per variant, per held-out demonstration
  std::vector<learning::Demonstration> train, held_out;
  std::vector<learning::Demonstration> results;          // per variant, the trajectory for held-out 0
};

ShapeResult evaluate_shape(const std::filesystem::path& mat_file, const std::vector<int>& train);

bool is_multi_pattern(const std::string& shape);   // LASA's Multi_Models_* sets

}  // namespace perspecta::lasa
