#include "perspecta/sinks/ros2_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_writer.hpp"
#include "perspecta/sinks/recording_frames.hpp"

namespace perspecta::sinks::ros2 {
namespace {

using cdr::CdrWriter;

// std_msgs/msg/Header: builtin_interfaces/msg/Time stamp (int32 sec, uint32 nanosec), frame_id.
void header(CdrWriter& w, double stamp, const std::string& frame_id) {
  const StampParts t = split_stamp(stamp);
  w.i32(static_cast<std::int32_t>(t.sec));
  w.u32(t.nsec);
  w.string(frame_id);
}

// sensor_msgs/msg/Image up to its data: header, height, width, encoding, is_bigendian, step.
void image_fields(CdrWriter& w, double stamp, const std::string& frame_id, int width, int height,
                  const char* encoding, std::size_t step) {
  header(w, stamp, frame_id);
  w.u32(static_cast<std::uint32_t>(height));
  w.u32(static_cast<std::uint32_t>(width));
  w.string(encoding);
  w.u8(0);  // little-endian
  w.u32(static_cast<std::uint32_t>(step));
}

// geometry_msgs/msg/PointField: name, offset, datatype, count.
void point_field(CdrWriter& w, const char* name, std::uint32_t offset) {
  constexpr std::uint8_t kFloat32 = 7;
  w.string(name);
  w.u32(offset);
  w.u8(kFloat32);
  w.u32(1);
}

}  // namespace

std::string definition(const std::string& type) { return cdr::builtin_definition_text(type); }

std::string offered_qos_profiles() {
  // rmw_qos_profile_default; history 1 = KEEP_LAST, reliability 1 = RELIABLE, durability 2 =
  // VOLATILE, liveliness 1 = AUTOMATIC; durations 0 = the default (infinite), as rosbag2 writes them.
  return "- history: 1\n"
         "  depth: 10\n"
         "  reliability: 1\n"
         "  durability: 2\n"
         "  deadline:\n"
         "    sec: 0\n"
         "    nsec: 0\n"
         "  lifespan:\n"
         "    sec: 0\n"
         "    nsec: 0\n"
         "  liveliness: 1\n"
         "  liveliness_lease_duration:\n"
         "    sec: 0\n"
         "    nsec: 0\n"
         "  avoid_ros_namespace_conventions: false";
}

void image(CdrWriter& w, const ColorImage& bgr, double stamp, const std::string& frame_id) {
  const std::size_t step = std::size_t(bgr.width) * 3;
  w.reset();
  w.reserve(bgr.data.size() + 128);
  image_fields(w, stamp, frame_id, bgr.width, bgr.height, "rgb8", step);
  w.sequence_size(bgr.data.size());
  std::uint8_t* out = w.grow(bgr.data.size());
  const std::uint8_t* in = bgr.data.data();
  for (std::size_t i = 0; i + 2 < bgr.data.size(); i += 3) {
    out[i] = in[i + 2];
    out[i + 1] = in[i + 1];
    out[i + 2] = in[i];
  }
}

DepthEncoding depth_encoding(const std::string& name) {
  if (name == "32FC1") return DepthEncoding::Float32;
  if (name == "16UC1") return DepthEncoding::Uint16;
  throw std::invalid_argument("depth encoding '" + name + "' (expected 32FC1 or 16UC1)");
}

void depth_image(CdrWriter& w, const DepthImage& depth, double stamp, const std::string& frame_id,
                 DepthEncoding encoding) {
  const bool f32 = encoding == DepthEncoding::Float32;
  const std::size_t bytes = depth.data.size() * (f32 ? 4 : 2);
  w.reset();
  w.reserve(bytes + 128);
  image_fields(w, stamp, frame_id, depth.width, depth.height, f32 ? "32FC1" : "16UC1",
               std::size_t(depth.width) * (f32 ? 4 : 2));
  if (f32) {
    w.byte_sequence(depth.data.data(), bytes);
  } else {
    w.sequence_size(bytes);
    std::uint8_t* out = w.grow(bytes);
    for (std::size_t i = 0; i < depth.data.size(); ++i) {
      const double mm = std::round(double(depth.data[i]) * 1000.0);
      const std::uint16_t v = mm > 0 && mm <= 65535 ? static_cast<std::uint16_t>(mm) : 0;
      std::memcpy(out + 2 * i, &v, 2);
    }
  }
}

void camera_info(CdrWriter& w, const Intrinsics& in, double stamp, const std::string& frame_id) {
  w.reset();
  header(w, stamp, frame_id);
  w.u32(static_cast<std::uint32_t>(in.height));
  w.u32(static_cast<std::uint32_t>(in.width));
  w.string("plumb_bob");
  w.sequence_size(5);  // d: k1, k2, t1, t2, k3
  for (int k = 0; k < 5; ++k) w.f64(0.0);
  for (double v : {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0}) w.f64(v);                 // k
  for (double v : {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) w.f64(v);                         // r
  for (double v : {in.fx, 0.0, in.cx, 0.0, 0.0, in.fy, in.cy, 0.0, 0.0, 0.0, 1.0, 0.0}) w.f64(v);  // p
  w.u32(0);  // binning_x
  w.u32(0);  // binning_y
  for (int k = 0; k < 4; ++k) w.u32(0);  // roi: x_offset, y_offset, height, width
  w.boolean(false);                      // roi.do_rectify
}

void point_cloud2(CdrWriter& w, const PointCloud& cloud, double stamp, int stride_points) {
  const bool colours = cloud.has_colors();
  const std::uint32_t stride = colours ? 16 : 12;
  const std::size_t step = std::size_t(std::max(stride_points, 1));
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); i += step) n += cloud.points[i].allFinite();  // organised clouds: NaN
  w.reset();
  w.reserve(n * stride + 256);
  header(w, stamp, cloud.frame);
  w.u32(1);                               // height: unorganised
  w.u32(static_cast<std::uint32_t>(n));  // width
  w.sequence_size(colours ? 4 : 3);
  point_field(w, "x", 0);
  point_field(w, "y", 4);
  point_field(w, "z", 8);
  if (colours) point_field(w, "rgb", 12);
  w.boolean(false);  // is_bigendian
  w.u32(stride);     // point_step
  w.u32(static_cast<std::uint32_t>(n * stride));  // row_step
  w.sequence_size(n * stride);
  std::uint8_t* out = w.grow(n * stride);
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;
    std::memcpy(out, p.data(), 12);
    if (colours) {
      const auto& c = cloud.colors[i];  // BGR -> 0x00RRGGBB, little-endian: b, g, r, 0
      const std::uint8_t rgb[4] = {c[0], c[1], c[2], 0};
      std::memcpy(out + 12, rgb, 4);
    }
    out += stride;
  }
  w.boolean(true);  // is_dense: only finite points were written
}

void tf_message(CdrWriter& w, const RgbdFrame* frame, const HeadPoses* heads, double stamp) {
  const auto transforms = recorded_transforms(frame, heads);
  w.reset();
  w.sequence_size(transforms.size());
  for (const auto& t : transforms) {
    header(w, stamp, t.parent);
    w.string(t.child);
    const Eigen::Vector3d& p = t.T_parent_child.translation();
    const Eigen::Quaterniond q(t.T_parent_child.linear());
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) w.f64(v);
  }
}

}  // namespace perspecta::sinks::ros2
