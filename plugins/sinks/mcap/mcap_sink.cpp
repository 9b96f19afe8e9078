#include "perspecta/sinks/mcap_sink.hpp"

#include <nlohmann/json.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"

namespace perspecta::sinks {

void McapSink::setup(Spec& s) {
  s.describe(
      "Writes a run into one MCAP file (chunked, lz4 or zstd, with message indexes and summary) that Foxglove "
      "opens as it is: colour and depth (foxglove.RawImage), calibration (foxglove.CameraCalibration), the "
      "frames W, R, K, K_optical and every H_j (foxglove.FrameTransforms), the cloud (foxglove.PointCloud), "
      "heads with gaze arrows, objects and lines of sight green / red (foxglove.SceneUpdate), each person's "
      "rendered view, P and metrics (JSON). See docs/foxglove.md.");
  declare_foxglove_inputs(s);
  s.param(path_, "path", "output file (default: run.mcap in the node's run folder)", "").output_path();
  s.param(compression_, "compression", "chunk compression", "zstd").choices({"zstd", "lz4", "none"});
  s.param(chunk_kb_, "chunk_kb", "uncompressed chunk size (KiB)", 1024).range(1, 1 << 20);
}

void McapSink::open(Context& c) {
  close();
  file_ = path_.empty() ? c.output_dir() / "run.mcap" : std::filesystem::path(path_);
  std::error_code ec;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), ec);
  mcap::WriterOptions o;
  o.compression = compression_ == "none" ? "" : compression_;
  o.chunk_size = std::uint64_t(chunk_kb_) * 1024;
  try {
    writer_ = std::make_unique<mcap::Writer>(file_.string(), mcap::Header{"", "perspecta sink.mcap"}, o);
  } catch (const std::exception& e) {
    throw InvalidInput(c.node_name() + ": " + e.what());
  }
  channel_of_topic_.clear();
  schema_ids_.clear();
  schema_of_topic_.clear();
  sequence_ = 0;
  ticks_ = 0;
}

void McapSink::write_text(const std::string& topic, const std::string& schema, const std::string& bytes, double stamp) {
  auto channel = channel_of_topic_.find(topic);
  if (channel == channel_of_topic_.end()) {
    auto schema_id = schema_ids_.find(schema);
    if (schema_id == schema_ids_.end()) {
      const auto id = static_cast<std::uint16_t>(schema_ids_.size() + 1);
      const std::string text = channel_schema(schema);
      writer_->add_schema({id, schema, "jsonschema", mcap::Bytes(text.begin(), text.end())});
      schema_id = schema_ids_.emplace(schema, id).first;
    }
    const auto id = static_cast<std::uint16_t>(channel_of_topic_.size() + 1);
    writer_->add_channel({id, schema_id->second, topic, "json", {}});
    channel = channel_of_topic_.emplace(topic, id).first;
    schema_of_topic_[topic] = schema;
  }
  const auto ns = static_cast<std::uint64_t>(std::max(0.0, stamp) * 1e9 + 0.5);
  writer_->add_message(channel->second, sequence_++, ns, ns, reinterpret_cast<const std::uint8_t*>(bytes.data()),
                       bytes.size());
}

void McapSink::process(Context& c) {
  const FoxgloveTick t = foxglove_tick(c);
  const double stamp = foxglove_stamp(t, ticks_++);
  for (const FoxgloveMessage& m : foxglove_messages(t, stamp)) write_text(m.topic, m.schema, m.text(), stamp);
}

void McapSink::finish(Context& c) {
  try {
    if (writer_) writer_->close();
  } catch (const std::exception& e) {
    throw RuntimeFailure(c.node_name() + ": " + e.what());
  }
  c.log("sink.mcap: wrote " + file_.string() + " (" + std::to_string(sequence_) + " messages on " +
        std::to_string(channel_of_topic_.size()) + " channels)");
}

void McapSink::close() { writer_.reset(); }

}  // namespace perspecta::sinks
