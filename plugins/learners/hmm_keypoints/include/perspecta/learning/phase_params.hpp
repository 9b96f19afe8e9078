// The parameters every learner that puts demonstrations on a common phase declares
// (learner.gmr, learner.promp): declared once here so their names, defaults and ranges agree,
// bound straight into the learner's options (GmrOptions, PrompOptions: alignment, dtw_band,
// output_samples), whose member initialisers are the defaults.
#pragma once

#include "perspecta/learning/phase_alignment.hpp"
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

}  // namespace perspecta::learning
