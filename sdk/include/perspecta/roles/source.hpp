// Role: source. A node without inputs that emits a stream of items, one per tick, and then
// ends it: produce() emits the index-th item (0, 1, ...) or says the stream has ended, and the
// role ends the stream for the runtime (Context::end_of_stream) and keeps it ended. Recorded
// data read whole (demonstrations from a file, a known trajectory) is a stream of one item.
//
//   class Once : public perspecta::Source {
//     void setup(Spec& s) override { s.output<Trajectory>("trajectory", "..."); }
//     bool produce(Context& c, std::int64_t index) override {
//       if (index > 0) return false;
//       c.emit("trajectory", make_trajectory());
//       return true;
//     }
//   };
//
// Sensors (roles/sensor_driver.hpp) are the sources of RGB-D frames: a SensorDriver is a Source
// with its own role name and ports. A source of whatever a transport receives (dds.subscribe)
// may have nothing on a tick and still go on: produce() returns true without emitting.
// The conformance suite: perspecta/testing/conformance/source.hpp.
#pragma once

#include <cstdint>

#include "perspecta/node.hpp"

namespace perspecta {

class Source : public Node {
 public:
  static constexpr const char* kRole = "source";

  void process(Context& c) final {
    if (!ended_ && produce(c, items_)) {
      ++items_;
      return;
    }
    ended_ = true;
    c.end_of_stream();
  }

  // Items emitted so far.
  std::int64_t items() const { return items_; }
  bool ended() const { return ended_; }

 protected:
  // Emits item `index` of the stream on this tick's outputs and returns true, or returns false
  // (emitting nothing) when the stream has ended. Throw InvalidInput naming the file for bad data.
  virtual bool produce(Context& c, std::int64_t index) = 0;
  // Starts the stream again from item 0 (e.g. from open(), after reading the data).
  void restart_stream() {
    items_ = 0;
    ended_ = false;
  }

 private:
  std::int64_t items_ = 0;
  bool ended_ = false;
};

}  // namespace perspecta
