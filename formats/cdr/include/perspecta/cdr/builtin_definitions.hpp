#pragma once
// Built-in ros2msg definitions for .db3 bags recorded without message definitions:
// sensor_msgs Image, CameraInfo, PointCloud2, tf2_msgs TFMessage and their dependencies.
#include <string>

#include "perspecta/cdr/msg_definition.hpp"

namespace perspecta::cdr {

// True when `type` has a built-in definition; then adds it (and its dependencies).
bool add_builtin_definition(MessageRegistry& registry, const std::string& type);
// The full ros2msg text of a built-in type as rosbag2 writes it into MCAP schemas: the type's
// fields, then depth first each type it names after "\n", 80 '=' and "MSG: pkg/Type". Throws
// std::out_of_range for a type without a built-in definition.
std::string builtin_definition_text(const std::string& type);

}  // namespace perspecta::cdr
