#include "perspecta/sensors/icl_nuim_player.hpp"

namespace perspecta::sensors {

void IclNuimPlayer::configure(Spec& s) {
  s.describe(
      "Plays ICL-NUIM RGB-D frames (color/*.jpg, depth/*.png in mm, rgbd.match) with the ground-truth "
      "camera-to-world poses of trajectory.log as T_W_R (camera mounted on the robot root per mount_*).");
  s.param(folder_, "folder", "the ICL-NUIM folder", "").required().input_dir();
  s.param(trajectory_, "trajectory", "trajectory file in the folder (e.g. odometry.log); empty = no world pose",
          "trajectory.log");
  declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {525.0, 525.0, 319.5, 239.5});
  s.param(depth_scale_, "depth_scale", "depth PNG units per metre (1000: millimetres)", 1000.0).range(1e-3, 1e6);
  declare_player_params(s, "index of the first frame played", "stamp = frame index / fps");
}

std::size_t IclNuimPlayer::open_dataset(Context&) {
  IclNuimOptions o;
  o.depth_scale = depth_scale_;
  o.intrinsics = intrinsics(640, 480);
  o.T_R_K = mount_T_R_K();
  o.trajectory = trajectory_;
  reader_.emplace(folder_, o);
  return reader_->size();
}

std::shared_ptr<RgbdFrame> IclNuimPlayer::read_frame(Context&, std::size_t i, std::int64_t) {
  auto f = reader_->read(i);
  f->stamp = double(i) / fps();
  return f;
}

}  // namespace perspecta::sensors
