#include "perspecta/roles/dataset_player.hpp"

#include "perspecta/errors.hpp"

namespace perspecta {

void DatasetPlayer::open(Context& c) {
  frames_ = open_dataset(c);
  next_ = std::size_t(first_frame_);
  restart_stream();
}

std::shared_ptr<const RgbdFrame> DatasetPlayer::grab(Context& c) {
  if (next_ >= frames_ || frame_count_reached()) return nullptr;
  std::shared_ptr<RgbdFrame> f = read_frame(c, next_++, items());
  if (!f) throw RuntimeFailure(c.node_name() + ": the player read no frame");
  number_frame(*f);
  return f;
}

ParamSpec& DatasetPlayer::declare_intrinsics(Spec& s, std::string doc, std::vector<double> def) {
  return s.param(intrinsics_, "intrinsics", std::move(doc), std::move(def)).size(4).range(0, 1e5);
}

void DatasetPlayer::declare_player_params(Spec& s, std::string first_frame_doc, std::string stamp_rule) {
  if (!stamp_rule.empty())
    s.param(fps_, "fps", "frame rate used for time stamps: " + stamp_rule, 30.0).range(1e-3, 1e4);
  declare_mount(s);
  s.param(first_frame_, "first_frame", std::move(first_frame_doc), 0).range(0, 1e9);
  declare_frame_count(s);
}

Intrinsics DatasetPlayer::intrinsics(int width, int height) const {
  if (intrinsics_.size() != 4)
    throw RuntimeFailure("DatasetPlayer::intrinsics: the player did not declare_intrinsics");
  return Intrinsics{intrinsics_[0], intrinsics_[1], intrinsics_[2], intrinsics_[3], width, height};
}

}  // namespace perspecta
