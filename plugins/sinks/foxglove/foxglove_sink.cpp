#include "perspecta/sinks/foxglove_sink.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "perspecta/errors.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"

namespace perspecta::sinks {

void FoxgloveSink::setup(Spec& s) {
  s.describe(
      "Serves a running graph live over the Foxglove WebSocket protocol (foxglove.websocket.v1): open "
      "ws://<host>:<port> in Foxglove. The channels are those of sink.mcap (colour and depth as "
      "foxglove.RawImage, calibration, the frames as foxglove.FrameTransforms, the cloud, heads, objects and "
      "lines of sight as foxglove.SceneUpdate, rendered views, P and metrics), JSON-encoded with their JSON "
      "schemas, advertised as they first appear. Only channels a client subscribed to are encoded. A client "
      "that reads too slowly loses the oldest frames of its own bounded queue, counted in `stats`; the graph "
      "never waits for a client (unless `wait_for` asks it to, once, before the first tick is sent). See "
      "docs/foxglove.md.");
  declare_foxglove_inputs(s);
  s.output(kStats);
  // The server's options, bound in place (their defaults are FoxgloveServer::Options').
  FoxgloveServer::Options& o = server_options_;
  const FoxgloveServer::Options d;
  s.param(o.port, "port",
          "TCP port to serve on (0: any free port; the bound one is logged, in `stats` and in port_file)", d.port)
      .range(0, 65535);
  s.param(o.address, "address", "address to listen on (0.0.0.0: every interface; 127.0.0.1: this machine only)",
          d.address);
  s.param(queue_, "queue", "message frames waiting per client; when full, that client's oldest frame is dropped",
          int(d.queue_limit))   // (an int here: the options hold a size_t)
      .range(1, 100000);
  s.param(port_file_, "port_file", "file the bound port is written to when the server listens (empty: none)", "")
      .output_path();
  s.param(wait_for_, "wait_for",
          "topics a client must have subscribed to before the first tick is sent (empty: never wait)",
          std::vector<std::string>{});
  s.param(wait_timeout_s_, "wait_timeout_s", "longest wait for the `wait_for` subscriptions; then the run goes on",
          30.0)
      .range(0, 86400);
}

void FoxgloveSink::open(Context& c) {
  close();
  FoxgloveServer::Options o = options();
  o.name = "perspecta " + c.node_name();
  try {
    server_ = std::make_unique<FoxgloveServer>(o);
  } catch (const std::exception& e) {
    throw InvalidInput(c.node_name() + ": " + e.what());
  }
  bound_port_ = server_->port();
  if (!port_file_.empty()) {
    const std::filesystem::path file(port_file_);
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    // Written whole, then renamed: a reader polling for the file never sees a partial port.
    const std::filesystem::path part = file.string() + ".part";
    std::ofstream(part) << bound_port_ << "\n";
    std::filesystem::rename(part, file, ec);
    if (ec) throw InvalidInput(c.node_name() + ": cannot write port_file " + file.string() + ": " + ec.message());
  }
  c.log("sink.foxglove: serving Foxglove WebSocket on ws://" + o.address + ":" + std::to_string(bound_port_));
  channel_of_topic_.clear();
  final_clients_.clear();
  ticks_ = 0;
}

FoxgloveServer::Options FoxgloveSink::options() const {
  FoxgloveServer::Options o = server_options_;
  o.queue_limit = static_cast<std::size_t>(queue_);
  return o;
}

void FoxgloveSink::drain_log(Context& c) {
  if (!server_) return;
  for (const auto& line : server_->take_log()) c.log(line);
}

Metrics FoxgloveSink::stats(std::int64_t index) const {
  Metrics m;
  m.index = index;
  const auto clients = server_ ? server_->clients() : final_clients_;
  std::uint64_t sent = 0, dropped = 0;
  int connected = 0;
  for (const auto& k : clients) {
    sent += k.sent;
    dropped += k.dropped;
    connected += k.connected;
  }
  m.set("port", bound_port_);
  m.set("clients", connected);
  m.set("sent", double(sent));
  m.set("dropped", double(dropped));
  for (const auto& k : clients) {
    const std::string id = "client" + std::to_string(k.id);
    m.set(id + ".sent", double(k.sent));
    m.set(id + ".dropped", double(k.dropped));
  }
  return m;
}

void FoxgloveSink::process(Context& c) {
  const FoxgloveTick t = foxglove_tick(c);
  const double stamp = foxglove_stamp(t, ticks_);
  const auto ns = static_cast<std::uint64_t>(std::max(0.0, stamp) * 1e9 + 0.5);
  const auto messages = foxglove_messages(t, stamp);
  std::vector<std::uint32_t> ids;
  for (const FoxgloveMessage& m : messages) {
    auto it = channel_of_topic_.find(m.topic);
    if (it == channel_of_topic_.end()) {
      const auto id = server_->add_channel(m.topic, "json", m.schema, channel_schema(m.schema), "jsonschema");
      it = channel_of_topic_.emplace(m.topic, id).first;
    }
    ids.push_back(it->second);
  }
  if (ticks_ == 0 && !wait_for_.empty()) {
    std::vector<std::uint32_t> wanted;
    for (const auto& topic : wait_for_) {
      const auto it = channel_of_topic_.find(topic);
      if (it == channel_of_topic_.end()) {
        std::string known;
        for (const auto& [name, id] : channel_of_topic_) known += (known.empty() ? "" : ", ") + name;
        throw InvalidInput(c.node_name() + ": params.wait_for: topic '" + topic +
                           "' is not a channel of this graph's first tick (channels: " + known + ")");
      }
      wanted.push_back(it->second);
    }
    std::ostringstream seconds;
    seconds << wait_timeout_s_ << " s";
    c.log("sink.foxglove: waiting up to " + seconds.str() + " for a client subscribed to the wait_for topics");
    const auto timeout = std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(wait_timeout_s_ * 1000)));
    if (!server_->wait_for_subscriptions(wanted, timeout)) {
      c.log("sink.foxglove: no client subscribed to the wait_for topics within " + seconds.str() + "; going on");
    }
  }
  for (std::size_t k = 0; k < messages.size(); ++k) {
    // Encoding a large message costs the graph's thread: only for channels someone watches.
    if (server_->subscribed(ids[k])) server_->publish(ids[k], ns, std::make_shared<const std::string>(messages[k].text()));
  }
  drain_log(c);
  c.emit(kStats, stats(ticks_));
  ++ticks_;
}

void FoxgloveSink::finish(Context& c) {
  if (server_) {
    server_->stop();
    final_clients_ = server_->clients();
    drain_log(c);
    server_.reset();
  }
  const Metrics m = stats(ticks_);
  std::string summary;
  for (const auto& k : final_clients_) {
    summary += " client" + std::to_string(k.id) + " (" + k.remote + "): " + std::to_string(k.sent) + " sent, " +
               std::to_string(k.dropped) + " dropped;";
  }
  c.log("sink.foxglove: stopped after " + std::to_string(ticks_) + " ticks on " +
        std::to_string(channel_of_topic_.size()) + " channels;" + (summary.empty() ? " no clients" : summary));
  c.emit(kStats, m);
}

void FoxgloveSink::close() {
  if (server_) server_->stop();
  server_.reset();
}

}  // namespace perspecta::sinks
