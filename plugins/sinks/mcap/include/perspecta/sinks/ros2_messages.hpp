// perspecta messages as ROS 2 messages in CDR (the `cdr` message encoding of rosbag2's MCAP
// files, profile `ros2`): sensor_msgs/msg/Image, CameraInfo, PointCloud2 and
// tf2_msgs/msg/TFMessage, serialised by perspecta_cdr's CdrWriter. Plain functions, so that a
// live view (sink.foxglove) can publish the same bytes as sink.mcap records.
//
// Frames as in recording_frames.hpp: images and calibration in "K_optical", the cloud in its
// own frame ("K" for a camera's cloud), the TF tree R <- K <- K_optical, W <- R, K <- H<id>.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/cdr/cdr_writer.hpp"
#include "perspecta/messages.hpp"

namespace perspecta::sinks::ros2 {

inline constexpr const char* kImage = "sensor_msgs/msg/Image";
inline constexpr const char* kCameraInfo = "sensor_msgs/msg/CameraInfo";
inline constexpr const char* kPointCloud2 = "sensor_msgs/msg/PointCloud2";
inline constexpr const char* kTfMessage = "tf2_msgs/msg/TFMessage";

// The schema text of a type above (encoding `ros2msg`), laid out as rosbag2 writes it: the
// type's fields, then each type it names after a line of 80 '=' and "MSG: pkg/Name".
std::string definition(const std::string& type);

// A channel's `offered_qos_profiles` metadata, as rosbag2 records it (a YAML list of the
// publishers' QoS, rmw's enum values): one publisher with ROS 2's default profile (keep last
// 10, reliable, volatile, automatic liveliness, no deadline or lifespan), which is what
// `ros2 bag play` then offers.
std::string offered_qos_profiles();

// Each encoder starts `out` anew (out.reset(): its capacity is kept) and writes one message;
// out.bytes() is then the serialised message, header included.

// Colour as rgb8 (the BGR pixels reordered), step = 3 * width.
void image(cdr::CdrWriter& out, const ColorImage& bgr, double stamp, const std::string& frame_id);

enum class DepthEncoding {
  Float32,  // 32FC1: metres, the values as they are (invalid = 0)
  Uint16,   // 16UC1: millimetres rounded (ROS's depth convention); 0 and depths past 65.535 m -> 0 (invalid)
};
// Throws std::invalid_argument for a name other than "32FC1" / "16UC1".
DepthEncoding depth_encoding(const std::string& name);
void depth_image(cdr::CdrWriter& out, const DepthImage& depth, double stamp, const std::string& frame_id,
                 DepthEncoding encoding);

// plumb_bob with zero distortion, k and p from fx, fy, cx, cy, r the identity.
void camera_info(cdr::CdrWriter& out, const Intrinsics& in, double stamp, const std::string& frame_id);

// The cloud's finite points (unorganised, is_dense): x, y, z float32 and, with colours, "rgb"
// as PCL packs it (a float32 holding 0x00RRGGBB), point_step 16 (12 without colours); of
// every `stride`-th point (1 = all).
void point_cloud2(cdr::CdrWriter& out, const PointCloud& cloud, double stamp, int stride = 1);

// recorded_transforms(frame, heads), each stamped with `stamp`.
void tf_message(cdr::CdrWriter& out, const RgbdFrame* frame, const HeadPoses* heads, double stamp);

}  // namespace perspecta::sinks::ros2
