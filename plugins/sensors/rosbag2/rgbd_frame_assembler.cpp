#include "perspecta/sensors/rgbd_frame_assembler.hpp"

#include <cmath>

#include "perspecta/errors.hpp"
#include "perspecta/sensors/ros_image.hpp"

namespace perspecta::sensors {

RgbdFrameAssembler::RgbdFrameAssembler(AssemblerOptions options, std::string source)
    : options_(std::move(options)), source_(std::move(source)) {}

std::shared_ptr<RgbdFrame> RgbdFrameAssembler::feed(const std::string& topic, const cdr::Value& m) {
  const std::string what = source_ + " topic '" + topic + "'";
  if (topic == options_.tf_topic || topic == options_.tf_static_topic) {
    tf_.add_tf_message(m);
    return nullptr;
  }
  if (topic == options_.camera_info_topic) {
    intrinsics_ = intrinsics_from_ros(m, what);
    return nullptr;
  }
  if (topic == options_.depth_topic) {
    if (!intrinsics_) {
      ++dropped_before_info_;
      return nullptr;
    }
    depth_.push_back({stamp_of(m), m["header"]["frame_id"].text(), {}, depth_from_ros(m, options_.depth_scale_m, what)});
    if (depth_.size() > options_.max_pending) {
      depth_.pop_front();
      ++dropped_unmatched_;
    }
  } else if (!options_.rgb_topic.empty() && topic == options_.rgb_topic) {
    rgb_.push_back({stamp_of(m), m["header"]["frame_id"].text(), color_from_ros(m, what), {}});
    if (rgb_.size() > options_.max_pending) {
      rgb_.pop_front();
      ++dropped_unmatched_;
    }
  } else {
    return nullptr;
  }
  return try_match();
}

std::shared_ptr<RgbdFrame> RgbdFrameAssembler::try_match() {
  if (options_.rgb_topic.empty()) {
    if (depth_.empty()) return nullptr;
    Pending d = std::move(depth_.front());
    depth_.pop_front();
    return make_frame(std::move(d), {});
  }
  // Both streams arrive in time order: pair the two oldest when close enough, else drop the older.
  while (!rgb_.empty() && !depth_.empty()) {
    const double dt = rgb_.front().stamp - depth_.front().stamp;
    if (std::abs(dt) <= options_.max_difference_s) {
      Pending d = std::move(depth_.front());
      ColorImage rgb = std::move(rgb_.front().rgb);
      depth_.pop_front();
      rgb_.pop_front();
      return make_frame(std::move(d), std::move(rgb));
    }
    (dt < 0 ? rgb_ : depth_).pop_front();
    ++dropped_unmatched_;
  }
  return nullptr;
}

std::shared_ptr<RgbdFrame> RgbdFrameAssembler::make_frame(Pending d, ColorImage rgb) {
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = d.stamp;
  f->depth = std::move(d.depth);
  f->rgb = std::move(rgb);
  f->intrinsics = *intrinsics_;
  f->source = source_;
  if (!f->rgb.empty() && (f->rgb.width != f->depth.width || f->rgb.height != f->depth.height)) {
    throw InvalidInput(source_ + ": colour on '" + options_.rgb_topic + "' is " + std::to_string(f->rgb.width) + "x" +
                       std::to_string(f->rgb.height) + ", depth on '" + options_.depth_topic + "' is " +
                       std::to_string(f->depth.width) + "x" + std::to_string(f->depth.height) +
                       " (expected colour registered to depth)");
  }
  const std::string camera = options_.camera_frame.empty() ? d.frame_id : options_.camera_frame;
  const auto T_R_C = tf_.lookup(options_.robot_frame, camera);
  if (!T_R_C) {
    throw InvalidInput(source_ + ": no TF path from camera frame '" + camera + "' to robot frame '" +
                       options_.robot_frame + "' at " + std::to_string(d.stamp) + " s (topics '" + options_.tf_topic +
                       "', '" + options_.tf_static_topic + "'; set robot_frame / camera_frame)");
  }
  f->T_R_K = *T_R_C;
  if (options_.camera_frame_is_optical) {
    // K is a body frame (x forward, y left, z up): T_C_K maps body to optical coordinates.
    Eigen::Isometry3d T_C_K = Eigen::Isometry3d::Identity();
    T_C_K.linear() = R_body_optical().transpose();
    f->T_R_K = f->T_R_K * T_C_K;
  }
  if (!options_.world_frame.empty()) {
    if (const auto T_W_R = tf_.lookup(options_.world_frame, options_.robot_frame)) {
      f->has_world_pose = true;
      f->T_W_R = *T_W_R;
    }
  }
  return f;
}

}  // namespace perspecta::sensors
