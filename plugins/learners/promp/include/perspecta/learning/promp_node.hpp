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
    learning::PrompOptions o = options_;
    o.angle_columns = learning::angle_columns(dims);
    return o;
  }
  // The options every learn() starts from: what the parameters bound.
  const learning::PrompOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Generalised trajectory as the mean of a probabilistic movement primitive (Paraschos et al. 2013): "
        "normalised Gaussian basis functions of a common phase, one weight vector per demonstration by "
        "least squares, their Gaussian's mean.");
    learning::PrompOptions& o = options_;   // bound in place: each default is the struct's
    const learning::PrompOptions d;
    s.param(o.basis, "basis", "Gaussian basis functions over the phase", d.basis).range(2, 1000);
    s.param(o.width, "width", "basis standard deviation, in centre spacings", d.width).range(0.05, 20);
    s.param(o.ridge, "ridge", "ridge on the per-demonstration least squares (relative)", d.ridge).range(0, 1);
    s.param(o.weight_prior, "weight_prior", "added to the weight covariance's diagonal (fraction of its mean)",
            d.weight_prior)
        .range(1e-9, 100);
    learning::declare_phase_params(s, o);
  }

 private:
  learning::PrompOptions options_;
};

}  // namespace perspecta
