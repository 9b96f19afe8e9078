// sensor.biwi: plays Biwi Kinect Head Pose frames (depth only) with their ground-truth
// head pose on the extra output `truth` (node class; the export is in node.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/biwi_reader.hpp"

namespace perspecta::sensors {

class BiwiPlayer : public DatasetPlayer {
 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string path_, calibration_;
  Eigen::Vector3d nose_offset_H_;

  std::vector<BiwiFrameFiles> frames_;
  Intrinsics K_;
  std::string calibration_used_;
  Eigen::Isometry3d T_R_K_ = Eigen::Isometry3d::Identity();
};

}  // namespace perspecta::sensors
