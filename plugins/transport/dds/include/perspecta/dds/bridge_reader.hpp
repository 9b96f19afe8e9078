// The reading end of a bridge: one DDS reader per part, reassembling messages either by
// tick (the other part of a split graph) or by header stamp (ROS 2 peers).
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/owned_sample.hpp"
#include "perspecta/dds/qos.hpp"

namespace perspecta::dds {

struct ReaderOptions {
  bool ticks = false;                  // the other end is a perspecta bridge writing tick markers
  double wait_for_publisher_s = 10;    // no publisher matched by then: InvalidInput
  double match_tolerance_s = 0.0;      // stamp mode: parts whose stamps differ this little belong together
};

struct Received {
  MessagePtr message;                  // null: nothing for this tick (tick mode)
  bool end = false;                    // the stream ended (end marker, or the publisher left)
  bool finishing = false;              // tick mode: the message belongs to the finish tick
  std::string note;                    // why the stream ended
};

// When the parts of the last message were taken from Cyclone and when it was decoded
// (steady clock, seconds since its epoch, as std::chrono::steady_clock: comparable across
// processes of one machine). 0 for a part the message did not have.
struct Arrival {
  std::vector<double> taken_s;   // per part, in the codec's order
  double decoded_s = 0;
};

class BridgeReader {
 public:
  BridgeReader(std::shared_ptr<Participant> p, const Codec& codec, const std::string& topic, const QosSettings& q,
               ReaderOptions o);
  ~BridgeReader();

  // Waits for a publisher of every required part. Throws InvalidInput naming the topic for
  // no publisher, a publisher of another type on the same topic, or incompatible QoS.
  void wait_for_publisher();
  // Tick mode: the message of `tick` (null if the writer had none), or the end.
  // Stamp mode (`tick` ignored): the next complete message, or the end.
  Received next(std::int64_t tick, bool finishing);

  const std::string& topic() const { return topic_; }
  std::int64_t received() const { return received_; }
  std::int64_t lost() const { return lost_; }          // gaps in the messages' index
  std::int64_t dropped() const { return dropped_; }    // stamp mode: parts without partners
  // Images whose pixels Cyclone deserialised straight into the message's own storage (every
  // image of a stream but the first, whose size is not known before it arrives).
  std::int64_t zero_copy_images() const { return zero_copy_; }
  // Images deserialised into the storage of an earlier message the graph had let go of.
  std::int64_t recycled_images() const { return recycled_; }
  const Arrival& last_arrival() const { return arrival_; }

 private:
  struct PartReader {
    dds_entity_t topic = 0, reader = 0, condition = 0;
    std::deque<std::unique_ptr<OwnedSample>> queue;
    bool writer_left = false;          // an invalid sample said the writer is gone
    PixelSize last_pixel_size;         // of the part's last sample: the size the next one is primed for
    std::unique_ptr<OwnedSample> spare;   // primed, waiting for the next take to fill it
  };
  static constexpr std::size_t kNoPart = std::size_t(-1);
  // `index`: the part's index in the codec's parts, or kNoPart for the tick topic.
  void drain(PartReader& r, const Part& part, std::size_t index);
  // Moves the pixel storage of lent messages nobody else holds any more into pool_.
  void recycle();
  bool wait(std::chrono::milliseconds d);
  bool publisher_alive(std::size_t part) const;
  // A writer of the part (or the tick topic for parts_.size()) has matched this reader at some
  // time, even if it has left since.
  bool publisher_matched_once(std::size_t part) const;
  void check_discovery() const;
  Received tick_message(std::int64_t tick, bool finishing);
  Received stamped_message();
  MessagePtr decode_front(const std::vector<bool>& use);
  void count(const Message& m);

  std::shared_ptr<Participant> participant_;
  const Codec& codec_;
  std::string topic_;
  ReaderOptions opt_;
  QosSettings qos_;
  std::vector<PartReader> parts_;
  PartReader tick_;
  dds_entity_t waitset_ = 0, publications_ = 0;
  Arrival arrival_;
  // Pixel storage is recycled: a decoded message whose images took over their samples' pixels
  // is kept here (the last kLent of them) until the graph lets go of it, then its vectors
  // return to pool_ (per part) and the next samples are deserialised into them. Without this,
  // every frame allocated and zeroed 2 MB of fresh memory (page faults included) before the
  // take could fill it: a third of the subscriber's CPU time (perf, 2026-12-22).
  static constexpr std::size_t kLent = 4;
  std::deque<MessagePtr> lent_;
  std::vector<std::vector<PixelBuffer>> pool_;
  std::optional<std::pair<std::int64_t, bool>> pending_tick_;   // (tick, finishing)
  bool ever_matched_ = false, ended_ = false;
  std::int64_t received_ = 0, lost_ = 0, dropped_ = 0, last_index_ = -1, zero_copy_ = 0, recycled_ = 0;
};

}  // namespace perspecta::dds
