// sensor.pcd_player: plays a PCD file or a folder of them (sorted by name) as RGB-D
// frames (node class; the export is in node.cpp).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/pcd_reader.hpp"

namespace perspecta::sensors {

class PcdPlayer : public DatasetPlayer {
 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string path_;
  // Not DatasetPlayer's `intrinsics`: here [] (fit them to each organized cloud) is allowed.
  std::vector<double> intrinsics_, image_size_;
  bool project_unorganized_ = false;
  double max_fit_rms_px_ = 0.5;

  std::vector<std::filesystem::path> files_;
  Eigen::Isometry3d T_R_K_ = Eigen::Isometry3d::Identity();
};

}  // namespace perspecta::sensors
