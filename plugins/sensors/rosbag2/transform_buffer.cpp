#include "perspecta/sensors/transform_buffer.hpp"

namespace perspecta::sensors {

void TransformBuffer::set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& T) {
  parent_of_[child] = {parent, T};
}

void TransformBuffer::add_tf_message(const cdr::Value& tf) {
  for (const auto& t : tf["transforms"].items) {
    const auto& tr = t["transform"]["translation"];
    const auto& q = t["transform"]["rotation"];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(q["w"].number(), q["x"].number(), q["y"].number(), q["z"].number())
                     .normalized()
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(tr["x"].number(), tr["y"].number(), tr["z"].number());
    set(t["header"]["frame_id"].text(), t["child_frame_id"].text(), T);
  }
}

Eigen::Isometry3d TransformBuffer::to_root(const std::string& frame, std::string& root) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::string f = frame;
  for (std::size_t hops = 0; hops <= parent_of_.size(); ++hops) {  // a cycle cannot loop forever
    const auto it = parent_of_.find(f);
    if (it == parent_of_.end()) break;
    T = it->second.second * T;
    f = it->second.first;
  }
  root = f;
  return T;
}

std::optional<Eigen::Isometry3d> TransformBuffer::lookup(const std::string& target, const std::string& source) const {
  std::string root_t, root_s;
  const Eigen::Isometry3d T_root_target = to_root(target, root_t);
  const Eigen::Isometry3d T_root_source = to_root(source, root_s);
  if (root_t != root_s) return std::nullopt;
  return T_root_target.inverse() * T_root_source;
}

}  // namespace perspecta::sensors
