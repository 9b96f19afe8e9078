// Role: sensor driver. A source (roles/source.hpp) of RGB-D frames: emits one frame per tick
// and its point cloud, and ends the stream (for good, as every source) when grab() has no
// frame. What drivers share is here too: the camera mount on the robot root (mount_*
// parameters -> T_R_K) and the frame count (max_frames, sequence; every frame numbered 0, 1, ...
// with the sequence). Its conformance suite: perspecta/testing/conformance/sensor_driver.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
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

  // Declares mount_height_m, mount_tilt_deg and mount_forward_m: the camera body K on the robot root R.
  void declare_mount(Spec& s) {
    s.param(mount_height_m_, "mount_height_m", "height of the camera body K above the robot root R (m)", 0.0)
        .range(-100, 100);
    s.param(mount_tilt_deg_, "mount_tilt_deg", "downward pitch of K relative to R (degrees)", 0.0).range(-90, 90);
    s.param(mount_forward_m_, "mount_forward_m", "forward offset of K from R (m)", 0.0).range(-100, 100);
  }
  // T_R_K of the mount (geometry.hpp camera_mount, from the mount_* parameters).
  Eigen::Isometry3d mount_T_R_K() const {
    return camera_mount(mount_height_m_, deg2rad(mount_tilt_deg_), mount_forward_m_);
  }

  // Declares max_frames (documented by `max_frames_doc`) and sequence.
  void declare_frame_count(Spec& s, std::string max_frames_doc = "number of frames played (0 = all)") {
    s.param(max_frames_, "max_frames", std::move(max_frames_doc), 0).range(0, 1e9);
    s.param(sequence_, "sequence", "sequence number written into every frame", 0).range(0, 1e6);
  }
  // max_frames frames were emitted (never, for max_frames 0). Counted since the stream (re)started.
  bool frame_count_reached() const { return max_frames_ > 0 && items() >= max_frames_; }
  // Numbers the frame grab() returns: index = the frames emitted before it (0, 1, ...), sequence.
  void number_frame(RgbdFrame& f) const {
    f.index = items();
    f.sequence = sequence_;
  }

 private:
  bool produce(Context& c, std::int64_t) final {
    std::shared_ptr<const RgbdFrame> f = grab(c);
    if (!f) return false;
    c.emit("frame", f);
    c.emit("cloud", cloud_from_frame(*f, cloud_stride_));
    return true;
  }

  int cloud_stride_ = 1;
  double mount_height_m_ = 0, mount_tilt_deg_ = 0, mount_forward_m_ = 0;
  int max_frames_ = 0, sequence_ = 0;
};

}  // namespace perspecta
