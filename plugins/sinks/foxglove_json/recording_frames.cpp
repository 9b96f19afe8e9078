#include "perspecta/sinks/recording_frames.hpp"

#include <cmath>

namespace perspecta::sinks {

StampParts split_stamp(double seconds) {
  if (!(seconds > 0)) return {};
  auto sec = static_cast<std::int64_t>(std::floor(seconds));
  auto nsec = static_cast<std::int64_t>(std::llround((seconds - sec) * 1e9));
  if (nsec >= 1000000000) {
    ++sec;
    nsec -= 1000000000;
  }
  return {sec, static_cast<std::uint32_t>(nsec)};
}

std::vector<NamedTransform> recorded_transforms(const RgbdFrame* frame, const HeadPoses* heads) {
  std::vector<NamedTransform> list;
  const Eigen::Isometry3d T_R_K = frame ? frame->T_R_K : heads ? heads->T_R_K : Eigen::Isometry3d::Identity();
  list.push_back({"R", "K", T_R_K});
  Eigen::Isometry3d T_K_optical = Eigen::Isometry3d::Identity();
  T_K_optical.linear() = R_body_optical();
  list.push_back({"K", "K_optical", T_K_optical});
  if (frame && frame->has_world_pose) list.push_back({"W", "R", frame->T_W_R});
  if (heads) {
    for (const auto& h : heads->heads) list.push_back({"K", "H" + std::to_string(h.id), h.T_K_H});
  }
  return list;
}

}  // namespace perspecta::sinks
