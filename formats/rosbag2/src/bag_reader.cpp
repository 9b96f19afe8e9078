#include "perspecta/rosbag2/bag_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_decoder.hpp"
#include "perspecta/data_text.hpp"

namespace fs = std::filesystem;

namespace perspecta::rosbag2 {

namespace {

bool is_storage_file(const fs::path& p) { return p.extension() == ".mcap" || p.extension() == ".db3"; }

}  // namespace

std::unique_ptr<Storage> open_storage(const std::string& path) {
  const fs::path p(path);
  if (p.extension() == ".mcap") return open_mcap_storage(path);
  if (p.extension() == ".db3") return open_db3_storage(path);
  throw std::runtime_error(path + ": not a bag storage file (expected .mcap or .db3)");
}

BagReader::BagReader(const std::string& path) : path_(path) {
  const fs::path p(path);
  if (fs::is_directory(p)) {
    const fs::path metadata = p / "metadata.yaml";
    if (fs::exists(metadata)) {
      YAML::Node info;
      try {
        info = YAML::LoadFile(metadata.string())["rosbag2_bagfile_information"];
      } catch (const YAML::Exception& e) {
        throw std::runtime_error(metadata.string() + ": " + e.what());
      }
      if (!info || !info["relative_file_paths"]) {
        throw std::runtime_error(metadata.string() +
                                 ": expected rosbag2_bagfile_information.relative_file_paths");
      }
      storage_identifier_ = info["storage_identifier"].as<std::string>("");
      for (const auto& f : info["relative_file_paths"]) {
        const fs::path file = p / f.as<std::string>();
        if (!fs::exists(file)) throw std::runtime_error(metadata.string() + ": lists " + file.string() + ", which does not exist");
        files_.push_back(file.string());
      }
    } else {
      for (const auto& e : fs::directory_iterator(p)) {
        if (is_storage_file(e.path())) files_.push_back(e.path().string());
      }
      std::sort(files_.begin(), files_.end());
    }
    if (files_.empty()) throw std::runtime_error(path + ": a folder without metadata.yaml, .mcap or .db3 files");
  } else if (fs::exists(p) && is_storage_file(p)) {
    files_.push_back(p.string());
  } else {
    throw std::runtime_error(path + ": no such bag (expected a bag folder, a .mcap or a .db3 file)");
  }
  if (storage_identifier_.empty()) storage_identifier_ = fs::path(files_[0]).extension() == ".db3" ? "sqlite3" : "mcap";
  // Topics and definitions of every file, so that a player can check its topics up front.
  for (const auto& f : files_) {
    const auto storage = open_storage(f);
    storage->add_definitions(registry_);
    for (const auto& t : storage->topics()) {
      if (std::none_of(topics_.begin(), topics_.end(), [&](const TopicInfo& x) { return x.name == t.name; })) {
        topics_.push_back(t);
      }
    }
  }
  for (const auto& t : topics_) {
    if (!registry_.has(t.type)) cdr::add_builtin_definition(registry_, t.type);
  }
  open_file(0);
}

BagReader::~BagReader() = default;

std::size_t BagReader::topic_index(const std::string& name) const {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].name == name) return i;
  }
  std::string have;
  for (const auto& t : topics_) have += (have.empty() ? "" : ", ") + escape_invalid_utf8(t.name);
  throw std::runtime_error(path_ + ": no topic '" + name + "' (the bag has: " + (have.empty() ? "none" : have) + ")");
}

void BagReader::open_file(std::size_t index) {
  current_ = index;
  storage_ = open_storage(files_[index]);
  topic_map_.clear();
  for (const auto& t : storage_->topics()) topic_map_.push_back(topic_index(t.name));
}

std::optional<BagMessage> BagReader::next() {
  while (true) {
    if (auto m = storage_->next()) {
      // An MCAP file may declare a channel late: map any topic index not seen yet.
      while (topic_map_.size() < storage_->topics().size()) {
        const auto& t = storage_->topics()[topic_map_.size()];
        if (std::none_of(topics_.begin(), topics_.end(), [&](const TopicInfo& x) { return x.name == t.name; })) {
          topics_.push_back(t);
        }
        topic_map_.push_back(topic_index(t.name));
      }
      m->topic = topic_map_.at(m->topic);
      return m;
    }
    if (current_ + 1 >= files_.size()) return std::nullopt;
    open_file(current_ + 1);
  }
}

cdr::Value BagReader::decode(const BagMessage& message) const {
  const TopicInfo& topic = topics_.at(message.topic);
  if (!registry_.has(topic.type)) {
    throw std::runtime_error(path_ + ": topic '" + escape_invalid_utf8(topic.name) + "' has type '" +
                             escape_invalid_utf8(topic.type) +
                             "', which has no message definition in the bag and none built in");
  }
  if (topic.serialization_format != "cdr") {
    throw std::runtime_error(path_ + ": topic '" + escape_invalid_utf8(topic.name) + "' is serialised as '" +
                             escape_invalid_utf8(topic.serialization_format) + "', expected cdr");
  }
  try {
    return cdr::decode_cdr(registry_, topic.type, message.data.data(), message.data.size());
  } catch (const std::exception& e) {
    throw std::runtime_error(path_ + ": topic '" + escape_invalid_utf8(topic.name) + "' at " + std::to_string(message.log_time) +
                             " ns: " + e.what());
  }
}

}  // namespace perspecta::rosbag2
