// learner.promp: the mean of a probabilistic movement primitive as a trajectory-learner
// role (thin adapter). Reproduction from a new start is learner.multimodal's
// (model: promp, start_sigma > 0).
#pragma once

#include "perspecta/learning/phase_params.hpp"
#include "perspecta/learning/promp.hpp"

namespace perspecta {

class PrompLearner : public learning::PhaseLearner<learning::PrompOptions, learning::learn_promp> {
 public:
  PrompLearner()
      : PhaseLearner(
            "Generalised trajectory as the mean of a probabilistic movement primitive (Paraschos et al. 2013): "
            "normalised Gaussian basis functions of a common phase, one weight vector per demonstration by "
            "least squares, their Gaussian's mean.") {}

 protected:
  void declare_method_params(Spec& s, learning::PrompOptions& o, const learning::PrompOptions& d) override {
    s.param(o.basis, "basis", "Gaussian basis functions over the phase", d.basis).range(2, 1000);
    s.param(o.width, "width", "basis standard deviation, in centre spacings", d.width).range(0.05, 20);
    s.param(o.ridge, "ridge", "ridge on the per-demonstration least squares (relative)", d.ridge).range(0, 1);
    s.param(o.weight_prior, "weight_prior", "added to the weight covariance's diagonal (fraction of its mean)",
            d.weight_prior)
        .range(1e-9, 100);
  }
};

}  // namespace perspecta
