#pragma once
// One storage file of a bag, read front to back in bounded memory.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/cdr/msg_definition.hpp"
#include "perspecta/rosbag2/bag_types.hpp"

namespace perspecta::rosbag2 {

class Storage {
 public:
  virtual ~Storage() = default;
  // Topics known so far (an MCAP file may declare channels as it goes).
  virtual const std::vector<TopicInfo>& topics() const = 0;
  // Adds the message definitions the file carries (MCAP schemas, .db3 message_definitions).
  virtual void add_definitions(cdr::MessageRegistry& registry) const = 0;
  virtual std::optional<BagMessage> next() = 0;
};

// By extension: ".mcap" or ".db3". Throws std::runtime_error naming the file otherwise.
std::unique_ptr<Storage> open_storage(const std::string& path);
std::unique_ptr<Storage> open_mcap_storage(const std::string& path);
std::unique_ptr<Storage> open_db3_storage(const std::string& path);

// Fuzzing entry point: reads every topic and message of a .db3 image held in memory; returns the
// message count. Throws std::runtime_error on a malformed database.
std::size_t count_db3_messages(const std::uint8_t* data, std::size_t size);

}  // namespace perspecta::rosbag2
