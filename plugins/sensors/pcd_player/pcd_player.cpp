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
  PcdFrameOptions& o = options_;
  const PcdFrameOptions d;
  s.param(o.intrinsics, "intrinsics", "[fx, fy, cx, cy] (pixels); empty = fitted to each organized cloud",
          d.intrinsics)
      .range(0, 1e5);
  s.param(o.image_size, "image_size", "[width, height] of the image an unorganized cloud is projected into",
          d.image_size)
      .size(2)
      .range(1, 16384);
  s.param(o.project_unorganized, "project_unorganized",
          "project unorganized clouds through `intrinsics` (nearest point per pixel) instead of refusing them",
          d.project_unorganized);
  s.param(o.max_fit_rms_px, "max_fit_rms_px",
          "largest residual (pixels) of the fitted intrinsics before the cloud is refused as not a pinhole image",
          d.max_fit_rms_px)
      .range(0, 1e3);
  declare_player_params(s, "position (in sorted order) of the first file played", "stamp = frame index / fps");
}

std::size_t PcdPlayer::open_dataset(Context& c) {
  const PcdFrameOptions& o = options_;
  if (!o.intrinsics.empty() && o.intrinsics.size() != 4)
    throw InvalidInput(c.node_name() + ": intrinsics: expected [fx, fy, cx, cy] or [], got " +
                       std::to_string(o.intrinsics.size()) + " values");
  if (o.project_unorganized && o.intrinsics.empty())
    throw InvalidInput(c.node_name() + ": project_unorganized needs intrinsics: [fx, fy, cx, cy]");
  files_ = list_pcd_files(path_);
  T_R_K_ = mount_T_R_K();
  return files_.size();
}

std::shared_ptr<RgbdFrame> PcdPlayer::read_frame(Context&, std::size_t i, std::int64_t index) {
  const std::filesystem::path& file = files_[i];
  const PcdFrameOptions& o = options_;
  PointCloud cloud = load_pcd_cloud(file);
  cloud.T_R_K = T_R_K_;
  std::shared_ptr<RgbdFrame> f;
  if (cloud.organized()) {
    Intrinsics K;
    if (o.intrinsics.empty()) {
      const IntrinsicsFit fit = estimate_intrinsics(cloud, file.string());
      if (fit.rms_px > o.max_fit_rms_px) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%.3f", fit.rms_px);
        throw InvalidInput(file.string() + ": the organized cloud is not a pinhole image (fitted intrinsics leave " +
                           buf + " px rms > max_fit_rms_px); give intrinsics: [fx, fy, cx, cy]");
      }
      K = fit.intrinsics;
    } else {
      K = Intrinsics{o.intrinsics[0], o.intrinsics[1], o.intrinsics[2], o.intrinsics[3], cloud.width, cloud.height};
    }
    f = std::make_shared<RgbdFrame>(frame_from_organized_cloud(cloud, K));
  } else if (o.project_unorganized) {
    const Intrinsics K{o.intrinsics[0], o.intrinsics[1], o.intrinsics[2],
                       o.intrinsics[3], int(o.image_size[0]), int(o.image_size[1])};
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
