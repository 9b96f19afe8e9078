// Distances between two trajectories of possibly different lengths and timing, in the
// units of their coordinates (used by eval.trajectory, the LASA experiment and tests).
#pragma once

#include <vector>

#include "perspecta/learning/dtw.hpp"
#include "perspecta/learning/observations.hpp"

namespace perspecta::learning {

struct TrajectoryComparison {
  // Root mean square of the point distances along the DTW path (spatial error once the
  // timing has been aligned).
  double rmse_aligned = 0.0;
  // Mean point distance along the DTW path (DTW distance / path length).
  double dtw_distance = 0.0;
  // Root mean square of the point distances after linear time normalisation: both
  // resampled at the same fractions of their durations (max of the two lengths).
  double rmse_time_normalised = 0.0;
};

// Compares the columns [first, first + count) of a and b (count < 0: all).
TrajectoryComparison compare_trajectories(const Demonstration& a, const Demonstration& b, int first = 0,
                                          int count = -1, const DtwOptions& dtw_options = {});

// Linear resampling of x (rows at times t) at n evenly spaced fractions of its duration.
Eigen::MatrixXd resample_normalised(const Demonstration& d, int n);

// Index of the candidate whose first sample is nearest (Euclidean) to `start`: how a robot
// picks the mode to reproduce from where the task starts. Throws InvalidInput for no
// candidates, or one that is empty or has another number of columns.
int nearest_start(const std::vector<Demonstration>& candidates, const Eigen::RowVectorXd& start);

}  // namespace perspecta::learning
