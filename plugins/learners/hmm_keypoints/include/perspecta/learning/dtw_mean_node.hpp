// learner.dtw_mean: baseline learner, the mean of the demonstrations DTW-aligned to their medoid.
#pragma once

#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/learning/trajectory_learner.hpp"
#include "perspecta/roles/trajectory_learner.hpp"

namespace perspecta {

class DtwMeanLearner : public TrajectoryLearner {
 public:
  Trajectory learn(const std::vector<Trajectory>& demos) override {
    return learning::to_trajectory(learning::dtw_mean_trajectory(learning::to_demonstrations(demos), dtw_band_),
                                   learning::columns_of(demos));
  }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Baseline generalised trajectory: every demonstration DTW-aligned to the medoid demonstration and the "
        "aligned samples averaged on the medoid's time vector.");
    s.param(dtw_band_, "dtw_band", "Sakoe-Chiba band as a fraction of the longer sequence (-1: none)", -1.0)
        .range(-1, 1);
  }

 private:
  double dtw_band_{};   // bound in setup (its default is the declaration)
};

}  // namespace perspecta
