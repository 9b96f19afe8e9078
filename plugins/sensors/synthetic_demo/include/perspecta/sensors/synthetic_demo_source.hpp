// sensor.synthetic_demo: rendered RGB-D demonstrations of a manipulated object with ground
// truth (paper B §VI's setting: a textured object with a dark circular marker moved by
// hand over a cluttered table, 5 demonstrations, 30 fps).
#pragma once

#include <memory>
#include <vector>

#include "perspecta/messages/tracking.hpp"
#include "perspecta/roles/sensor_driver.hpp"
#include "perspecta/sensors/demo_trajectory.hpp"
#include "perspecta/sensors/demo_world.hpp"

namespace perspecta::sensors {

class SyntheticDemoSource final : public SensorDriver {
 public:
  void open(Context& c) override;
  // What the world is rendered with: the parameters, bound in place (their defaults are
  // DemoWorldOptions').
  const DemoWorldOptions& options() const { return world_options_; }

 protected:
  void configure(Spec& s) override;
  std::shared_ptr<const RgbdFrame> grab(Context& c) override;

 private:
  // The parameters, bound in setup: the world's (clutter_objects, supersample, noise; their
  // defaults are DemoWorldOptions') and the source's own (their defaults are the declarations).
  int demonstrations_{}, first_{};
  DemoWorldOptions world_options_;
  double selection_margin_{}, click_jitter_px_{};
  double spatial_variation_{};
  std::unique_ptr<DemoWorld> world_;
  std::vector<std::vector<DemoSample>> demos_;
  std::uint64_t seed_ = 0;
  std::size_t demo_ = 0, frame_ = 0;
  std::int64_t index_ = 0;
};

}  // namespace perspecta::sensors
