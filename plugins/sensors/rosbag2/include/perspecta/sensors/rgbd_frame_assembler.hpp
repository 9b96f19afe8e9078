// Assembles decoded ROS 2 messages (Image, CameraInfo, TFMessage) into time-matched RGB-D
// frames with T_R_K and T_W_R from TF.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "perspecta/cdr/value.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/sensors/transform_buffer.hpp"

namespace perspecta::sensors {

struct AssemblerOptions {
  // The defaults are sensor.rosbag2's (its parameters bind into these members).
  std::string rgb_topic = "/camera/color/image_raw";   // empty: depth-only frames
  std::string depth_topic = "/camera/depth/image_raw";
  std::string camera_info_topic = "/camera/depth/camera_info";
  std::string tf_topic = "/tf", tf_static_topic = "/tf_static";
  std::string robot_frame = "base_link";  // R
  std::string camera_frame;               // empty: the depth image's header.frame_id
  bool camera_frame_is_optical = true;    // ROS image frames are optical (x right, y down, z forward)
  std::string world_frame;                // W; empty: no world pose
  double max_difference_s = 0.02;         // largest colour / depth stamp difference paired
  double depth_scale_m = 0.001;           // metres per 16UC1 unit
  std::size_t max_pending = 30;           // unmatched images kept per stream
};

class RgbdFrameAssembler {
 public:
  RgbdFrameAssembler(AssemblerOptions options, std::string source);
  // Feeds one decoded message; returns the frame it completes, if any. Throws InvalidInput
  // naming the topic for an unsupported image or a missing TF path.
  std::shared_ptr<RgbdFrame> feed(const std::string& topic, const cdr::Value& message);

  std::size_t dropped_unmatched() const { return dropped_unmatched_; }
  std::size_t dropped_before_camera_info() const { return dropped_before_info_; }
  bool has_camera_info() const { return intrinsics_.has_value(); }

 private:
  struct Pending {
    double stamp;
    std::string frame_id;
    ColorImage rgb;
    DepthImage depth;
  };
  std::shared_ptr<RgbdFrame> try_match();
  std::shared_ptr<RgbdFrame> make_frame(Pending depth, ColorImage rgb);

  AssemblerOptions options_;
  std::string source_;
  TransformBuffer tf_;
  std::optional<Intrinsics> intrinsics_;
  std::deque<Pending> rgb_, depth_;
  std::size_t dropped_unmatched_ = 0, dropped_before_info_ = 0;
};

}  // namespace perspecta::sensors
