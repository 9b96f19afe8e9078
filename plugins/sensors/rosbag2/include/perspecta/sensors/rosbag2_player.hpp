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
  // The frame assembler's options: what the parameters bound.
  const AssemblerOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::shared_ptr<const RgbdFrame> grab(Context& c) override;

 private:
  std::string bag_;
  AssemblerOptions options_;   // the parameters, bound in place (defaults: the struct's)
  std::unique_ptr<rosbag2::BagReader> reader_;
  std::optional<RgbdFrameAssembler> assembler_;
  std::set<std::size_t> used_topics_;
};

}  // namespace perspecta::sensors
