#include "perspecta/sensors/tum_rgbd_player.hpp"

namespace perspecta::sensors {

void TumRgbdPlayer::configure(Spec& s) {
  s.describe(
      "Plays a TUM RGB-D folder (rgb.txt, depth.txt, optional groundtruth.txt). Colour and depth are paired "
      "by nearest timestamp; the ground truth (pose of the colour camera's optical centre) becomes T_W_R "
      "with the camera mounted on the robot root as the mount_* parameters say.");
  s.param(folder_, "folder", "the TUM RGB-D folder", "").required().input_dir();
  s.param(max_difference_s_, "max_difference_s", "largest colour/depth timestamp difference paired (s)", 0.02)
      .range(1e-6, 10);
  s.param(depth_scale_, "depth_scale", "depth PNG units per metre (5000 in the TUM benchmark)", 5000.0)
      .range(1e-3, 1e6);
  declare_intrinsics(s, "[fx, fy, cx, cy] of the registered images (pixels)", {525.0, 525.0, 319.5, 239.5});
  s.param(use_groundtruth_, "groundtruth", "use groundtruth.txt when present (T_W_R, has_world_pose)", true);
  s.param(groundtruth_max_gap_s_, "groundtruth_max_gap_s",
          "largest gap between the two ground-truth samples a frame is interpolated between (s)", 0.1)
      .range(1e-6, 100);
  declare_player_params(s, "index of the first associated frame played");
}

std::size_t TumRgbdPlayer::open_dataset(Context&) {
  TumRgbdOptions o;
  o.max_difference_s = max_difference_s_;
  o.depth_scale = depth_scale_;
  o.intrinsics = intrinsics(o.intrinsics.width, o.intrinsics.height);
  o.T_R_K = mount_T_R_K();
  o.use_groundtruth = use_groundtruth_;
  o.groundtruth_max_gap_s = groundtruth_max_gap_s_;
  reader_.emplace(folder_, o);
  return reader_->size();
}

std::shared_ptr<RgbdFrame> TumRgbdPlayer::read_frame(Context&, std::size_t i, std::int64_t) { return reader_->read(i); }

}  // namespace perspecta::sensors
