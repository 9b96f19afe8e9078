// perspecta.PointCloud <-> sensor_msgs/msg/PointCloud2 (x, y, z float32 and, with colours,
// ROS's packed rgb float32), plus FrameInfo for the index and T_R_K.
#include <cmath>
#include <cstring>
#include <limits>

#include "perspecta/dds/borrow.hpp"
#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/received_text.hpp"
#include "perspecta/dds/ros_time.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

namespace {

constexpr std::uint8_t kFloat32 = 7;   // sensor_msgs/msg/PointField FLOAT32

std::string ros_frame(const std::string& f) {
  if (f == "K") return "camera_link";
  if (f == "R") return "base_link";
  if (f == "W") return "world";
  return f;
}
std::string perspecta_frame(const std::string& f) {
  if (f == "camera_link") return "K";
  if (f == "base_link") return "R";
  if (f == "world") return "W";
  return f;
}

class PointCloudCodec final : public Codec {
 public:
  std::string_view perspecta_type() const override { return PointCloud::kType; }
  const std::vector<Part>& parts() const override {
    static const std::vector<Part> p = {
        {"", "sensor_msgs/msg/PointCloud2", &sensor_msgs_msg_dds__PointCloud2__desc, true},
        {"/frame_info", "perspecta_msgs/msg/FrameInfo", &perspecta_msgs_msg_dds__FrameInfo__desc, false}};
    return p;
  }

  void encode(const Message& m, const EncodeOptions&,
              const std::function<void(std::size_t, const void*)>& write) const override {
    const auto& c = static_cast<const PointCloud&>(m);
    Arena arena;
    const std::string frame = ros_frame(c.frame);
    sensor_msgs_msg_dds__PointCloud2_ pc{};
    pc.header.frame_id = borrow(frame);
    pc.height = std::uint32_t(c.height);
    pc.width = std::uint32_t(c.height > 0 ? c.size() / std::size_t(c.height) : c.size());
    const bool colors = c.has_colors();
    static sensor_msgs_msg_dds__PointField_ fields[4] = {{const_cast<char*>("x"), 0, kFloat32, 1},
                                                         {const_cast<char*>("y"), 4, kFloat32, 1},
                                                         {const_cast<char*>("z"), 8, kFloat32, 1},
                                                         {const_cast<char*>("rgb"), 12, kFloat32, 1}};
    borrow(pc.fields, fields, colors ? 4 : 3);
    pc.is_bigendian = false;
    pc.point_step = colors ? 16 : 12;
    pc.row_step = pc.point_step * pc.width;
    const std::size_t bytes = c.size() * pc.point_step;
    if (!colors) {
      // Eigen::Vector3f is three packed floats: the points are the payload as they are.
      static_assert(sizeof(Eigen::Vector3f) == 12, "packed Vector3f");
      borrow(pc.data, reinterpret_cast<const std::uint8_t*>(c.points.data()), bytes);
    } else {
      std::uint8_t* p = arena.array<std::uint8_t>(bytes);
      for (std::size_t i = 0; i < c.size(); ++i) {
        std::memcpy(p + 16 * i, c.points[i].data(), 12);
        const auto& bgr = c.colors[i];
        const std::uint32_t rgb = (std::uint32_t(bgr[2]) << 16) | (std::uint32_t(bgr[1]) << 8) | bgr[0];
        std::memcpy(p + 16 * i + 12, &rgb, 4);
      }
      borrow(pc.data, p, bytes);
    }
    bool dense = true;
    for (const auto& q : c.points)
      if (!q.allFinite()) {
        dense = false;
        break;
      }
    pc.is_dense = dense;
    perspecta_msgs_msg_dds__FrameInfo_ fi{};
    fi.header = pc.header;
    fi.index = c.index;
    fi.source = borrow(c.frame);
    put_pose(fi.t_r_k, c.T_R_K);
    put_pose(fi.t_w_r, Eigen::Isometry3d::Identity());
    write(0, &pc);
    write(1, &fi);
  }

  MessagePtr decode(const std::vector<const void*>& s, const std::string& topic) const override {
    const auto& pc = *static_cast<const sensor_msgs_msg_dds__PointCloud2_*>(s[0]);
    auto bad = [&](const std::string& why) {
      return InvalidInput("topic '" + topic + "': malformed sensor_msgs/msg/PointCloud2: " + why);
    };
    int ox = -1, oy = -1, oz = -1, orgb = -1;
    for (std::uint32_t i = 0; i < pc.fields._length; ++i) {
      const auto& f = pc.fields._buffer[i];
      const std::string name = received_text(f.name);
      int* o = name == "x" ? &ox : name == "y" ? &oy : name == "z" ? &oz : (name == "rgb" || name == "rgba") ? &orgb : nullptr;
      if (!o) continue;
      if (f.datatype != kFloat32 && !(o == &orgb && (f.datatype == 6 || f.datatype == 5)))
        throw bad("field '" + name + "' has datatype " + std::to_string(f.datatype) + ", expected FLOAT32 (7)");
      if (std::uint64_t(f.offset) + 4 > pc.point_step) throw bad("field '" + name + "' lies outside point_step");
      *o = int(f.offset);
    }
    if (ox < 0 || oy < 0 || oz < 0) throw bad("fields x, y and z are required");
    if (pc.is_bigendian) throw bad("big-endian clouds are not supported");
    const std::uint64_t n = std::uint64_t(pc.width) * pc.height;
    if (pc.row_step < std::uint64_t(pc.point_step) * pc.width || std::uint64_t(pc.data._length) != std::uint64_t(pc.row_step) * pc.height)
      throw bad("data has " + std::to_string(pc.data._length) + " bytes, expected row_step * height = " +
                std::to_string(std::uint64_t(pc.row_step) * pc.height));
    auto c = std::make_shared<PointCloud>();
    c->frame = perspecta_frame(received_text(pc.header.frame_id));
    c->height = int(pc.height);
    c->width = int(pc.width);
    c->points.resize(n);
    if (orgb >= 0) c->colors.resize(n);
    for (std::uint32_t v = 0; v < pc.height; ++v)
      for (std::uint32_t u = 0; u < pc.width; ++u) {
        const std::uint8_t* p = pc.data._buffer + std::size_t(v) * pc.row_step + std::size_t(u) * pc.point_step;
        const std::size_t i = std::size_t(v) * pc.width + u;
        std::memcpy(&c->points[i].x(), p + ox, 4);
        std::memcpy(&c->points[i].y(), p + oy, 4);
        std::memcpy(&c->points[i].z(), p + oz, 4);
        if (orgb >= 0) {
          std::uint32_t rgb;
          std::memcpy(&rgb, p + orgb, 4);
          c->colors[i] = {std::uint8_t(rgb & 0xff), std::uint8_t((rgb >> 8) & 0xff), std::uint8_t((rgb >> 16) & 0xff)};
        }
      }
    if (s[1]) {
      const auto& fi = *static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(s[1]);
      c->index = fi.index;
      c->T_R_K = get_pose(fi.t_r_k);
      if (fi.source && *fi.source) c->frame = received_text(fi.source);
    }
    return c;
  }

  std::int64_t stamp_ns(std::size_t part, const void* sample) const override {
    if (part == 0) return nanoseconds_of(static_cast<const sensor_msgs_msg_dds__PointCloud2_*>(sample)->header.stamp);
    return nanoseconds_of(static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(sample)->header.stamp);
  }
  std::int64_t index_of(const Message& m) const override { return static_cast<const PointCloud&>(m).index; }
};

}  // namespace

const Codec& point_cloud_codec() {
  static const PointCloudCodec c;
  return c;
}

}  // namespace perspecta::dds
