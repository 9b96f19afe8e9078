// What every learner that puts demonstrations on a common phase shares (learner.gmr,
// learner.promp): the phase parameters, declared once here so their names, defaults and ranges
// agree, bound straight into the learner's options (GmrOptions, PrompOptions: alignment,
// dtw_band, output_samples), whose member initialisers are the defaults; and the learner
// role around such a method (PhaseLearner).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "perspecta/learning/phase_alignment.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/roles/trajectory_learner.hpp"
#include "perspecta/spec.hpp"

namespace perspecta::learning {

template <class Options>
void declare_phase_params(Spec& s, Options& o) {
  const Options d;
  s.param(o.alignment, "alignment", "how the demonstrations get a common phase", d.alignment,
          {{PhaseMethod::dtw_to_medoid, "dtw_to_medoid"}, {PhaseMethod::time_normalised, "time_normalised"}});
  s.param(o.dtw_band, "dtw_band", "Sakoe-Chiba band as a fraction of the medoid's length (-1: none)", d.dtw_band)
      .range(-1, 1);
  s.param(o.output_samples, "output_samples", "samples of the result (0: the reference demonstration's)",
          d.output_samples)
      .range(0, 1000000);
}

// A trajectory learner (roles/trajectory_learner.hpp) around a phase method
// `Learn(std::vector<Demonstration>, const Options&)`, whose result has `generalised`. The
// options are bound in place: the method's own parameters (declare_method_params, each default
// the struct's), then the phase parameters; every learn() runs with them and the angle
// columns (roll, pitch, yaw) of its demonstrations.
template <class Options, auto Learn>
class PhaseLearner : public TrajectoryLearner {
 public:
  Trajectory learn(const std::vector<Trajectory>& demos) override {
    const std::vector<std::string> dims = columns_of(demos);
    return to_trajectory(Learn(to_demonstrations(demos), options(dims)).generalised, dims);
  }

  // The options a learn() of demonstrations with columns `dims` runs with.
  Options options(const std::vector<std::string>& dims) const {
    Options o = options_;
    o.angle_columns = angle_columns(dims);
    return o;
  }
  // The options every learn() starts from: what the parameters bound.
  const Options& options() const { return options_; }

 protected:
  // `description`: the node's (Spec::describe).
  explicit PhaseLearner(std::string description) : description_(std::move(description)) {}

  // Declares the method's own parameters into `o` (the defaults: `d`, a default Options).
  virtual void declare_method_params(Spec& s, Options& o, const Options& d) = 0;

  void configure(Spec& s) final {
    s.describe(description_);
    declare_method_params(s, options_, Options{});
    declare_phase_params(s, options_);
  }

 private:
  std::string description_;
  Options options_;
};

}  // namespace perspecta::learning
