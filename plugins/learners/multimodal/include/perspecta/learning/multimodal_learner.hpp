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
};

struct MultimodalResult {
  DemonstrationModes modes;
  std::vector<Demonstration> generalised;   // per mode
  std::vector<PrompResult> promp;           // per mode, with ModeModel::promp
};

MultimodalResult learn_multimodal(std::vector<Demonstration> demonstrations, const MultimodalOptions& options);

// The trajectory reproduced from `start`: the nearest-starting mode, conditioned on the
// start if options.start_sigma > 0 and the model is ProMP.
Demonstration reproduce_from_start(const MultimodalResult& result, const MultimodalOptions& options,
                                   const Eigen::RowVectorXd& start);

}  // namespace perspecta::learning
