// Role: sensor driver. A source (roles/source.hpp) of RGB-D frames: emits one frame per tick
// and its point cloud, and ends the stream (for good, as every source) when grab() has no
// frame. Its conformance suite: perspecta/testing/conformance/sensor_driver.hpp.
#pragma once

#include <cstdint>
#include <memory>

#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/roles/source.hpp"

namespace perspecta {

class SensorDriver : public Source {
 public:
  static constexpr const char* kRole = "sensor";

  void setup(Spec& s) final {
    s.output<RgbdFrame>("frame", "RGB-D frame (depth in metres, BGR colour, intrinsics, T_R_K)");
    s.output<PointCloud>("cloud", "the frame's valid depth back-projected into the camera body frame K");
    s.param(cloud_stride_, "cloud_stride", "pixel stride of the emitted cloud (1 = every pixel)", 1).range(1, 16);
    configure(s);
  }

 protected:
  // Declares the driver's own parameters and extra outputs (e.g. ground truth).
  virtual void configure(Spec&) {}
  // Returns the next frame, or null at the end of the stream. May emit extra outputs.
  virtual std::shared_ptr<const RgbdFrame> grab(Context& c) = 0;

 private:
  bool produce(Context& c, std::int64_t) final {
    std::shared_ptr<const RgbdFrame> f = grab(c);
    if (!f) return false;
    c.emit("frame", f);
    c.emit("cloud", cloud_from_frame(*f, cloud_stride_));
    return true;
  }

  int cloud_stride_ = 1;
};

}  // namespace perspecta
