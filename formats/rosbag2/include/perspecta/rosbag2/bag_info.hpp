#pragma once
// `perspecta bag info`: topics, types, counts and the time span of a bag, as `ros2 bag info`.
#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/rosbag2/bag_types.hpp"

namespace perspecta::rosbag2 {

struct BagInfo {
  std::vector<std::string> files;
  std::string storage_identifier;
  std::uint64_t message_count = 0;
  std::uint64_t start_ns = 0, end_ns = 0;  // first and last message log times (0 without messages)
  std::vector<TopicInfo> topics;           // with message_count
  std::vector<std::string> unknown_types;  // types with no definition in the bag nor built in
};

// Counts from the files themselves (MCAP statistics where present, else a scan), never from
// metadata.yaml, so that the two can be compared.
BagInfo bag_info(const std::string& path);
std::string format_bag_info(const BagInfo& info);

}  // namespace perspecta::rosbag2
