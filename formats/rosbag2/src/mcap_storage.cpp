#include <map>

#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/summary_reader.hpp"
#include "perspecta/rosbag2/storage.hpp"

namespace perspecta::rosbag2 {
namespace {

// MCAP storage (rosbag2_storage_mcap): channels are topics, schemas carry ros2msg definitions.
class McapStorage final : public Storage {
 public:
  explicit McapStorage(const std::string& path) : path_(path), reader_(path) { scan_declarations(); }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  void add_definitions(cdr::MessageRegistry& registry) const override {
    for (const auto& [id, schema] : schemas_) {
      if (schema.encoding != "ros2msg") continue;
      registry.add_definition(schema.name, std::string(schema.data.begin(), schema.data.end()));
    }
  }

  std::optional<BagMessage> next() override {
    while (auto r = reader_.next()) {
      if (auto* s = std::get_if<mcap::Schema>(&r->record)) {
        schemas_[s->id] = *s;
      } else if (auto* c = std::get_if<mcap::Channel>(&r->record)) {
        add_channel(*c);
      } else if (auto* m = std::get_if<mcap::Message>(&r->record)) {
        const auto it = topic_of_channel_.find(m->channel_id);
        if (it == topic_of_channel_.end()) {
          throw mcap::McapError(path_, r->offset, "Message on channel " + std::to_string(m->channel_id) +
                                                      " before that channel's Channel record");
        }
        BagMessage out;
        out.topic = it->second;
        out.log_time = m->log_time;
        out.data = std::move(m->data);
        return out;
      }
    }
    return std::nullopt;
  }

 private:
  // Topics and definitions up front (a player must know them before the first message): from
  // the summary when the file has one, else by a scan of the whole file.
  void scan_declarations() {
    if (const auto summary = mcap::read_summary(path_); summary && !summary->channels.empty()) {
      schemas_ = summary->schemas;
      for (const auto& [id, c] : summary->channels) add_channel(c);
      return;
    }
    mcap::StreamReader scan(path_);
    while (auto r = scan.next()) {
      if (auto* s = std::get_if<mcap::Schema>(&r->record)) schemas_[s->id] = *s;
      if (auto* c = std::get_if<mcap::Channel>(&r->record)) add_channel(*c);
    }
  }

  void add_channel(const mcap::Channel& c) {
    if (topic_of_channel_.count(c.id)) return;
    std::string type;
    if (const auto s = schemas_.find(c.schema_id); s != schemas_.end()) type = s->second.name;
    for (std::size_t i = 0; i < topics_.size(); ++i) {
      if (topics_[i].name == c.topic) {
        topic_of_channel_[c.id] = i;
        return;
      }
    }
    topics_.push_back({c.topic, type, c.message_encoding, 0});
    topic_of_channel_[c.id] = topics_.size() - 1;
  }

  std::string path_;
  mcap::StreamReader reader_;
  std::map<std::uint16_t, mcap::Schema> schemas_;
  std::map<std::uint16_t, std::size_t> topic_of_channel_;
  std::vector<TopicInfo> topics_;
};

}  // namespace

std::unique_ptr<Storage> open_mcap_storage(const std::string& path) { return std::make_unique<McapStorage>(path); }

}  // namespace perspecta::rosbag2
