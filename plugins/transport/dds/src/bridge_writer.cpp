#include "perspecta/dds/bridge_writer.hpp"

#include <chrono>
#include <thread>

#include "perspecta/dds/ros_names.hpp"
#include "perspecta/errors.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

BridgeWriter::BridgeWriter(std::shared_ptr<Participant> p, const Codec& codec, const std::string& topic,
                           const QosSettings& q, bool ticks)
    : participant_(std::move(p)), codec_(codec), topic_(topic) {
  Qos qos(q, Qos::End::writer);
  for (const Part& part : codec.parts()) {
    const std::string name = ros_topic_to_dds(topic + part.suffix, "dds.publish");
    const dds_entity_t t = dds_create_topic(participant_->handle(), part.descriptor, name.c_str(), nullptr, nullptr);
    check(t, "topic '" + topic + part.suffix + "' (" + part.ros_type + ")");
    const dds_entity_t w = dds_create_writer(participant_->handle(), t, qos.get(), nullptr);
    check(w, "topic '" + topic + part.suffix + "': writer");
    topics_.push_back(t);
    writers_.push_back(w);
  }
  if (ticks) {
    QosSettings tq = q;
    tq.reliable = true;
    tq.depth = 0;
    Qos tick_qos(tq, Qos::End::writer);
    const std::string name = ros_topic_to_dds(topic + "/tick", "dds.publish");
    tick_topic_ = dds_create_topic(participant_->handle(), &perspecta_msgs_msg_dds__Tick__desc, name.c_str(), nullptr, nullptr);
    check(tick_topic_, "topic '" + topic + "/tick'");
    tick_writer_ = dds_create_writer(participant_->handle(), tick_topic_, tick_qos.get(), nullptr);
    check(tick_writer_, "topic '" + topic + "/tick': writer");
  }
}

BridgeWriter::~BridgeWriter() {
  for (dds_entity_t w : writers_) dds_delete(w);
  for (dds_entity_t t : topics_) dds_delete(t);
  if (tick_writer_) dds_delete(tick_writer_);
  if (tick_topic_) dds_delete(tick_topic_);
}

void BridgeWriter::wait_for_readers(int count, double timeout_s) {
  if (count <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<dds_entity_t> all = writers_;
  if (tick_writer_) all.push_back(tick_writer_);
  for (;;) {
    int least = count;
    for (dds_entity_t w : all) {
      dds_publication_matched_status_t st;
      check(dds_get_publication_matched_status(w, &st), "topic '" + topic_ + "'");
      least = std::min(least, int(st.current_count));
    }
    if (least >= count) return;
    if (std::chrono::steady_clock::now() > deadline)
      throw InvalidInput("topic '" + topic_ + "': " + std::to_string(least) + " of " + std::to_string(count) +
                         " expected subscribers after " + std::to_string(timeout_s) +
                         " s (is the other process running, on the same DDS domain and network?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void BridgeWriter::write(const Message& m, const EncodeOptions& o, std::int64_t tick, bool finishing) {
  codec_.encode(m, o, [&](std::size_t part, const void* sample) {
    check(dds_write(writers_[part], sample), "topic '" + topic_ + codec_.parts()[part].suffix + "': write");
  });
  if (tick_writer_) {
    perspecta_msgs_msg_dds__Tick_ t{tick, finishing, false};
    check(dds_write(tick_writer_, &t), "topic '" + topic_ + "/tick': write");
  }
  ++written_;
}

void BridgeWriter::finish(double timeout_s) {
  if (tick_writer_) {
    perspecta_msgs_msg_dds__Tick_ t{-1, false, true};
    check(dds_write(tick_writer_, &t), "topic '" + topic_ + "/tick': write");
  }
  // Let reliable readers get everything before the writers go away.
  const dds_duration_t d = dds_duration_t(timeout_s * 1e9);
  for (dds_entity_t w : writers_) dds_wait_for_acks(w, d);
  if (tick_writer_) dds_wait_for_acks(tick_writer_, d);
}

}  // namespace perspecta::dds
