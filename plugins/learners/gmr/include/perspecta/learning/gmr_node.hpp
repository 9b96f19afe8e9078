// learner.gmr: Gaussian mixture regression as a trajectory-learner role (thin adapter).
#pragma once

#include "perspecta/learning/gmr.hpp"
#include "perspecta/learning/phase_params.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/roles/trajectory_learner.hpp"

namespace perspecta {

class GmrLearner : public TrajectoryLearner {
 public:
  Trajectory learn(const std::vector<Trajectory>& demos) override {
    learning::GmrOptions o;
    o.gmm.components = components_;
    o.gmm.max_iterations = iterations_;
    o.gmm.ridge = ridge_;
    o.alignment = learning::parse_phase_method(phase_.alignment, "learner.gmr");
    o.dtw_band = phase_.dtw_band;
    o.output_samples = phase_.output_samples;
    const std::vector<std::string> dims = learning::columns_of(demos);
    o.angle_columns = learning::angle_columns(dims);
    return learning::to_trajectory(learning::learn_gmr(learning::to_demonstrations(demos), o).generalised, dims);
  }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Generalised trajectory by Gaussian mixture regression (Calinon et al. 2007): the demonstrations put on a "
        "common phase (DTW onto the medoid, or linear time), a GMM over (phase, pose) fitted by EM, the result "
        "E[pose | phase].");
    s.param(components_, "components", "Gaussian components", 8).range(1, 200);
    s.param(iterations_, "em_iterations", "maximum EM iterations", 200).range(1, 100000);
    s.param(ridge_, "ridge", "added to every covariance, as a fraction of each dimension's variance", 1e-4)
        .range(1e-12, 1);
    phase_.declare(s);
  }

 private:
  int components_ = 8, iterations_ = 200;
  double ridge_ = 1e-4;
  learning::PhaseParams phase_;
};

}  // namespace perspecta
