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
    learning::LearnerOptions o;
    o.lbg.codebook_size = codebook_size_;
    o.lbg.split_epsilon = split_epsilon_;
    o.lbg.tolerance = lbg_tolerance_;
    o.states = states_;
    o.min_states = min_states_;
    o.max_states = std::max(max_states_, min_states_);
    o.max_jump = max_jump_;
    o.keypoints.position_change = key_position_;
    o.keypoints.velocity_change = key_velocity_;
    o.keypoints.min_spacing = key_spacing_;
    o.keypoints.extremum_change = key_extremum_;
    o.keypoints.smoothing = key_smoothing_;
    o.observations.velocity_window = velocity_window_;
    o.observations.velocity_weight = velocity_weight_;
    o.baum_welch.max_iterations = bw_iterations_;
    o.baum_welch.tolerance = bw_tolerance_;
    o.baum_welch.emission_pseudocount = emission_pseudocount_;
    o.baum_welch.transition_pseudocount = transition_pseudocount_;
    o.dtw_band = dtw_band_;
    o.spline.p = smoothing_;
    o.weighting = weighting_ == "inverse_variance" ? learning::KeypointWeighting::inverse_variance
                                                   : learning::KeypointWeighting::uniform;
    o.output_samples = output_samples_;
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
    s.param(codebook_size_, "codebook_size", "LBG codebook size (paper: 128)", 128).range(1, 4096);
    s.param(split_epsilon_, "split_epsilon", "LBG split perturbation, in standard deviations", 0.01).range(1e-6, 1);
    s.param(lbg_tolerance_, "lbg_tolerance", "LBG Lloyd stop: relative distortion decrease", 1e-3).range(0, 1);
    s.param(states_, "states", "HMM states (0: from the minimum-distortion demonstration's key points)", 0)
        .range(0, 1000);
    s.param(min_states_, "min_states", "lower bound on the automatic number of states", 3).range(2, 1000);
    s.param(max_states_, "max_states", "upper bound on the automatic number of states", 64).range(2, 1000);
    s.param(max_jump_, "max_jump", "Bakis topology: largest forward jump between states", 2).range(1, 100);
    s.param(key_position_, "keypoint_position_change",
            "initial key points: a pose coordinate moved this far since the last one (standard deviations)", 0.5)
        .range(1e-6, 100);
    s.param(key_velocity_, "keypoint_velocity_change",
            "initial key points: a velocity coordinate changed this much since the last one (standard deviations)",
            1.0)
        .range(1e-6, 100);
    s.param(key_extremum_, "keypoint_extremum_change",
            "initial key points: an extremum of a coordinate that moved this far since the last one", 0.2)
        .range(0, 100);
    s.param(key_smoothing_, "keypoint_smoothing", "initial key points: moving average over +- samples first", 5)
        .range(0, 10000);
    s.param(key_spacing_, "keypoint_min_spacing", "initial key points: minimum spacing in samples", 5)
        .range(1, 100000);
    s.param(velocity_window_, "velocity_window", "velocity by central difference over +- this many samples", 3)
        .range(1, 1000);
    s.param(velocity_weight_, "velocity_weight", "weight of the standardised velocity in the observations", 1.0)
        .range(0, 100);
    s.param(bw_iterations_, "baum_welch_iterations", "maximum Baum-Welch iterations", 100).range(0, 100000);
    s.param(bw_tolerance_, "baum_welch_tolerance", "Baum-Welch stop: relative log-likelihood increase", 1e-5)
        .range(0, 1);
    s.param(emission_pseudocount_, "emission_pseudocount",
            "added to every emission count (unseen symbols keep a non-zero probability)", 1e-3)
        .range(0, 1e6);
    s.param(transition_pseudocount_, "transition_pseudocount", "added to every allowed transition count", 0.0)
        .range(0, 1e6);
    s.param(dtw_band_, "dtw_band", "Sakoe-Chiba band as a fraction of the reference length (-1: none)", -1.0)
        .range(-1, 1);
    s.param(smoothing_, "smoothing",
            "spline smoothing p in (0, 1] on [0,1]-scaled time (1 = interpolate), -1 = generalised cross-validation",
            -1.0)
        .range(-1, 1);
    s.param(weighting_, "weighting", "key-point weights in the spline regression", "uniform")
        .choices({"uniform", "inverse_variance"});
    s.param(output_samples_, "output_samples",
            "samples of the generalised trajectory (0: the reference demonstration's time vector)", 0)
        .range(0, 1000000);
    s.param(angle_names_, "angle_columns",
            "columns unwrapped as angles (empty: those named roll, pitch, yaw)", std::vector<std::string>{});
    s.param(model_file_, "model_file", "if set, the learned model is also saved here (YAML)", "").output_path();
    s.param(save_model_, "save_model", "save the learned model as model.yaml in the node's run folder", true);
  }

 public:
  void open(Context& c) override {
    run_model_file_ = save_model_ ? (c.output_dir() / "model.yaml").string() : std::string();
  }

 private:
  int codebook_size_ = 128, states_ = 0, min_states_ = 3, max_states_ = 64, max_jump_ = 2, key_spacing_ = 10;
  int velocity_window_ = 3, bw_iterations_ = 100, output_samples_ = 0, key_smoothing_ = 5;
  double split_epsilon_ = 0.01, lbg_tolerance_ = 1e-3, key_position_ = 0.5, key_velocity_ = 1.0, key_extremum_ = 0.2;
  double velocity_weight_ = 1.0, bw_tolerance_ = 1e-5, emission_pseudocount_ = 1e-3, transition_pseudocount_ = 0.0;
  double dtw_band_ = -1.0, smoothing_ = -1.0;
  std::string weighting_ = "uniform", model_file_, run_model_file_;
  bool save_model_ = true;
  std::vector<std::string> angle_names_;
};

}  // namespace perspecta
