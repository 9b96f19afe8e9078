// learner.hmm_keypoints: the paper B §V pipeline as a trajectory-learner role (thin adapter).
#pragma once

#include <algorithm>

#include "perspecta/learning/model_io.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/learning/trajectory_learner.hpp"
#include "perspecta/roles/trajectory_learner.hpp"

namespace perspecta {

class HmmKeypointLearner : public TrajectoryLearner {
 public:
  Trajectory learn(const std::vector<Trajectory>& demos) override {
    learning::LearnerOptions o = options_;
    o.max_states = std::max(o.max_states, o.min_states);
    const std::vector<std::string> dims = learning::columns_of(demos);
    if (angle_names_.empty()) {
      o.angle_columns = learning::angle_columns(dims);
    } else {
      for (const auto& name : angle_names_) {
        auto it = std::find(dims.begin(), dims.end(), name);
        if (it == dims.end())
          throw InvalidInput("learner.hmm_keypoints: angle_columns names '" + name +
                             "', which is not a column of the demonstrations");
        o.angle_columns.push_back(int(it - dims.begin()));
      }
    }
    learning::LearningResult r = learning::learn_generalised_trajectory(learning::to_demonstrations(demos), o);
    if (!model_file_.empty()) learning::save_model(r.model, model_file_);
    if (!run_model_file_.empty()) learning::save_model(r.model, run_model_file_);
    return learning::to_trajectory(r.generalised, dims);
  }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Generalised trajectory from demonstrations (paper B §V): pose+velocity observations, LBG codebook, "
        "discrete Bakis HMM trained with Baum-Welch, key points at Viterbi state transitions, DTW onto a common "
        "time vector, smoothing cubic spline through all key points.");
    // Bound straight into the learner's options: each default is LearnerOptions' own.
    learning::LearnerOptions& o = options_;
    const learning::LearnerOptions d;
    s.param(o.lbg.codebook_size, "codebook_size", "LBG codebook size (paper: 128)", d.lbg.codebook_size).range(1, 4096);
    s.param(o.lbg.split_epsilon, "split_epsilon", "LBG split perturbation, in standard deviations", d.lbg.split_epsilon)
        .range(1e-6, 1);
    s.param(o.lbg.tolerance, "lbg_tolerance", "LBG Lloyd stop: relative distortion decrease", d.lbg.tolerance)
        .range(0, 1);
    s.param(o.states, "states", "HMM states (0: from the minimum-distortion demonstration's key points)", d.states)
        .range(0, 1000);
    s.param(o.min_states, "min_states", "lower bound on the automatic number of states", d.min_states).range(2, 1000);
    s.param(o.max_states, "max_states", "upper bound on the automatic number of states", d.max_states).range(2, 1000);
    s.param(o.max_jump, "max_jump", "Bakis topology: largest forward jump between states", d.max_jump).range(1, 100);
    s.param(o.keypoints.position_change, "keypoint_position_change",
            "initial key points: a pose coordinate moved this far since the last one (standard deviations)",
            d.keypoints.position_change)
        .range(1e-6, 100);
    s.param(o.keypoints.velocity_change, "keypoint_velocity_change",
            "initial key points: a velocity coordinate changed this much since the last one (standard deviations)",
            d.keypoints.velocity_change)
        .range(1e-6, 100);
    s.param(o.keypoints.extremum_change, "keypoint_extremum_change",
            "initial key points: an extremum of a coordinate that moved this far since the last one",
            d.keypoints.extremum_change)
        .range(0, 100);
    s.param(o.keypoints.smoothing, "keypoint_smoothing", "initial key points: moving average over +- samples first",
            d.keypoints.smoothing)
        .range(0, 10000);
    s.param(o.keypoints.min_spacing, "keypoint_min_spacing", "initial key points: minimum spacing in samples",
            d.keypoints.min_spacing)
        .range(1, 100000);
    s.param(o.observations.velocity_window, "velocity_window",
            "velocity by central difference over +- this many samples", d.observations.velocity_window)
        .range(1, 1000);
    s.param(o.observations.velocity_weight, "velocity_weight",
            "weight of the standardised velocity in the observations", d.observations.velocity_weight)
        .range(0, 100);
    s.param(o.baum_welch.max_iterations, "baum_welch_iterations", "maximum Baum-Welch iterations",
            d.baum_welch.max_iterations)
        .range(0, 100000);
    s.param(o.baum_welch.tolerance, "baum_welch_tolerance", "Baum-Welch stop: relative log-likelihood increase",
            d.baum_welch.tolerance)
        .range(0, 1);
    s.param(o.baum_welch.emission_pseudocount, "emission_pseudocount",
            "added to every emission count (unseen symbols keep a non-zero probability)",
            d.baum_welch.emission_pseudocount)
        .range(0, 1e6);
    s.param(o.baum_welch.transition_pseudocount, "transition_pseudocount", "added to every allowed transition count",
            d.baum_welch.transition_pseudocount)
        .range(0, 1e6);
    s.param(o.dtw_band, "dtw_band", "Sakoe-Chiba band as a fraction of the reference length (-1: none)", d.dtw_band)
        .range(-1, 1);
    s.param(o.spline.p, "smoothing",
            "spline smoothing p in (0, 1] on [0,1]-scaled time (1 = interpolate), -1 = generalised cross-validation",
            d.spline.p)
        .range(-1, 1);
    s.param(o.weighting, "weighting", "key-point weights in the spline regression", d.weighting,
            {{learning::KeypointWeighting::uniform, "uniform"},
             {learning::KeypointWeighting::inverse_variance, "inverse_variance"}});
    s.param(o.output_samples, "output_samples",
            "samples of the generalised trajectory (0: the reference demonstration's time vector)", d.output_samples)
        .range(0, 1000000);
    s.param(angle_names_, "angle_columns",
            "columns unwrapped as angles (empty: those named roll, pitch, yaw)", std::vector<std::string>{});
    s.param(model_file_, "model_file", "if set, the learned model is also saved here (YAML)", "").output_path();
    s.param(save_model_, "save_model", "save the learned model as model.yaml in the node's run folder", true);
  }

 public:
  // The options the learner runs with (angle_columns and max_states >= min_states are settled
  // per demonstration set in learn()).
  const learning::LearnerOptions& options() const { return options_; }

  void open(Context& c) override {
    run_model_file_ = save_model_ ? (c.output_dir() / "model.yaml").string() : std::string();
  }

 private:
  learning::LearnerOptions options_;   // the parameters, bound in place
  std::string model_file_, run_model_file_;
  bool save_model_ = true;
  std::vector<std::string> angle_names_;
};

}  // namespace perspecta
