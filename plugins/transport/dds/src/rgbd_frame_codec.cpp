// perspecta.RgbdFrame <-> sensor_msgs Image (colour) + Image (depth) + CameraInfo +
// tf2_msgs TFMessage (T_W_R, T_R_K) + perspecta_msgs FrameInfo (what ROS has no field for).
#include <cmath>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/image_encoding.hpp"
#include "perspecta/dds/received_text.hpp"
#include "perspecta/dds/ros_time.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

namespace {

// ROS 2 frame names of perspecta's frames W, R, K and K's optical frame (DESIGN.md §5).
constexpr const char* kWorld = "world";
constexpr const char* kRobot = "base_link";
constexpr const char* kCamera = "camera_link";
constexpr const char* kOptical = "camera_optical_frame";

void set_transform(geometry_msgs_msg_dds__TransformStamped_& t, double stamp, const char* parent, const char* child,
                   const Eigen::Isometry3d& T) {
  set_time(t.header.stamp, stamp);
  t.header.frame_id = const_cast<char*>(parent);
  t.child_frame_id = const_cast<char*>(child);
  t.transform.translation = {T.translation().x(), T.translation().y(), T.translation().z()};
  const Eigen::Quaterniond q(T.linear());
  t.transform.rotation = {q.x(), q.y(), q.z(), q.w()};
}

Eigen::Isometry3d transform_of(const geometry_msgs_msg_dds__Transform_& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const auto& r = t.rotation;
  T.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return T;
}

class RgbdFrameCodec final : public Codec {
 public:
  std::string_view perspecta_type() const override { return RgbdFrame::kType; }
  const std::vector<Part>& parts() const override {
    static const std::vector<Part> p = {
        {"/color/image_raw", "sensor_msgs/msg/Image", &sensor_msgs_msg_dds__Image__desc, true},
        {"/depth/image_raw", "sensor_msgs/msg/Image", &sensor_msgs_msg_dds__Image__desc, true},
        {"/camera_info", "sensor_msgs/msg/CameraInfo", &sensor_msgs_msg_dds__CameraInfo__desc, true},
        {"/tf", "tf2_msgs/msg/TFMessage", &tf2_msgs_msg_dds__TFMessage__desc, false},
        {"/frame_info", "perspecta_msgs/msg/FrameInfo", &perspecta_msgs_msg_dds__FrameInfo__desc, false}};
    return p;
  }

  void encode(const Message& m, const EncodeOptions& o,
              const std::function<void(std::size_t, const void*)>& write) const override {
    const auto& f = static_cast<const RgbdFrame&>(m);
    Arena arena;
    sensor_msgs_msg_dds__Image_ color{}, depth{};
    set_time(color.header.stamp, f.stamp);
    color.header.frame_id = const_cast<char*>(kOptical);
    depth.header = color.header;
    fill_color(color, f.rgb, o.color_encoding, arena);
    fill_depth(depth, f.depth, o.depth_encoding, arena);

    sensor_msgs_msg_dds__CameraInfo_ info{};
    info.header = color.header;
    const Intrinsics& k = f.intrinsics;
    info.width = std::uint32_t(k.width);
    info.height = std::uint32_t(k.height);
    info.distortion_model = const_cast<char*>("plumb_bob");
    static const double kNoDistortion[5] = {0, 0, 0, 0, 0};
    borrow(info.d, kNoDistortion, 5);
    const double K[9] = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
    const double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double P[12] = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
    std::copy(K, K + 9, info.k);
    std::copy(R, R + 9, info.r);
    std::copy(P, P + 12, info.p);

    geometry_msgs_msg_dds__TransformStamped_ tfs[3]{};
    std::size_t n = 0;
    if (f.has_world_pose) set_transform(tfs[n++], f.stamp, kWorld, kRobot, f.T_W_R);
    set_transform(tfs[n++], f.stamp, kRobot, kCamera, f.T_R_K);
    Eigen::Isometry3d T_K_optical = Eigen::Isometry3d::Identity();
    T_K_optical.linear() = R_body_optical();
    set_transform(tfs[n++], f.stamp, kCamera, kOptical, T_K_optical);
    tf2_msgs_msg_dds__TFMessage_ tf{};
    borrow(tf.transforms, tfs, n);

    perspecta_msgs_msg_dds__FrameInfo_ fi{};
    fi.header = color.header;
    fi.index = f.index;
    fi.recording = f.sequence;
    fi.stamp = f.stamp;
    fi.source = borrow(f.source);
    fi.has_world_pose = f.has_world_pose;
    put_pose(fi.t_r_k, f.T_R_K);
    put_pose(fi.t_w_r, f.T_W_R);

    write(0, &color);
    write(1, &depth);
    write(2, &info);
    write(3, &tf);
    write(4, &fi);
  }

  MessagePtr decode(const std::vector<const void*>& s, const std::string& topic) const override {
    return decode_with(s, topic, nullptr, nullptr);
  }
  MessagePtr decode_owned(const std::vector<OwnedSample*>& s, const std::string& topic) const override {
    std::vector<const void*> raw(s.size(), nullptr);
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k]) raw[k] = s[k]->get();
    return decode_with(raw, topic, s[0] ? &s[0]->pixels() : nullptr, s[1] ? &s[1]->pixels() : nullptr);
  }
  void prime(std::size_t part, OwnedSample& s, PixelSize last) const override {
    auto& img = *static_cast<sensor_msgs_msg_dds__Image_*>(s.get());
    if (part == 0) prime_color(img, s.pixels(), last);
    if (part == 1) prime_depth(img, s.pixels(), last);
  }
  bool unprime_if_cut_short(std::size_t part, OwnedSample& s) const override {
    return part < 2 && dds::unprime_if_cut_short(*static_cast<sensor_msgs_msg_dds__Image_*>(s.get()), s.pixels());
  }
  void reclaim(Message& m, std::vector<PixelBuffer>& into) const override {
    auto& f = static_cast<RgbdFrame&>(m);
    into[0].bytes = std::move(f.rgb.data);
    into[1].floats = std::move(f.depth.data);
  }
  PixelSize pixel_size(std::size_t part, const void* sample) const override {
    if (part > 1) return {};
    return dds::pixel_size(*static_cast<const sensor_msgs_msg_dds__Image_*>(sample));
  }
  MessagePtr decode_with(const std::vector<const void*>& s, const std::string& topic, PixelBuffer* color_pixels,
                         PixelBuffer* depth_pixels) const {
    const auto& color = *static_cast<const sensor_msgs_msg_dds__Image_*>(s[0]);
    const auto& depth = *static_cast<const sensor_msgs_msg_dds__Image_*>(s[1]);
    const auto& info = *static_cast<const sensor_msgs_msg_dds__CameraInfo_*>(s[2]);
    auto f = std::make_shared<RgbdFrame>();
    f->rgb = read_color(color, topic + "/color/image_raw", color_pixels);
    f->depth = read_depth(depth, topic + "/depth/image_raw", depth_pixels);
    f->stamp = seconds_of(color.header.stamp);
    const std::string info_topic = topic + "/camera_info";
    if (!(info.k[0] > 0) || !(info.k[4] > 0) || !std::isfinite(info.k[2]) || !std::isfinite(info.k[5]))
      throw InvalidInput("topic '" + info_topic + "': malformed sensor_msgs/msg/CameraInfo: focal lengths k[0] = " +
                         std::to_string(info.k[0]) + ", k[4] = " + std::to_string(info.k[4]) + " must be positive");
    f->intrinsics = Intrinsics{info.k[0], info.k[4], info.k[2], info.k[5], int(info.width), int(info.height)};
    if (!f->depth.empty() && (f->depth.width != f->intrinsics.width || f->depth.height != f->intrinsics.height))
      throw InvalidInput("topic '" + info_topic + "': camera info is " + std::to_string(info.width) + "x" +
                         std::to_string(info.height) + " but the depth image is " + std::to_string(f->depth.width) +
                         "x" + std::to_string(f->depth.height));
    if (s[3]) {
      const auto& tf = *static_cast<const tf2_msgs_msg_dds__TFMessage_*>(s[3]);
      for (std::uint32_t i = 0; i < tf.transforms._length; ++i) {
        const auto& t = tf.transforms._buffer[i];
        const std::string parent = received_text(t.header.frame_id);
        const std::string child = received_text(t.child_frame_id);
        if (parent == kRobot && child == kCamera) f->T_R_K = transform_of(t.transform);
        if (parent == kWorld && child == kRobot) {
          f->T_W_R = transform_of(t.transform);
          f->has_world_pose = true;
        }
      }
    }
    if (s[4]) {
      // perspecta's peer: the exact values (a quaternion round trip is not bit-exact).
      const auto& fi = *static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(s[4]);
      f->index = fi.index;
      f->sequence = fi.recording;
      f->stamp = fi.stamp;
      f->source = received_text(fi.source);
      f->has_world_pose = fi.has_world_pose;
      f->T_R_K = get_pose(fi.t_r_k);
      f->T_W_R = get_pose(fi.t_w_r);
    } else {
      f->source = "dds:" + topic;
    }
    return f;
  }

  std::int64_t stamp_ns(std::size_t part, const void* sample) const override {
    switch (part) {
      case 0:
      case 1: return nanoseconds_of(static_cast<const sensor_msgs_msg_dds__Image_*>(sample)->header.stamp);
      case 2: return nanoseconds_of(static_cast<const sensor_msgs_msg_dds__CameraInfo_*>(sample)->header.stamp);
      case 4: return nanoseconds_of(static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(sample)->header.stamp);
      default: {
        const auto* tf = static_cast<const tf2_msgs_msg_dds__TFMessage_*>(sample);
        return tf->transforms._length ? nanoseconds_of(tf->transforms._buffer[0].header.stamp) : 0;
      }
    }
  }

  std::int64_t index_of(const Message& m) const override { return static_cast<const RgbdFrame&>(m).index; }
};

}  // namespace

const Codec& rgbd_frame_codec() {
  static const RgbdFrameCodec c;
  return c;
}

}  // namespace perspecta::dds
