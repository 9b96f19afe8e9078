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

// How a cloud becomes a frame (frame_from_organized_cloud, frame_from_projection).
struct PcdFrameOptions {
  // Not DatasetPlayer's `intrinsics`: here [] (fit them to each organized cloud) is allowed.
  std::vector<double> intrinsics;                // [fx, fy, cx, cy] (pixels); empty: fitted per organized cloud
  std::vector<double> image_size{640, 480};      // [width, height] an unorganized cloud is projected into
  bool project_unorganized = false;              // project unorganized clouds instead of refusing them
  double max_fit_rms_px = 0.5;                   // largest residual of fitted intrinsics (pixels)
};

class PcdPlayer : public DatasetPlayer {
 public:
  // The options the clouds are turned into frames with: what the parameters bound.
  const PcdFrameOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string path_;
  PcdFrameOptions options_;   // bound in configure (each default is the struct's)

  std::vector<std::filesystem::path> files_;
  Eigen::Isometry3d T_R_K_ = Eigen::Isometry3d::Identity();
};

}  // namespace perspecta::sensors
