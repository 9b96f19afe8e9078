#include "perspecta/sinks/json_sink.hpp"

#include <nlohmann/json.hpp>

#include "perspecta/errors.hpp"

namespace perspecta::sinks {
namespace fs = std::filesystem;

const std::vector<std::string>& json_sink_ports() {
  static const std::vector<std::string> ports{
      "frame", "cloud", "heads", "skeleton",   "objects",        "visibility", "sides", "perception",
      "truth", "track", "pose",  "trajectory", "demonstrations", "metrics",    "image", "images",
      "in",    "in2",   "in3",   "in4"};
  return ports;
}

std::string json_record(std::int64_t tick, const std::string& port, const Message& m, bool with_port) {
  nlohmann::json body;
  m.to_json(body);
  // Hand-assembled so that the record keys keep this order; dump() is locale-free and
  // prints each double the same way every time.
  std::string line = "{\"tick\":" + std::to_string(tick);
  if (with_port) line += ",\"port\":" + nlohmann::json(port).dump();
  line += ",\"type\":" + nlohmann::json(std::string(m.type_name())).dump();
  line += ",\"message\":" + body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "}";
  return line;
}

void JsonSink::setup(Spec& s) {
  s.describe(
      "Writes every message it receives as one JSON line (the message's to_json). layout: combined = one file "
      "(records.jsonl, or `path`) of {\"tick\", \"port\", \"type\", \"message\"} lines in port order within a "
      "tick; per_port = one <port>.jsonl per connected port (in the folder `path`) of {\"tick\", \"type\", "
      "\"message\"} lines. Output bytes depend only on the messages. Inputs of any other name: list them in "
      "`ports`.");
  for (const auto& p : json_sink_ports()) s.optional_input<AnyMessage>(p, "any message, written as it arrives");
  s.param(layout_, "layout", "combined (one file) or per_port (one file per input port)", "combined")
      .choices({"combined", "per_port"});
  declare_output_path(s, "output file (combined) or folder (per_port); default: records.jsonl / the node's run folder");
  s.param(ports_, "ports",
          "more input ports, by name (optional, any message type), after the ports above in record order; e.g. "
          "[left, right]",
          std::vector<std::string>{})
      .input_ports();
}

void JsonSink::open(Context& c) {
  close();
  records_ = 0;
  if (layout_ == "combined") {
    combined_file_ = output_file(c, "records.jsonl");
    combined_.open(combined_file_, std::ios::binary | std::ios::trunc);
    if (!combined_) throw InvalidInput(c.node_name() + ": cannot write " + combined_file_.string());
  } else {
    folder_ = output_folder(c);
  }
}

std::ofstream& JsonSink::stream_for(const std::string& port) {
  if (layout_ == "combined") return combined_;
  auto it = per_port_.find(port);
  if (it == per_port_.end()) {
    const fs::path f = folder_ / (port + ".jsonl");
    it = per_port_.emplace(port, std::ofstream(f, std::ios::binary | std::ios::trunc)).first;
    if (!it->second) throw InvalidInput("sink.json: cannot write " + f.string());
  }
  return it->second;
}

void JsonSink::process(Context& c) {
  for (const auto& slot : c.inputs()) {
    if (!slot.message) continue;
    std::ofstream& out = stream_for(slot.name);
    out << json_record(c.tick(), slot.name, *slot.message, layout_ == "combined") << '\n';
    if (!out) throw RuntimeFailure(c.node_name() + ": write failed for port '" + slot.name + "'");
    ++records_;
  }
  // Flushed every tick so that a run that fails later still leaves readable records.
  if (combined_.is_open()) combined_.flush();
  for (auto& [p, s] : per_port_) s.flush();
}

void JsonSink::finish(Context&) { close(); }

void JsonSink::close() {
  if (combined_.is_open()) combined_.close();
  for (auto& [p, s] : per_port_) s.close();
  per_port_.clear();
}

}  // namespace perspecta::sinks
