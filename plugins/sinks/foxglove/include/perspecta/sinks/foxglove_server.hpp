// A server of the Foxglove WebSocket protocol (subprotocol "foxglove.websocket.v1",
// https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md) on Boost.Beast, for a live
// view of a running graph. Beast and Asio stay inside foxglove_server.cpp.
//
// One I/O thread serves every client. The graph's thread only queues: publish() never blocks.
// Each client has a bounded queue of message-data frames; when it is full the oldest frame is
// dropped for that client alone (counted in its ClientStats). Control messages (serverInfo,
// advertise, status) are never dropped.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace perspecta::sinks {

class FoxgloveServer {
 public:
  struct Options {
    std::string address = "0.0.0.0";
    int port = 8765;              // 0: an ephemeral port (see port())
    std::size_t queue_limit = 8;  // message-data frames waiting per client (plus the one being sent)
    std::string name = "perspecta";
  };
  struct ClientStats {
    std::uint32_t id = 0;  // 1, 2, ... in order of connection
    std::string remote;    // address:port of the client
    std::uint64_t sent = 0, dropped = 0;
    std::size_t subscriptions = 0;  // channels subscribed now
    bool connected = false;
  };

  // Binds and listens, then starts the I/O thread. Throws std::runtime_error naming the
  // address and port when it cannot listen (e.g. the port is in use).
  explicit FoxgloveServer(Options options);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const;  // the bound port

  // A new channel, advertised to every connected client now and to later ones on connect.
  std::uint32_t add_channel(const std::string& topic, const std::string& encoding, const std::string& schema_name,
                            const std::string& schema, const std::string& schema_encoding);
  // True when some client is subscribed to the channel (so its message is worth encoding).
  bool subscribed(std::uint32_t channel) const;
  // Queues a message-data frame (opcode 0x01, subscription id, log time) for every client
  // subscribed to the channel. Never blocks.
  void publish(std::uint32_t channel, std::uint64_t log_time_ns, std::shared_ptr<const std::string> payload);
  // Waits until one client is subscribed to every channel listed (true) or the timeout.
  bool wait_for_subscriptions(const std::vector<std::uint32_t>& channels, std::chrono::milliseconds timeout) const;

  // Every client since the start (disconnected ones too), in order of connection.
  std::vector<ClientStats> clients() const;
  // What the I/O thread has to say (connections, malformed client messages) since the last call.
  std::vector<std::string> take_log();

  // Closes every connection (a close frame where the client still reads, else the socket,
  // within about two seconds) and joins the I/O thread. Idempotent.
  void stop();

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace perspecta::sinks
