#include "perspecta/sensors/icl_nuim_player.hpp"

namespace perspecta::sensors {

void IclNuimPlayer::configure(Spec& s) {
  s.describe(
      "Plays ICL-NUIM RGB-D frames (color/*.jpg, depth/*.png in mm, rgbd.match) with the ground-truth "
      "camera-to-world poses of trajectory.log as T_W_R (camera mounted on the robot root per mount_*).");
  declare_folder(s, "the ICL-NUIM folder");
  const IclNuimOptions d;
  s.param(options_.trajectory, "trajectory",
          "trajectory file in the folder (e.g. odometry.log); empty = no world pose", d.trajectory);
  declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {525.0, 525.0, 319.5, 239.5});
  s.param(options_.depth_scale, "depth_scale", "depth PNG units per metre (1000: millimetres)", d.depth_scale)
      .range(1e-3, 1e6);
  declare_player_params(s, "index of the first frame played", "stamp = frame index / fps");
}

std::shared_ptr<RgbdFrame> IclNuimPlayer::read_frame(Context& c, std::size_t i, std::int64_t index) {
  auto f = FolderPlayer::read_frame(c, i, index);
  f->stamp = double(i) / fps();
  return f;
}

}  // namespace perspecta::sensors
