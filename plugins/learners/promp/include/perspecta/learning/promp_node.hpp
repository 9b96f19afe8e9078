// learner.promp: the mean of a probabilistic movement primitive as a trajectory-learner
// role (thin adapter). Reproduction from a new start is learner.multimodal's
// (model: promp, start_sigma > 0).
#pragma once

#include "perspecta/learning/promp.hpp"
#include "perspecta/learning/phase_params.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/roles/trajectory_learner.hpp"

namespace perspecta {

class PrompLearner : public TrajectoryLearner {
 public:
  Trajectory learn(const std::vector<Trajectory>& demos) override {
    const std::vector<std::string> dims = learning::columns_of(demos);
    return learning::to_trajectory(learning::learn_promp(learning::to_demonstrations(demos), options(dims)).generalised, dims);
  }

  learning::PrompOptions options(const std::vector<std::string>& dims) const {
    learning::PrompOptions o;
    o.basis = basis_;
    o.width = width_;
    o.ridge = ridge_;
    o.weight_prior = weight_prior_;
    o.alignment = learning::parse_phase_method(phase_.alignment, "learner.promp");
    o.dtw_band = phase_.dtw_band;
    o.output_samples = phase_.output_samples;
    o.angle_columns = learning::angle_columns(dims);
    return o;
  }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Generalised trajectory as the mean of a probabilistic movement primitive (Paraschos et al. 2013): "
        "normalised Gaussian basis functions of a common phase, one weight vector per demonstration by "
        "least squares, their Gaussian's mean.");
    s.param(basis_, "basis", "Gaussian basis functions over the phase", 20).range(2, 1000);
    s.param(width_, "width", "basis standard deviation, in centre spacings", 1.0).range(0.05, 20);
    s.param(ridge_, "ridge", "ridge on the per-demonstration least squares (relative)", 1e-6).range(0, 1);
    s.param(weight_prior_, "weight_prior", "added to the weight covariance's diagonal (fraction of its mean)", 1e-2)
        .range(1e-9, 100);
    phase_.declare(s);
  }

 private:
  int basis_ = 20;
  double width_ = 1.0, ridge_ = 1e-6, weight_prior_ = 1e-2;
  learning::PhaseParams phase_;
};

}  // namespace perspecta
