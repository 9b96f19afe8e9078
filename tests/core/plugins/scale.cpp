// test.scale: in * factor. Same ports as test.noise, other parameters: the plugin a
// variant swaps in (issue 17).
#include "number.hpp"
#include "perspecta/plugin.hpp"

namespace {
class Scale : public perspecta::Node {
 public:
  void setup(perspecta::Spec& s) override {
    s.describe("Multiplies its input by a factor.");
    s.input<perspecta_test::Number>("in", "value");
    s.output<perspecta_test::Number>("out", "value times factor");
    s.param(factor_, "factor", "multiplier", 1.0).range(-1e6, 1e6);
  }
  void process(perspecta::Context& c) override {
    perspecta_test::Number out = *c.get<perspecta_test::Number>("in");
    out.value *= factor_;
    c.emit("out", out);
  }

 private:
  double factor_ = 1;
};
}  // namespace
PERSPECTA_PLUGIN(Scale, "test.scale", "1.0.0")
