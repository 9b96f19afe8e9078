// learner.gmr: Gaussian mixture regression as a trajectory-learner role (thin adapter).
#pragma once

#include "perspecta/learning/gmr.hpp"
#include "perspecta/learning/phase_params.hpp"

namespace perspecta {

class GmrLearner : public learning::PhaseLearner<learning::GmrOptions, learning::learn_gmr> {
 public:
  GmrLearner()
      : PhaseLearner(
            "Generalised trajectory by Gaussian mixture regression (Calinon et al. 2007): the demonstrations put on a "
            "common phase (DTW onto the medoid, or linear time), a GMM over (phase, pose) fitted by EM, the result "
            "E[pose | phase].") {}

 protected:
  void declare_method_params(Spec& s, learning::GmrOptions& o, const learning::GmrOptions& d) override {
    s.param(o.gmm.components, "components", "Gaussian components", d.gmm.components).range(1, 200);
    s.param(o.gmm.max_iterations, "em_iterations", "maximum EM iterations", d.gmm.max_iterations).range(1, 100000);
    s.param(o.gmm.ridge, "ridge", "added to every covariance, as a fraction of each dimension's variance",
            d.gmm.ridge)
        .range(1e-12, 1);
  }
};

}  // namespace perspecta
