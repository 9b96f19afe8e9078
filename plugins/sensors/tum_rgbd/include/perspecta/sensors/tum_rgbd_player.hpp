// sensor.tum_rgbd: plays a TUM RGB-D benchmark folder as RGB-D frames (node class;
// the plugin export is in node.cpp so that tests can drive the class directly).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/tum_rgbd_reader.hpp"

namespace perspecta::sensors {

class TumRgbdPlayer : public DatasetPlayer {
 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string folder_;
  double max_difference_s_ = 0.02, depth_scale_ = 5000.0, groundtruth_max_gap_s_ = 0.1;
  bool use_groundtruth_ = true;
  std::optional<TumRgbdReader> reader_;
};

}  // namespace perspecta::sensors
