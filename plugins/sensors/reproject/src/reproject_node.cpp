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
  VirtualCameraParams& o = p_;
  const VirtualCameraParams d;   // the defaults, declared once in VirtualCameraParams
  s.param(o.distance_m, "distance_m", "horizontal distance of the head ahead of the virtual robot root (m)",
          d.distance_m)
      .range(0.3, 10.0);
  s.param(o.height_m, "height_m", "virtual camera above the robot root (m; paper A: 0.575)", d.height_m)
      .range(-3.0, 3.0);
  s.param(o.pitch_deg, "pitch_deg", "virtual camera pitched down (degrees; paper A: 26)", d.pitch_deg)
      .range(-89.0, 89.0);
  s.param(o.intrinsics, "intrinsics", "[fx, fy, cx, cy] of the virtual depth image (pixels)", d.intrinsics)
      .range(-10000.0, 10000.0);
  s.param(o.intrinsics.width, "width", "virtual image width (pixels)", d.intrinsics.width).range(1, 8192);
  s.param(o.intrinsics.height, "height", "virtual image height (pixels)", d.intrinsics.height).range(1, 8192);
}

void ReprojectNode::process(Context& c) {
  VirtualView v = view_from_virtual_camera(*c.get<RgbdFrame>("frame"), *c.get<HeadPoses>("truth"), p_);
  c.emit("frame", std::move(v.frame));
  c.emit("truth", std::move(v.truth));
}

}  // namespace perspecta::sensors
