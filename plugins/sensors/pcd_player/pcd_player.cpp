#include "perspecta/sensors/pcd_player.hpp"

#include <cstdio>

#include "perspecta/errors.hpp"

namespace perspecta::sensors {

void PcdPlayer::configure(Spec& s) {
  s.describe(
      "Plays a PCD file or a folder of PCD files (sorted by name). An organized cloud (optical frame, metres) "
      "becomes a frame: depth from z, colour from rgb/rgba, intrinsics fitted to the cloud by least squares "
      "unless given. An unorganized cloud is projected through the given intrinsics when project_unorganized "
      "is set, and refused otherwise.");
  s.param(path_, "path", "a .pcd file or a folder of .pcd files", "").required().input_path();
  s.param(intrinsics_, "intrinsics", "[fx, fy, cx, cy] (pixels); empty = fitted to each organized cloud",
          std::vector<double>{})
      .range(0, 1e5);
  s.param(image_size_, "image_size", "[width, height] of the image an unorganized cloud is projected into",
          std::vector<double>{640, 480})
      .size(2)
      .range(1, 16384);
  s.param(project_unorganized_, "project_unorganized",
          "project unorganized clouds through `intrinsics` (nearest point per pixel) instead of refusing them", false);
  s.param(max_fit_rms_px_, "max_fit_rms_px",
          "largest residual (pixels) of the fitted intrinsics before the cloud is refused as not a pinhole image", 0.5)
      .range(0, 1e3);
  declare_player_params(s, "position (in sorted order) of the first file played", "stamp = frame index / fps");
}

std::size_t PcdPlayer::open_dataset(Context& c) {
  if (!intrinsics_.empty() && intrinsics_.size() != 4)
    throw InvalidInput(c.node_name() + ": intrinsics: expected [fx, fy, cx, cy] or [], got " +
                       std::to_string(intrinsics_.size()) + " values");
  if (project_unorganized_ && intrinsics_.empty())
    throw InvalidInput(c.node_name() + ": project_unorganized needs intrinsics: [fx, fy, cx, cy]");
  files_ = list_pcd_files(path_);
  T_R_K_ = mount_T_R_K();
  return files_.size();
}

std::shared_ptr<RgbdFrame> PcdPlayer::read_frame(Context&, std::size_t i, std::int64_t index) {
  const std::filesystem::path& file = files_[i];
  PointCloud cloud = load_pcd_cloud(file);
  cloud.T_R_K = T_R_K_;
  std::shared_ptr<RgbdFrame> f;
  if (cloud.organized()) {
    Intrinsics K;
    if (intrinsics_.empty()) {
      const IntrinsicsFit fit = estimate_intrinsics(cloud, file.string());
      if (fit.rms_px > max_fit_rms_px_) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.3f", fit.rms_px);
        throw InvalidInput(file.string() + ": the organized cloud is not a pinhole image (fitted intrinsics leave " +
                           buf + " px rms > max_fit_rms_px); give intrinsics: [fx, fy, cx, cy]");
      }
      K = fit.intrinsics;
    } else {
      K = Intrinsics{intrinsics_[0], intrinsics_[1], intrinsics_[2], intrinsics_[3], cloud.width, cloud.height};
    }
    f = std::make_shared<RgbdFrame>(frame_from_organized_cloud(cloud, K));
  } else if (project_unorganized_) {
    const Intrinsics K{intrinsics_[0], intrinsics_[1],      intrinsics_[2],
                       intrinsics_[3], int(image_size_[0]), int(image_size_[1])};
    f = std::make_shared<RgbdFrame>(frame_from_projection(cloud, K));
  } else {
    throw InvalidInput(file.string() + ": unorganized cloud (WIDTH " + std::to_string(cloud.width) +
                       ", HEIGHT 1); "
                       "sensor.pcd_player emits frames, so set project_unorganized: true and intrinsics: "
                       "[fx, fy, cx, cy] to project it");
  }
  f->stamp = double(index) / fps();
  f->T_R_K = T_R_K_;
  f->source = file.string();
  return f;
}

}  // namespace perspecta::sensors
