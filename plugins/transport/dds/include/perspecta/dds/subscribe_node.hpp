// dds.subscribe: a source emitting the messages of a DDS topic, one per tick, from ROS 2
// nodes (reassembled by header stamp) or from dds.publish in another perspecta process.
#pragma once

#include <cstdint>
#include <memory>

#include "perspecta/dds/bridge_params.hpp"
#include "perspecta/dds/bridge_reader.hpp"
#include "perspecta/roles/source.hpp"

namespace perspecta::dds {

// Role: source (roles/source.hpp), of messages of any type (the port `out` is typed "*").
class DdsSubscribe : public Source {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void finish(Context& c) override;
  void close() override;
  // Between open() and close() (null otherwise): for benchmarks and diagnostics.
  const BridgeReader* reader() const { return reader_.get(); }

 protected:
  // The next received message (none on a tick the publisher emitted nothing on, in tick mode);
  // false when the publisher ended the stream or left, or after `frames` messages.
  bool produce(Context& c, std::int64_t index) override;

 private:
  void emit(Context& c, const Received& r);

  BridgeParams p_;
  ReaderOptions ro_;
  bool report_loss_ = false;
  std::int64_t frames_ = 0;
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<BridgeReader> reader_;
  Context* ctx_ = nullptr;
  bool waited_ = false;
};

}  // namespace perspecta::dds
