// sink.foxglove: a live view of a running graph over the Foxglove WebSocket protocol, with
// the channels of sink.mcap (node class; the plugin export is in node.cpp so that tests can
// drive the class directly).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/roles/sink.hpp"
#include "perspecta/ports.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_server.hpp"

namespace perspecta::sinks {

class FoxgloveSink : public Sink {
 public:
  static constexpr Out<Metrics> kStats{"stats", "the bound port, clients, and per client the frames sent and dropped"};

  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;
  void close() override;

  int bound_port() const { return server_ ? server_->port() : 0; }
  // The options the server is made with at open (its name aside): what the parameters bound.
  FoxgloveServer::Options options() const;

 private:
  void drain_log(Context& c);
  Metrics stats(std::int64_t index) const;

  // The parameters, bound in setup: the server's (their defaults are FoxgloveServer::Options')
  // and the sink's own (their defaults are the declarations).
  FoxgloveServer::Options server_options_;
  int queue_{};
  std::string port_file_;
  std::vector<std::string> wait_for_;
  double wait_timeout_s_{};
  std::unique_ptr<FoxgloveServer> server_;
  std::map<std::string, std::uint32_t> channel_of_topic_;
  std::int64_t ticks_ = 0;
  int bound_port_ = 0;
  std::vector<FoxgloveServer::ClientStats> final_clients_;
};

}  // namespace perspecta::sinks
