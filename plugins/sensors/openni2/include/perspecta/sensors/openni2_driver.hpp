// sensor.openni2: a live OpenNI2 device or an .oni recording (node class; the export
// is in node.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/roles/sensor_driver.hpp"
#include "perspecta/sensors/openni2_camera.hpp"

namespace perspecta::sensors {

class OpenNI2Driver : public SensorDriver {
 public:
  void open(Context& c) override;
  void close() override;
  // The camera's options (resolution and mount are added at open): what the parameters bound.
  const OpenNI2Options& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::shared_ptr<const RgbdFrame> grab(Context& c) override;

 private:
  OpenNI2Options options_;   // the parameters, bound in place (defaults: the struct's)
  std::vector<double> resolution_;
  OpenNI2Camera camera_;
};

}  // namespace perspecta::sensors
