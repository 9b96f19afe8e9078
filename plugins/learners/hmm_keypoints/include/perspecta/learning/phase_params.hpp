// The parameters every learner that puts demonstrations on a common phase declares
// (learner.gmr, learner.promp): declared once here so their names, defaults and ranges agree.
#pragma once

#include <string>

#include "perspecta/spec.hpp"

namespace perspecta::learning {

struct PhaseParams {
  std::string alignment = "dtw_to_medoid";
  double dtw_band = -1.0;
  int output_samples = 0;

  void declare(Spec& s) {
    s.param(alignment, "alignment", "how the demonstrations get a common phase", "dtw_to_medoid")
        .choices({"dtw_to_medoid", "time_normalised"});
    s.param(dtw_band, "dtw_band", "Sakoe-Chiba band as a fraction of the medoid's length (-1: none)", -1.0)
        .range(-1, 1);
    s.param(output_samples, "output_samples", "samples of the result (0: the reference demonstration's)", 0)
        .range(0, 1000000);
  }
};

}  // namespace perspecta::learning
