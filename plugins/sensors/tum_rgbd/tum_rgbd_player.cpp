#include "perspecta/sensors/tum_rgbd_player.hpp"

namespace perspecta::sensors {

void TumRgbdPlayer::configure(Spec& s) {
  s.describe(
      "Plays a TUM RGB-D folder (rgb.txt, depth.txt, optional groundtruth.txt). Colour and depth are paired "
      "by nearest timestamp; the ground truth (pose of the colour camera's optical centre) becomes T_W_R "
      "with the camera mounted on the robot root as the mount_* parameters say.");
  declare_folder(s, "the TUM RGB-D folder");
  TumRgbdOptions& o = options_;
  const TumRgbdOptions d;
  s.param(o.max_difference_s, "max_difference_s", "largest colour/depth timestamp difference paired (s)",
          d.max_difference_s)
      .range(1e-6, 10);
  s.param(o.depth_scale, "depth_scale", "depth PNG units per metre (5000 in the TUM benchmark)", d.depth_scale)
      .range(1e-3, 1e6);
  declare_intrinsics(s, "[fx, fy, cx, cy] of the registered images (pixels)", {525.0, 525.0, 319.5, 239.5});
  s.param(o.use_groundtruth, "groundtruth", "use groundtruth.txt when present (T_W_R, has_world_pose)",
          d.use_groundtruth);
  s.param(o.groundtruth_max_gap_s, "groundtruth_max_gap_s",
          "largest gap between the two ground-truth samples a frame is interpolated between (s)",
          d.groundtruth_max_gap_s)
      .range(1e-6, 100);
  declare_player_params(s, "index of the first associated frame played");
}

}  // namespace perspecta::sensors
