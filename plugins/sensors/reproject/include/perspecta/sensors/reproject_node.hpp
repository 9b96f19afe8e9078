// sensor.reproject: a frame and its true heads as a virtual robot camera sees them
// (virtual_camera.hpp; node class, the export is in node.cpp).
#pragma once

#include "perspecta/node.hpp"
#include "perspecta/sensors/virtual_camera.hpp"

namespace perspecta::sensors {

class ReprojectNode : public Node {
 public:
  void setup(Spec& s) override;
  void process(Context& c) override;

  // What the virtual camera is made with: the parameters, bound in place (their defaults are
  // VirtualCameraParams').
  const VirtualCameraParams& options() const { return p_; }

 private:
  VirtualCameraParams p_;
};

}  // namespace perspecta::sensors
