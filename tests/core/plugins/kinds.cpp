// test.kinds: one parameter of each kind beyond numbers and strings (issue 14, step 2), for
// `perspecta describe` (text and --markdown) and the loader's messages. Passes its input on.
#include <chrono>

#include "number.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/plugin.hpp"

namespace {
enum class Mode { fast, exact };

class Kinds : public perspecta::Node {
 public:
  void setup(perspecta::Spec& s) override {
    using namespace std::chrono_literals;
    s.describe("Passes its input on; declares an enum, a duration, a vector and intrinsics.");
    s.input<perspecta_test::Number>("in", "value");
    s.output<perspecta_test::Number>("out", "the same value");
    s.param(mode_, "mode", "how", Mode::fast, {{Mode::fast, "fast"}, {Mode::exact, "exact"}});
    s.param(period_, "period", "between frames", std::chrono::milliseconds(33)).range(1ms, 1s);
    s.param(origin_, "origin_m", "a point", Eigen::Vector3d(0.6, 0, 0.5)).range(-5, 5);
    s.param(K_, "intrinsics", "pinhole camera", perspecta::Intrinsics{});
  }
  void process(perspecta::Context& c) override { c.emit("out", *c.get<perspecta_test::Number>("in")); }

 private:
  Mode mode_ = Mode::fast;
  std::chrono::milliseconds period_{33};
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  perspecta::Intrinsics K_;
};
}  // namespace
PERSPECTA_PLUGIN(Kinds, "test.kinds", "1.0.0")
