// sensor.reproject: a frame and its true heads as a virtual robot camera sees them
// (virtual_camera.hpp; node class, the export is in node.cpp).
#pragma once

#include <vector>

#include "perspecta/node.hpp"
#include "perspecta/sensors/virtual_camera.hpp"

namespace perspecta::sensors {

class ReprojectNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

 private:
  VirtualCameraParams p_;
  std::vector<double> K_;
  int width_ = 640, height_ = 480;
};

}  // namespace perspecta::sensors
