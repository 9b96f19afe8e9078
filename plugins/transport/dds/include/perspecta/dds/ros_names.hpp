// ROS 2's naming rules on the DDS wire (design doc "Topic and Service name mapping to DDS").
#pragma once

#include <string>

namespace perspecta::dds {

// "/camera/color" -> "rt/camera/color". Throws InvalidInput naming `what` for a name ROS 2
// would refuse (must start with '/', no empty segment, [A-Za-z0-9_] and '/' only).
std::string ros_topic_to_dds(const std::string& topic, const std::string& what);

// "sensor_msgs/msg/Image" -> "sensor_msgs::msg::dds_::Image_". Throws InvalidInput for a
// name that is not pkg/msg/Type.
std::string ros_type_to_dds(const std::string& type);

}  // namespace perspecta::dds
