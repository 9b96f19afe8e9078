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

// What the player reads the frames with besides DatasetPlayer's parameters.
struct BiwiPlayerOptions {
  std::string calibration;   // depth.cal to use (empty: depth.cal beside the frames, else `intrinsics`)
  Eigen::Vector3d nose_offset_H = biwi_default_nose_offset_H();   // for the truth's nose tip (biwi_head_pose)
};

class BiwiPlayer : public DatasetPlayer {
 public:
  // The options the frames are read with: what the parameters bound.
  const BiwiPlayerOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string path_;
  BiwiPlayerOptions options_;   // bound in configure (each default is the struct's)

  std::vector<BiwiFrameFiles> frames_;
  Intrinsics K_;
  std::string calibration_used_;
  Eigen::Isometry3d T_R_K_ = Eigen::Isometry3d::Identity();
};

}  // namespace perspecta::sensors
