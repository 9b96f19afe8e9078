#include "conformance_json.hpp"

#include <type_traits>

#include "perspecta/mcap/stream_reader.hpp"

namespace perspecta::mcap::testing {
namespace {

using nlohmann::json;

json bytes(const Bytes& b) {
  json a = json::array();
  for (auto v : b) a.push_back(std::to_string(v));
  return a;
}
template <class K>
json map(const std::map<K, std::string>& m) {
  json o = json::object();
  for (const auto& [k, v] : m) o[std::string(k)] = v;
  return o;
}
json map(const std::map<std::uint16_t, std::uint64_t>& m) {
  json o = json::object();
  for (const auto& [k, v] : m) o[std::to_string(k)] = std::to_string(v);
  return o;
}
template <class T>
std::string num(T v) {
  return std::to_string(v);
}
// nlohmann objects keep their keys sorted: the suite's order of fields.
json rec(const char* type, const json& fields) {
  json pairs = json::array();
  for (auto it = fields.begin(); it != fields.end(); ++it) pairs.push_back(json::array({it.key(), it.value()}));
  return json{{"type", type}, {"fields", pairs}};
}

Bytes bytes_of(const json& a) {
  Bytes b;
  for (const auto& v : a) b.push_back(static_cast<std::uint8_t>(std::stoul(v.get<std::string>())));
  return b;
}
std::map<std::string, std::string> strings_of(const json& o) {
  std::map<std::string, std::string> m;
  for (auto it = o.begin(); it != o.end(); ++it) m[it.key()] = it.value().get<std::string>();
  return m;
}
std::uint64_t u64_of(const json& v) { return std::stoull(v.get<std::string>()); }

}  // namespace

nlohmann::json to_conformance_json(const Record& record) {
  return std::visit(
      [](const auto& r) -> json {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Header>) {
          return rec("Header", {{"library", r.library}, {"profile", r.profile}});
        } else if constexpr (std::is_same_v<T, Footer>) {
          return rec("Footer", {{"summary_crc", num(r.summary_crc)}, {"summary_offset_start", num(r.summary_offset_start)},
                                {"summary_start", num(r.summary_start)}});
        } else if constexpr (std::is_same_v<T, Schema>) {
          return rec("Schema", {{"data", bytes(r.data)}, {"encoding", r.encoding}, {"id", num(r.id)}, {"name", r.name}});
        } else if constexpr (std::is_same_v<T, Channel>) {
          return rec("Channel", {{"id", num(r.id)}, {"message_encoding", r.message_encoding}, {"metadata", map(r.metadata)},
                                 {"schema_id", num(r.schema_id)}, {"topic", r.topic}});
        } else if constexpr (std::is_same_v<T, Message>) {
          return rec("Message", {{"channel_id", num(r.channel_id)}, {"data", bytes(r.data)}, {"log_time", num(r.log_time)},
                                 {"publish_time", num(r.publish_time)}, {"sequence", num(r.sequence)}});
        } else if constexpr (std::is_same_v<T, ChunkIndex>) {
          return rec("ChunkIndex", {{"chunk_length", num(r.chunk_length)}, {"chunk_start_offset", num(r.chunk_start_offset)},
                                    {"compressed_size", num(r.compressed_size)}, {"compression", r.compression},
                                    {"message_end_time", num(r.message_end_time)},
                                    {"message_index_length", num(r.message_index_length)},
                                    {"message_index_offsets", map(r.message_index_offsets)},
                                    {"message_start_time", num(r.message_start_time)},
                                    {"uncompressed_size", num(r.uncompressed_size)}});
        } else if constexpr (std::is_same_v<T, Attachment>) {
          return rec("Attachment", {{"create_time", num(r.create_time)}, {"data", bytes(r.data)}, {"log_time", num(r.log_time)},
                                    {"media_type", r.media_type}, {"name", r.name}});
        } else if constexpr (std::is_same_v<T, AttachmentIndex>) {
          return rec("AttachmentIndex", {{"create_time", num(r.create_time)}, {"data_size", num(r.data_size)},
                                         {"length", num(r.length)}, {"log_time", num(r.log_time)},
                                         {"media_type", r.media_type}, {"name", r.name}, {"offset", num(r.offset)}});
        } else if constexpr (std::is_same_v<T, Statistics>) {
          return rec("Statistics", {{"attachment_count", num(r.attachment_count)}, {"channel_count", num(r.channel_count)},
                                    {"channel_message_counts", map(r.channel_message_counts)},
                                    {"chunk_count", num(r.chunk_count)}, {"message_count", num(r.message_count)},
                                    {"message_end_time", num(r.message_end_time)},
                                    {"message_start_time", num(r.message_start_time)},
                                    {"metadata_count", num(r.metadata_count)}, {"schema_count", num(r.schema_count)}});
        } else if constexpr (std::is_same_v<T, Metadata>) {
          return rec("Metadata", {{"metadata", map(r.metadata)}, {"name", r.name}});
        } else if constexpr (std::is_same_v<T, MetadataIndex>) {
          return rec("MetadataIndex", {{"length", num(r.length)}, {"name", r.name}, {"offset", num(r.offset)}});
        } else if constexpr (std::is_same_v<T, SummaryOffset>) {
          return rec("SummaryOffset", {{"group_length", num(r.group_length)}, {"group_opcode", num(r.group_opcode)},
                                       {"group_start", num(r.group_start)}});
        } else if constexpr (std::is_same_v<T, DataEnd>) {
          return rec("DataEnd", {{"data_section_crc", num(r.data_section_crc)}});
        } else {
          return nullptr;  // Chunk, MessageIndex, unknown records: not in the suite's lists
        }
      },
      record);
}

nlohmann::json read_conformance_list(const std::string& path) {
  StreamReader reader(path);
  json records = json::array();
  while (auto r = reader.next()) {
    json j = to_conformance_json(r->record);
    if (!j.is_null()) records.push_back(std::move(j));
  }
  return json{{"records", records}};
}

std::set<std::string> features_of(const std::string& name) {
  std::set<std::string> features;
  std::string stem = name.substr(0, name.rfind('.'));
  std::size_t dash = stem.find('-');
  while (dash != std::string::npos) {
    const std::size_t next = stem.find('-', dash + 1);
    features.insert(stem.substr(dash + 1, next == std::string::npos ? std::string::npos : next - dash - 1));
    dash = next;
  }
  return features;
}

void write_conformance_list(const json& records, const std::set<std::string>& f, const std::string& path,
                            const std::string& compression) {
  WriterOptions o;
  o.use_chunks = f.count("ch");
  o.use_message_index = f.count("mx");
  o.use_statistics = f.count("st");
  o.repeat_schemas = f.count("rsh");
  o.repeat_channels = f.count("rch");
  o.use_attachment_index = f.count("ax");
  o.use_metadata_index = f.count("mdx");
  o.use_chunk_index = f.count("chx");
  o.use_summary_offsets = f.count("sum");
  o.pad_records = f.count("pad");
  o.compression = compression;
  std::unique_ptr<Writer> writer;
  for (const auto& r : records) {
    const std::string type = r["type"];
    std::map<std::string, json> fields;
    for (const auto& kv : r["fields"]) fields[kv[0].get<std::string>()] = kv[1];
    if (type == "Header") {
      writer = std::make_unique<Writer>(path, Header{fields["profile"], fields["library"]}, o);
    } else if (type == "Schema") {
      writer->add_schema({static_cast<std::uint16_t>(u64_of(fields["id"])), fields["name"], fields["encoding"],
                          bytes_of(fields["data"])});
    } else if (type == "Channel") {
      writer->add_channel({static_cast<std::uint16_t>(u64_of(fields["id"])),
                           static_cast<std::uint16_t>(u64_of(fields["schema_id"])), fields["topic"],
                           fields["message_encoding"], strings_of(fields["metadata"])});
    } else if (type == "Message") {
      writer->add_message({static_cast<std::uint16_t>(u64_of(fields["channel_id"])),
                           static_cast<std::uint32_t>(u64_of(fields["sequence"])), u64_of(fields["log_time"]),
                           u64_of(fields["publish_time"]), bytes_of(fields["data"])});
    } else if (type == "Attachment") {
      Attachment a;
      a.log_time = u64_of(fields["log_time"]);
      a.create_time = u64_of(fields["create_time"]);
      a.name = fields["name"];
      a.media_type = fields["media_type"];
      a.data = bytes_of(fields["data"]);
      writer->add_attachment(a);
    } else if (type == "Metadata") {
      writer->add_metadata({fields["name"], strings_of(fields["metadata"])});
    } else if (type == "DataEnd") {
      writer->close();
      return;  // the rest is the writer's summary
    }
  }
}

}  // namespace perspecta::mcap::testing
