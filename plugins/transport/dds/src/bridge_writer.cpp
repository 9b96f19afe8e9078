#include "perspecta/dds/bridge_writer.hpp"

#include <chrono>
#include <thread>

#include <dds/ddsc/dds_statistics.h>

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
    stats_.push_back(dds_create_statistics(w));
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
  for (dds_statistics* st : stats_) dds_delete_statistics(st);
  for (dds_entity_t w : writers_) dds_delete(w);
  for (dds_entity_t t : topics_) dds_delete(t);
  if (tick_writer_) dds_delete(tick_writer_);
  if (tick_topic_) dds_delete(tick_topic_);
}

WriterFlow BridgeWriter::flow() const {
  WriterFlow f;
  auto value = [](const dds_statistics* st, const char* name) -> std::uint64_t {
    const dds_stat_keyvalue* kv = dds_lookup_statistic(st, name);
    if (!kv) return 0;
    return kv->kind == DDS_STAT_KIND_UINT32 ? kv->u.u32 : kv->u.u64;
  };
  for (dds_statistics* st : stats_) {
    if (!st || dds_refresh_statistics(st) != DDS_RETCODE_OK) continue;
    f.throttled += value(st, "throttle_count");
    f.throttled_s += double(value(st, "time_throttle")) * 1e-9;
    f.retransmitted_bytes += value(st, "rexmit_bytes");
  }
  return f;
}

void BridgeWriter::wait_for_readers(int count, double timeout_s) {
  if (count <= 0) return;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  // Readers are counted on the parts a subscriber must take (the ROS 2 message itself). A ROS 2
  // node (another vendor, rclcpp) subscribes to those alone, never to perspecta's optional extras
  // (frame_info, TF) or the tick topic, so waiting for every writer would wait for ever on it.
  std::vector<dds_entity_t> required, optional;
  for (std::size_t i = 0; i < writers_.size(); ++i)
    (codec_.parts()[i].required ? required : optional).push_back(writers_[i]);
  if (tick_writer_) optional.push_back(tick_writer_);
  const auto least_matched = [&](const std::vector<dds_entity_t>& ws) {
    int least = count;
    for (dds_entity_t w : ws) {
      dds_publication_matched_status_t st;
      check(dds_get_publication_matched_status(w, &st), "topic '" + topic_ + "'");
      least = std::min(least, int(st.current_count));
    }
    return least;
  };
  for (;;) {
    const int least = least_matched(required);
    if (least >= count) break;
    if (Clock::now() > deadline)
      throw InvalidInput("topic '" + topic_ + "': " + std::to_string(least) + " of " + std::to_string(count) +
                         " expected subscribers after " + std::to_string(timeout_s) +
                         " s (is the other process running, on the same DDS domain and network?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // A perspecta subscriber takes the extras too and discovers them in the same exchange: give
  // their writers a moment to match so that the first frame keeps its extras; a ROS 2 peer
  // never matches them, which is not an error.
  const Clock::time_point grace = std::min(deadline, Clock::time_point(Clock::now() + std::chrono::milliseconds(500)));
  while (!optional.empty() && least_matched(optional) < count && Clock::now() < grace)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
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
