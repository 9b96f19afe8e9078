// sink.json: every message it receives as one JSON line (Message::to_json), either in
// one file of {"tick", "port", "type", "message"} records or in one file per port.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/roles/sink.hpp"

namespace perspecta::sinks {

// The input ports sink.json declares (all optional, any message type), in record order; the
// parameter `ports` names more, which follow in its order.
const std::vector<std::string>& json_sink_ports();

// One JSON line: {"tick":N,"port":"p","type":"perspecta.X","message":{...}} (keys in this
// order; the message's own keys sorted; numbers as Message::to_json gives them).
std::string json_record(std::int64_t tick, const std::string& port, const Message& m, bool with_port = true);

class JsonSink : public Sink {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;
  void close() override;

 private:
  std::ofstream& stream_for(const std::string& port);

  // The parameters, bound in setup (their defaults are the declarations).
  std::string layout_;
  std::vector<std::string> ports_;
  std::filesystem::path folder_, combined_file_;
  std::ofstream combined_;
  std::map<std::string, std::ofstream> per_port_;
  std::int64_t records_ = 0;
};

}  // namespace perspecta::sinks
