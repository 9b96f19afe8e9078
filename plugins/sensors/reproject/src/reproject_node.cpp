#include "perspecta/sensors/reproject_node.hpp"

#include <utility>

namespace perspecta::sensors {

void ReprojectNode::setup(Spec& s) {
  s.describe(
      "A depth frame and its true heads as seen by a virtual robot camera (paper A §VI-A's mount): the robot root "
      "stands distance_m behind the first true head along the source camera's x axis (the source camera taken as "
      "level, the root at its height), the camera height_m above the root, pitched pitch_deg down; every valid "
      "source pixel is moved into it and splatted into a width x height depth image (z-buffer), the truth moved "
      "alike. Depth only: colour is dropped.");
  s.input<RgbdFrame>("frame", "the recorded frame (depth, intrinsics)");
  s.input<HeadPoses>("truth", "its true heads in the source camera (e.g. sensor.biwi's truth)");
  s.output<RgbdFrame>("frame", "the frame as the virtual camera sees it (T_R_K = the virtual mount)");
  s.output<HeadPoses>("truth", "the true heads in the virtual camera");
  s.param(p_.distance_m, "distance_m", "horizontal distance of the head ahead of the virtual robot root (m)", 2.0)
      .range(0.3, 10.0);
  s.param(p_.height_m, "height_m", "virtual camera above the robot root (m; paper A: 0.575)", 0.575).range(-3.0, 3.0);
  s.param(p_.pitch_deg, "pitch_deg", "virtual camera pitched down (degrees; paper A: 26)", 26.0).range(-89.0, 89.0);
  s.param(K_, "intrinsics", "[fx, fy, cx, cy] of the virtual depth image (pixels)",
          std::vector<double>{575.816, 575.816, 320.0, 240.0})
      .size(4)
      .range(-10000.0, 10000.0);
  s.param(width_, "width", "virtual image width (pixels)", 640).range(1, 8192);
  s.param(height_, "height", "virtual image height (pixels)", 480).range(1, 8192);
}

void ReprojectNode::open(Context&) {
  if (!(K_[0] > 0) || !(K_[1] > 0))
    throw InvalidInput("sensor.reproject: intrinsics [fx, fy, cx, cy] must have fx, fy > 0, got fx = " +
                       std::to_string(K_[0]) + ", fy = " + std::to_string(K_[1]));
  p_.intrinsics = Intrinsics{K_[0], K_[1], K_[2], K_[3], width_, height_};
}

void ReprojectNode::process(Context& c) {
  VirtualView v = view_from_virtual_camera(*c.get<RgbdFrame>("frame"), *c.get<HeadPoses>("truth"), p_);
  c.emit("frame", std::move(v.frame));
  c.emit("truth", std::move(v.truth));
}

}  // namespace perspecta::sensors
