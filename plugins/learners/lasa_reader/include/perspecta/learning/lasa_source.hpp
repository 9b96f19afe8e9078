// demos.lasa: a source node emitting LASA handwriting demonstrations from a .mat file.
#pragma once

#include "perspecta/learning/demonstration_source.hpp"
#include "perspecta/learning/lasa.hpp"

namespace perspecta {

class LasaSource : public learning::DemonstrationSource {
 public:
  void setup(Spec& s) override {
    s.describe(
        "LASA handwriting demonstrations from a MATLAB .mat file (struct array `demos` with `pos` in millimetres "
        "and `t`). Emits, on the first tick, the selected demonstrations and the others (held out), then ends.");
    s.param(file_, "file", "LASA .mat file", "").required().input_file();
    declare_demonstrations(s, "the selected demonstrations (metres, columns x, y)",
                           "the demonstrations not selected (e.g. for evaluation)",
                           "indices (0-based) of the demonstrations to emit; empty = all");
    s.param(scale_, "scale", "factor applied to the positions (0.001: millimetres to metres)", 0.001)
        .range(1e-12, 1e12);
  }

  void open(Context& c) override { set_demonstrations(c, learning::read_lasa(file_, scale_), file_); }

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  std::string file_;
  double scale_{};
};

}  // namespace perspecta
