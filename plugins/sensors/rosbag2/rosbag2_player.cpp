#include "perspecta/sensors/rosbag2_player.hpp"

#include "perspecta/errors.hpp"

namespace perspecta::sensors {

void Rosbag2Player::configure(Spec& s) {
  s.describe(
      "Plays a ROS 2 bag (a folder with metadata.yaml, or one .mcap / .db3 file): sensor_msgs/msg/Image "
      "(rgb8, bgr8, mono8 colour; 16UC1, 32FC1 depth), CameraInfo and tf2_msgs/msg/TFMessage assembled into "
      "RGB-D frames paired by header stamp, with T_R_K and T_W_R from TF. CDR is decoded from the definitions "
      "the bag carries (built-in ones for the types above otherwise); other topics are listed and skipped.");
  s.param(bag_, "bag", "the bag folder, .mcap or .db3 file", "").required().input_path();
  AssemblerOptions& o = options_;
  const AssemblerOptions d;
  s.param(o.rgb_topic, "rgb_topic", "colour image topic registered to depth (empty: depth only)", d.rgb_topic);
  s.param(o.depth_topic, "depth_topic", "depth image topic", d.depth_topic);
  s.param(o.camera_info_topic, "camera_info_topic", "CameraInfo topic of the depth image", d.camera_info_topic);
  s.param(o.tf_topic, "tf_topic", "dynamic transforms", d.tf_topic);
  s.param(o.tf_static_topic, "tf_static_topic", "static transforms", d.tf_static_topic);
  s.param(o.robot_frame, "robot_frame", "TF frame of the robot root R", d.robot_frame);
  s.param(o.camera_frame, "camera_frame", "TF frame of the depth camera (empty: the depth image's frame_id)",
          d.camera_frame);
  s.param(o.camera_frame_is_optical, "camera_frame_is_optical",
          "the camera frame is optical (x right, y down, z forward), as ROS image frames are",
          d.camera_frame_is_optical);
  s.param(o.world_frame, "world_frame", "TF frame of the world W for T_W_R (empty: no world pose)", d.world_frame);
  s.param(o.max_difference_s, "max_difference_s", "largest colour / depth stamp difference paired (s)",
          d.max_difference_s)
      .range(0, 10);
  s.param(o.depth_scale_m, "depth_scale_m", "metres per 16UC1 depth unit", d.depth_scale_m).range(1e-9, 1e3);
  declare_frame_count(s);
}

void Rosbag2Player::open(Context& c) {
  try {
    reader_ = std::make_unique<rosbag2::BagReader>(bag_);
  } catch (const std::exception& e) {
    throw InvalidInput(std::string("sensor.rosbag2: ") + e.what());
  }
  const std::pair<const std::string*, const char*> wanted[] = {
      {&options_.rgb_topic, "sensor_msgs/msg/Image"}, {&options_.depth_topic, "sensor_msgs/msg/Image"},
      {&options_.camera_info_topic, "sensor_msgs/msg/CameraInfo"}};
  used_topics_.clear();
  for (const auto& [topic, type] : wanted) {
    if (topic->empty()) continue;
    std::size_t index;
    try {
      index = reader_->topic_index(*topic);
    } catch (const std::exception& e) {
      throw InvalidInput(std::string("sensor.rosbag2: ") + e.what());
    }
    const auto& info = reader_->topics()[index];
    if (cdr::MessageRegistry::normalise_type(info.type) != type) {
      throw InvalidInput("sensor.rosbag2: " + bag_ + ": topic '" + *topic + "' has type '" + info.type + "', expected " + type);
    }
    used_topics_.insert(index);
  }
  for (std::size_t i = 0; i < reader_->topics().size(); ++i) {
    const auto& t = reader_->topics()[i];
    if (t.name == options_.tf_topic || t.name == options_.tf_static_topic) {
      used_topics_.insert(i);
    } else if (!used_topics_.count(i)) {
      c.log("sensor.rosbag2: skipping topic " + t.name + " (" + t.type +
            (reader_->has_definition(t.type) ? ")" : ", no message definition)"));
    }
  }
  assembler_.emplace(options_, bag_);
  restart_stream();
}

std::shared_ptr<const RgbdFrame> Rosbag2Player::grab(Context&) {
  if (frame_count_reached()) return nullptr;
  while (auto m = reader_->next()) {
    if (!used_topics_.count(m->topic)) continue;
    cdr::Value value;
    try {
      value = reader_->decode(*m);
    } catch (const std::exception& e) {
      throw InvalidInput(std::string("sensor.rosbag2: ") + e.what());
    }
    if (auto f = assembler_->feed(reader_->topics()[m->topic].name, value)) {
      number_frame(*f);
      return f;
    }
  }
  if (items() == 0 && !assembler_->has_camera_info()) {
    throw InvalidInput("sensor.rosbag2: " + bag_ + ": no CameraInfo on '" + options_.camera_info_topic + "' before the end of the bag");
  }
  return nullptr;
}

}  // namespace perspecta::sensors
