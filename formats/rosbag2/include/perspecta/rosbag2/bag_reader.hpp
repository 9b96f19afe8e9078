#pragma once
// A ROS 2 bag: a folder with metadata.yaml and storage files, or a single .mcap / .db3 file.
// Messages stream file by file; definitions come from the files (MCAP schemas, .db3
// message_definitions) and, for types they lack, from the built-in ones.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/cdr/msg_definition.hpp"
#include "perspecta/cdr/value.hpp"
#include "perspecta/rosbag2/bag_types.hpp"
#include "perspecta/rosbag2/storage.hpp"

namespace perspecta::rosbag2 {

class BagReader {
 public:
  // Throws std::runtime_error naming the path when it is neither a bag folder nor a storage file.
  explicit BagReader(const std::string& path);
  ~BagReader();

  const std::vector<std::string>& files() const { return files_; }
  const std::string& storage_identifier() const { return storage_identifier_; }
  // Topics of every storage file (opening each once to collect them).
  const std::vector<TopicInfo>& topics() const { return topics_; }
  const cdr::MessageRegistry& registry() const { return registry_; }
  bool has_definition(const std::string& type) const { return registry_.has(type); }
  // Index of a topic in topics(); throws std::runtime_error naming the bag and the topics it has.
  std::size_t topic_index(const std::string& name) const;

  std::optional<BagMessage> next();
  // Decodes a message by its topic's type. Throws std::runtime_error naming the bag, the topic
  // and the type when no definition is known, or naming the field where the CDR data break.
  cdr::Value decode(const BagMessage& message) const;

 private:
  void open_file(std::size_t index);
  std::string path_;
  std::vector<std::string> files_;
  std::string storage_identifier_;
  std::vector<TopicInfo> topics_;
  cdr::MessageRegistry registry_;
  std::size_t current_ = 0;
  std::unique_ptr<Storage> storage_;
  std::vector<std::size_t> topic_map_;  // storage topic index -> topics_ index
};

}  // namespace perspecta::rosbag2
