// The TF tree of a bag (tf2_msgs/msg/TFMessage on /tf and /tf_static): the latest transform of
// every parent -> child edge, looked up along the tree between any two frames.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "perspecta/cdr/value.hpp"

namespace perspecta::sensors {

class TransformBuffer {
 public:
  // T_parent_child: maps points of the child frame into the parent frame (ROS convention).
  void set(const std::string& parent, const std::string& child, const Eigen::Isometry3d& T_parent_child);
  // Every transform of a decoded TFMessage.
  void add_tf_message(const cdr::Value& tf_message);
  // T_target_source along the tree, or nullopt when the frames are not connected.
  std::optional<Eigen::Isometry3d> lookup(const std::string& target, const std::string& source) const;
  bool empty() const { return parent_of_.empty(); }

 private:
  // Chain source -> root: T_root_source, and the frames passed.
  Eigen::Isometry3d to_root(const std::string& frame, std::string& root) const;
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parent_of_;  // child -> (parent, T_parent_child)
};

}  // namespace perspecta::sensors
