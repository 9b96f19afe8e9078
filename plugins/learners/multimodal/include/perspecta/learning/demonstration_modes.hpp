// Multi-modal front end: demonstrations that draw different patterns (the LASA
// Multi_Models sets) are clustered into modes before learning, so that no model averages
// two patterns into a trajectory that is neither. Average-linkage agglomerative clustering
// on the DTW distances of the standardised poses; the dendrogram is cut where the mean
// silhouette (Rousseeuw 1987) is highest if it reaches `min_silhouette` (0.5: "a reasonable
// structure", Kaufman & Rousseeuw 1990), else everything is one mode.
#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "perspecta/learning/observations.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"   // nearest_start

namespace perspecta::learning {

struct ModeOptions {
  double min_silhouette = 0.5;
  int max_modes = 4;
  double dtw_band = -1.0;
};

struct DemonstrationModes {
  std::vector<int> mode_of;                 // per demonstration, modes numbered by size (0 = largest)
  std::vector<std::vector<int>> members;    // per mode, demonstration indices ascending
  std::vector<double> merge_distances;      // the dendrogram's K - 1 merge distances, ascending
  double silhouette = std::numeric_limits<double>::quiet_NaN();   // of the cut (NaN: one mode)
  Eigen::MatrixXd distances;                // K x K DTW distances used
};

// Throws InvalidInput for no demonstrations or options out of range.
DemonstrationModes cluster_demonstrations(const std::vector<Demonstration>& demonstrations, const ModeOptions& options);

}  // namespace perspecta::learning
