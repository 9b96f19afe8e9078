// Putting demonstrations on a common phase in [0, 1] before a model over phase is fitted
// (the learners learner.gmr and learner.promp, and the mode clustering of
// learner.multimodal): either linear time normalisation, or DTW onto the medoid
// demonstration (the alignment learner.dtw_mean averages over).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "perspecta/learning/observations.hpp"

namespace perspecta::learning {

// Checks every demonstration (check_demonstration, >= 3 samples), gives unnamed ones the
// name "#k", requires equal column counts and unwraps the angle columns. Throws
// InvalidInput naming `who` and the demonstration.
void prepare_demonstrations(std::vector<Demonstration>& demos, const std::vector<int>& angle_columns,
                            const std::string& who);

// A Sakoe-Chiba band given as a fraction of a length, in samples (< 0: none).
int band_samples(double fraction, Eigen::Index length);

// DTW distances between every pair of demonstrations on the pose standardised over all
// of them (K x K, symmetric, zero diagonal).
Eigen::MatrixXd dtw_distance_matrix(const std::vector<Demonstration>& demos, double dtw_band = -1.0);

// The demonstration with the smallest total distance to the others.
int medoid(const Eigen::MatrixXd& distances);

enum class PhaseMethod {
  time_normalised,   // phase = (t - t_0) / (t_end - t_0) of each demonstration
  dtw_to_medoid,     // phase = the medoid's normalised time of the samples DTW aligns with
};

PhaseMethod parse_phase_method(const std::string& name, const std::string& who);

struct PhaseAlignment {
  int reference = 0;                    // the medoid (dtw_to_medoid) or demonstration 0
  // Per demonstration, per sample, non-decreasing in [0, 1]: a normalised time (of the
  // demonstration itself, or of the medoid at the samples aligned with it).
  std::vector<Eigen::VectorXd> phase;
};

// demos must have passed prepare_demonstrations.
PhaseAlignment align_phases(const std::vector<Demonstration>& demos, PhaseMethod method, double dtw_band = -1.0);

// Time of the reference demonstration at each phase: t_0 + phase (t_end - t_0).
Eigen::VectorXd time_of_phase(const Demonstration& reference, const Eigen::VectorXd& phase);

}  // namespace perspecta::learning
