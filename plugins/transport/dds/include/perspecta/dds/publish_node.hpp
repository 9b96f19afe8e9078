// dds.publish: a sink writing every message of its input to a DDS topic, named and typed
// as ROS 2 does, so ROS 2 nodes and other perspecta processes can subscribe.
#pragma once

#include <chrono>
#include <memory>

#include "perspecta/dds/bridge_params.hpp"
#include "perspecta/dds/bridge_writer.hpp"
#include "perspecta/roles/sink.hpp"

namespace perspecta::dds {

class DdsPublish : public Sink {
 public:

  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void close() override;
  // Between open() and close() (null otherwise): for benchmarks and diagnostics.
  const BridgeWriter* writer() const { return writer_.get(); }

 private:
  BridgeParams p_;
  EncodeOptions enc_;
  int wait_for_subscribers_ = 0;
  double wait_for_subscribers_s_ = 10, max_rate_hz_ = 0;
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<BridgeWriter> writer_;
  std::chrono::steady_clock::time_point next_slot_{};
  Context* ctx_ = nullptr;
  bool waited_ = false;
};

}  // namespace perspecta::dds
