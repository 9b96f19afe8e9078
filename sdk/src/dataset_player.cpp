#include "perspecta/roles/dataset_player.hpp"

#include "perspecta/errors.hpp"

namespace perspecta {

void DatasetPlayer::open(Context& c) {
  frames_ = open_dataset(c);
  next_ = std::size_t(first_frame_);
  played_ = 0;
  restart_stream();
}

std::shared_ptr<const RgbdFrame> DatasetPlayer::grab(Context& c) {
  if (next_ >= frames_ || (max_frames_ > 0 && played_ >= max_frames_)) return nullptr;
  std::shared_ptr<RgbdFrame> f = read_frame(c, next_++, played_);
  if (!f) throw RuntimeFailure(c.node_name() + ": the player read no frame");
  f->index = played_++;
  f->sequence = sequence_;
  return f;
}

ParamSpec& DatasetPlayer::declare_intrinsics(Spec& s, std::string doc, std::vector<double> def) {
  return s.param(intrinsics_, "intrinsics", std::move(doc), std::move(def)).size(4).range(0, 1e5);
}

void DatasetPlayer::declare_player_params(Spec& s, std::string first_frame_doc, std::string stamp_rule) {
  if (!stamp_rule.empty())
    s.param(fps_, "fps", "frame rate used for time stamps: " + stamp_rule, 30.0).range(1e-3, 1e4);
  s.param(mount_height_m_, "mount_height_m", "height of the camera body K above the robot root R (m)", 0.0)
      .range(-100, 100);
  s.param(mount_tilt_deg_, "mount_tilt_deg", "downward pitch of K relative to R (degrees)", 0.0).range(-90, 90);
  s.param(mount_forward_m_, "mount_forward_m", "forward offset of K from R (m)", 0.0).range(-100, 100);
  s.param(first_frame_, "first_frame", std::move(first_frame_doc), 0).range(0, 1e9);
  s.param(max_frames_, "max_frames", "number of frames played (0 = all)", 0).range(0, 1e9);
  s.param(sequence_, "sequence", "sequence number written into every frame", 0).range(0, 1e6);
}

Intrinsics DatasetPlayer::intrinsics(int width, int height) const {
  if (intrinsics_.size() != 4)
    throw RuntimeFailure("DatasetPlayer::intrinsics: the player did not declare_intrinsics");
  return Intrinsics{intrinsics_[0], intrinsics_[1], intrinsics_[2], intrinsics_[3], width, height};
}

Eigen::Isometry3d DatasetPlayer::mount_T_R_K() const {
  return camera_mount(mount_height_m_, deg2rad(mount_tilt_deg_), mount_forward_m_);
}

}  // namespace perspecta
