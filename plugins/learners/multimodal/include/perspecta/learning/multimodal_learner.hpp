// One model per mode of the demonstrations (demonstration_modes.hpp), and reproduction
// from a start position: the mode whose generalised trajectory starts nearest, and with
// ProMP the mode's distribution conditioned on the start (promp.hpp).
#pragma once

#include <string>
#include <vector>

#include "perspecta/learning/demonstration_modes.hpp"
#include "perspecta/learning/gmr.hpp"
#include "perspecta/learning/promp.hpp"

namespace perspecta::learning {

enum class ModeModel { dtw_mean, gmr, promp };

ModeModel parse_mode_model(const std::string& name, const std::string& who);

struct MultimodalOptions {
  ModeOptions modes;
  ModeModel model = ModeModel::gmr;
  GmrOptions gmr;
  PrompOptions promp;
  std::vector<int> angle_columns;
  // ProMP only: condition the chosen mode on the start (standard deviation of the start, in
  // the units of the columns); 0 = reproduce the mode's mean.
  double start_sigma = 0.0;
  // Not conditioned on the start (dtw_mean, gmr, or promp with start_sigma 0): move the
  // chosen mode's trajectory to the start (shifted_to_start); false = reproduce it as learned.
  bool shift_to_start = false;
};

struct MultimodalResult {
  DemonstrationModes modes;
  std::vector<Demonstration> generalised;   // per mode
  std::vector<PrompResult> promp;           // per mode, with ModeModel::promp
};

MultimodalResult learn_multimodal(std::vector<Demonstration> demonstrations, const MultimodalOptions& options);

// `d` moved to `start`: every sample shifted by (start - first sample) times a weight
// falling linearly from 1 at the first sample to 0 at the last, so the end stays where it
// was (every LASA shape ends at the same target). The baseline of reproducing from a
// known start (docs/learning.md, `dtw_mean_from_start`). Throws InvalidInput when the
// start's columns differ from the trajectory's.
Demonstration shifted_to_start(const Demonstration& d, const Eigen::RowVectorXd& start);

// The trajectory reproduced from `start`: the nearest-starting mode, conditioned on the
// start if options.start_sigma > 0 and the model is ProMP, else moved to it
// (shifted_to_start) if options.shift_to_start.
Demonstration reproduce_from_start(const MultimodalResult& result, const MultimodalOptions& options,
                                   const Eigen::RowVectorXd& start);

}  // namespace perspecta::learning
