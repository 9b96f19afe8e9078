// example.ramp: a source that emits a metric rising by `step` each tick.
// The smallest useful plugin: a spec, a process(), and the export macro.
#include <perspecta/sdk.hpp>

class Ramp : public perspecta::Node {
 public:
  // A typed port: name, type and description once, for setup() and process().
  static constexpr perspecta::Out<perspecta::Metrics> kMetrics{"metrics", "the ramp value"};

  void setup(perspecta::Spec& s) override {
    s.describe("Emits the metric `ramp` = k * step on tick k, for `frames` ticks.");
    s.output(kMetrics);
    s.param(frames_, "frames", "number of ticks", 5).range(1, 1000000);
    s.param(step_, "step", "increment per tick", 1.0);
  }
  void process(perspecta::Context& c) override {
    if (c.tick() >= frames_) return c.end_of_stream();
    perspecta::Metrics m;
    m.index = c.tick();
    m.set("ramp", step_ * double(c.tick()));
    c.emit(kMetrics, std::move(m));
  }

 private:
  int frames_ = 5;
  double step_ = 1.0;
};

PERSPECTA_PLUGIN(Ramp, "example.ramp", "1.0.0")
