#pragma once
// What a ROS 2 bag holds, independent of its storage (.mcap or .db3).
#include <cstdint>
#include <string>
#include <vector>

namespace perspecta::rosbag2 {

struct TopicInfo {
  std::string name;
  std::string type;                  // "sensor_msgs/msg/Image"
  std::string serialization_format;  // "cdr"
  std::uint64_t message_count = 0;   // filled by bag_info(); 0 while streaming
};

struct BagMessage {
  std::size_t topic = 0;  // index into the reader's topics()
  std::uint64_t log_time = 0;  // ns since the epoch
  std::vector<std::uint8_t> data;  // serialised (CDR)
};

}  // namespace perspecta::rosbag2
