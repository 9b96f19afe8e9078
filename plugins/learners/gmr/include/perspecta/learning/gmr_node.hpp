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
    learning::GmrOptions o = options_;
    const std::vector<std::string> dims = learning::columns_of(demos);
    o.angle_columns = learning::angle_columns(dims);
    return learning::to_trajectory(learning::learn_gmr(learning::to_demonstrations(demos), o).generalised, dims);
  }

  // The options the regression runs with (angle_columns are set per demonstration set).
  const learning::GmrOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Generalised trajectory by Gaussian mixture regression (Calinon et al. 2007): the demonstrations put on a "
        "common phase (DTW onto the medoid, or linear time), a GMM over (phase, pose) fitted by EM, the result "
        "E[pose | phase].");
    learning::GmrOptions& o = options_;   // bound in place: each default is the struct's
    const learning::GmrOptions d;
    s.param(o.gmm.components, "components", "Gaussian components", d.gmm.components).range(1, 200);
    s.param(o.gmm.max_iterations, "em_iterations", "maximum EM iterations", d.gmm.max_iterations).range(1, 100000);
    s.param(o.gmm.ridge, "ridge", "added to every covariance, as a fraction of each dimension's variance",
            d.gmm.ridge)
        .range(1e-12, 1);
    learning::declare_phase_params(s, o);
  }

 private:
  learning::GmrOptions options_;
};

}  // namespace perspecta
