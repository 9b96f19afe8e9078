// The writing end of a bridge: one DDS writer per part of a message type, plus the
// tick companion topic when the bridge joins two parts of a split graph.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/qos.hpp"

struct dds_statistics;

namespace perspecta::dds {

// What Cyclone's reliability protocol cost the writers of a bridge so far (its writer
// statistics, summed over the message's parts): how often and how long dds_write blocked
// because the writer history held more unacknowledged bytes than its high watermark, and
// what was sent again on a reader's request.
struct WriterFlow {
  std::uint64_t throttled = 0;       // writes that waited for acknowledgements
  double throttled_s = 0;            // their total wait
  std::uint64_t retransmitted_bytes = 0;
};

class BridgeWriter {
 public:
  // `topic` is the ROS 2 name ("/camera"); throws InvalidInput naming it for a bad name.
  BridgeWriter(std::shared_ptr<Participant> p, const Codec& codec, const std::string& topic, const QosSettings& q,
               bool ticks);
  ~BridgeWriter();

  // Blocks until `count` readers matched every required part (InvalidInput naming the topic after
  // `timeout_s`), then up to 0.5 s more for the optional parts and the tick topic to match too.
  void wait_for_readers(int count, double timeout_s);
  void write(const Message& m, const EncodeOptions& o, std::int64_t tick, bool finishing);
  // The end of the stream (tick mode), then waits until readers acknowledged everything.
  void finish(double timeout_s);
  const std::string& topic() const { return topic_; }
  std::int64_t written() const { return written_; }
  WriterFlow flow() const;

 private:
  std::shared_ptr<Participant> participant_;
  const Codec& codec_;
  std::string topic_;
  std::vector<dds_entity_t> topics_, writers_;
  std::vector<dds_statistics*> stats_;   // one per writer of writers_ (null: none offered)
  dds_entity_t tick_topic_ = 0, tick_writer_ = 0;
  std::int64_t written_ = 0;
};

}  // namespace perspecta::dds
