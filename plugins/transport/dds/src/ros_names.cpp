#include "perspecta/dds/ros_names.hpp"

#include <cctype>

#include "perspecta/errors.hpp"

namespace perspecta::dds {

namespace {

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::string ros_topic_to_dds(const std::string& topic, const std::string& what) {
  auto bad = [&](const std::string& why) {
    return InvalidInput(what + ": topic '" + topic + "' is not a ROS 2 topic name: " + why +
                        " (expected e.g. /camera/color/image_raw)");
  };
  if (topic.empty() || topic[0] != '/') throw bad("it must start with '/'");
  if (topic.size() == 1) throw bad("it names no topic");
  if (topic.back() == '/') throw bad("it must not end with '/'");
  for (std::size_t i = 1; i < topic.size(); ++i) {
    const char c = topic[i];
    if (c == '/' && topic[i - 1] == '/') throw bad("it has an empty segment '//'");
    if (c != '/' && !name_char(c)) throw bad(std::string("character '") + c + "' is not allowed");
    if (std::isdigit(static_cast<unsigned char>(c)) && topic[i - 1] == '/')
      throw bad("a segment must not start with a digit");
  }
  return "rt" + topic;
}

std::string ros_type_to_dds(const std::string& type) {
  const std::size_t a = type.find('/');
  const std::size_t b = a == std::string::npos ? a : type.find('/', a + 1);
  if (a == std::string::npos || b == std::string::npos || type.find('/', b + 1) != std::string::npos || a == 0 ||
      b == a + 1 || b + 1 == type.size())
    throw InvalidInput("type '" + type + "' is not a ROS 2 type name (expected pkg/msg/Type, e.g. sensor_msgs/msg/Image)");
  return type.substr(0, a) + "::" + type.substr(a + 1, b - a - 1) + "::dds_::" + type.substr(b + 1) + "_";
}

}  // namespace perspecta::dds
