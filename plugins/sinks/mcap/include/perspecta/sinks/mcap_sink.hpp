// sink.mcap: writes a run into one MCAP file Foxglove opens as it is (node class; the plugin
// export is in node.cpp so that tests can drive the class directly).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "perspecta/mcap/writer.hpp"
#include "perspecta/node.hpp"
#include "perspecta/sinks/foxglove_json.hpp"

namespace perspecta::sinks {

class McapSink : public Node {
 public:
  static constexpr const char* kRole = "sink";

  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;
  void close() override;

  // Topic -> Foxglove schema name of every channel written so far.
  const std::map<std::string, std::string>& channels() const { return schema_of_topic_; }

 private:
  void write_text(const std::string& topic, const std::string& schema, const std::string& text, double stamp);

  std::string path_, compression_;
  int chunk_kb_ = 1024;
  std::filesystem::path file_;
  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, std::uint16_t> channel_of_topic_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<std::string, std::string> schema_of_topic_;
  std::uint32_t sequence_ = 0;
  std::int64_t ticks_ = 0;
};

}  // namespace perspecta::sinks
