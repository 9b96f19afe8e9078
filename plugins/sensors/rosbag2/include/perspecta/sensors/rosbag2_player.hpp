// sensor.rosbag2: plays a ROS 2 bag (.mcap or .db3, with metadata.yaml where present) as RGB-D
// frames (node class; the plugin export is in node.cpp so that tests can drive the class).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>

#include "perspecta/roles/sensor_driver.hpp"
#include "perspecta/rosbag2/bag_reader.hpp"
#include "perspecta/sensors/rgbd_frame_assembler.hpp"

namespace perspecta::sensors {

class Rosbag2Player : public SensorDriver {
 public:
  void open(Context& c) override;

 protected:
  void configure(Spec& s) override;
  std::shared_ptr<const RgbdFrame> grab(Context& c) override;

 private:
  std::string bag_, rgb_topic_, depth_topic_, info_topic_, tf_topic_, tf_static_topic_;
  std::string robot_frame_, camera_frame_, world_frame_;
  bool camera_frame_is_optical_ = true;
  double max_difference_s_ = 0.02, depth_scale_m_ = 0.001;
  int max_frames_ = 0, sequence_ = 0;
  std::unique_ptr<rosbag2::BagReader> reader_;
  std::optional<RgbdFrameAssembler> assembler_;
  std::set<std::size_t> used_topics_;
  int played_ = 0;
};

}  // namespace perspecta::sensors
