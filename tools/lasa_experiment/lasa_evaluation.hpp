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

// The shapes of a `perspecta ab configs/experiments/lasa_learning.yaml --out DIR` run (a
// sweep over the source's file, DIR/sweep.json), in sweep order: per shape every variant's
// final evaluate.rmse_aligned (metres) and multimodal_gmr's learner.modes; read through
// core/ab (read_sweep_index, load_run_directories). rmse_per_held_out, train, held_out and
// results stay empty. Throws InvalidInput naming DIR, the shape and the variant or metric
// missing.
std::vector<ShapeResult> shapes_from_ab(const std::filesystem::path& dir);

// The table's summary rows over `rows` (per variant, in variant_names() order).
struct Summary {
  int shapes = 0, single = 0, multi = 0;           // shapes, single-pattern shapes, multi-pattern sets
  std::vector<double> mean, mean_single, mean_multi;   // metres (NaN where there is no shape)
  std::vector<int> below_dtw_mean;                  // shapes with rmse < dtw_mean's (unrounded)
  std::vector<double> multi_over_single;            // mean_multi / mean_single
};
Summary summarise(const std::vector<ShapeResult>& rows);

// The markdown table of docs/learning.md (between the lasa-table markers): one row per
// shape (modes, rmse in mm) and the summary rows.
std::string lasa_table(const std::vector<ShapeResult>& rows);

}  // namespace perspecta::lasa
