#include "perspecta/dds/bridge_reader.hpp"

#include <cstdlib>
#include <cstring>
#include <thread>

#include <dds/ddsi/ddsi_serdata.h>

#include "perspecta/dds/received_text.hpp"
#include "perspecta/dds/ros_names.hpp"
#include "perspecta/errors.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

namespace {

using Clock = std::chrono::steady_clock;

double clock_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

const char* policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_RELIABILITY_QOS_POLICY_ID: return "reliability (a best-effort writer cannot serve a reliable reader)";
    case DDS_DURABILITY_QOS_POLICY_ID: return "durability (a volatile writer cannot serve a transient-local reader)";
    case DDS_DEADLINE_QOS_POLICY_ID: return "deadline";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "liveliness (the writer's lease is longer than the reader asks for)";
    case DDS_HISTORY_QOS_POLICY_ID: return "history";
    default: return "a QoS policy";
  }
}

}  // namespace

OwnedSample::OwnedSample(const dds_topic_descriptor_t* d) : d_(d), p_(std::calloc(1, d->m_size)) {
  if (!p_) throw std::bad_alloc();
}
OwnedSample::~OwnedSample() { dds_sample_free(p_, d_, DDS_FREE_ALL); }

BridgeReader::BridgeReader(std::shared_ptr<Participant> p, const Codec& codec, const std::string& topic,
                           const QosSettings& q, ReaderOptions o)
    : participant_(std::move(p)), codec_(codec), topic_(topic), opt_(o), qos_(q) {
  const dds_entity_t pp = participant_->handle();
  waitset_ = dds_create_waitset(pp);
  check(waitset_, "topic '" + topic + "': waitset");
  Qos qos(q, Qos::End::reader);
  auto make = [&](PartReader& r, const dds_topic_descriptor_t* desc, const std::string& ros_name, const dds_qos_t* qq) {
    const std::string name = ros_topic_to_dds(ros_name, "dds.subscribe");
    r.topic = dds_create_topic(pp, desc, name.c_str(), nullptr, nullptr);
    check(r.topic, "topic '" + ros_name + "'");
    r.reader = dds_create_reader(pp, r.topic, qq, nullptr);
    check(r.reader, "topic '" + ros_name + "': reader");
    r.condition = dds_create_readcondition(r.reader, DDS_ANY_STATE);
    check(dds_waitset_attach(waitset_, r.condition, 0), "topic '" + ros_name + "': waitset");
  };
  parts_ = std::vector<PartReader>(codec.parts().size());   // in place: PartReader is not copyable
  pool_.resize(parts_.size());
  for (std::size_t k = 0; k < parts_.size(); ++k)
    make(parts_[k], codec.parts()[k].descriptor, topic + codec.parts()[k].suffix, qos.get());
  if (opt_.ticks) {
    QosSettings tq = q;
    tq.reliable = true;
    tq.depth = 0;
    Qos tick_qos(tq, Qos::End::reader);
    make(tick_, &perspecta_msgs_msg_dds__Tick__desc, topic + "/tick", tick_qos.get());
  }
  publications_ = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
}

BridgeReader::~BridgeReader() {
  lent_.clear();
  for (PartReader* r : [&] {
         std::vector<PartReader*> v;
         for (auto& p : parts_) v.push_back(&p);
         v.push_back(&tick_);
         return v;
       }()) {
    r->queue.clear();
    r->spare.reset();
    if (r->reader) dds_delete(r->reader);
    if (r->topic) dds_delete(r->topic);
  }
  if (publications_ > 0) dds_delete(publications_);
  if (waitset_ > 0) dds_delete(waitset_);
}

void BridgeReader::drain(PartReader& r, const Part& part, std::size_t index) {
  const bool pixels = index != kNoPart;
  for (;;) {
    // Pixels are deserialised straight into storage the image takes over (no copy after
    // Cyclone's deserialisation), sized like the part's last sample. The primed sample waits
    // in `spare` until a take fills it: priming allocates the image, which a take that finds
    // nothing (most calls) must not pay for.
    if (!r.spare) {
      r.spare = std::make_unique<OwnedSample>(part.descriptor);
      if (pixels) {
        recycle();
        if (!pool_[index].empty()) {
          r.spare->pixels() = std::move(pool_[index].back());   // sized like the last frame's: no zeroing
          r.spare->pixels().taken = false;
          r.spare->pixels().recycled = true;
          pool_[index].pop_back();
        }
        codec_.prime(index, *r.spare, r.last_pixel_size);
      }
    }
    // Taken serialised and deserialised here (what dds_take does in one call), so that a sample
    // whose pixels did not fit the primed storage (the image grew: Cyclone fills the room and
    // skips the rest) can be read again, whole, into a buffer of Cyclone's.
    dds_sample_info_t info;
    ddsi_serdata* sd = nullptr;
    const dds_return_t n = dds_takecdr(r.reader, &sd, 1, &info, DDS_ANY_STATE);
    if (n <= 0) return;
    if (!info.valid_data) {
      ddsi_serdata_unref(sd);
      if (info.instance_state != DDS_IST_ALIVE) r.writer_left = true;
      r.spare.reset();   // a fresh one for the next take
      continue;
    }
    bool read = ddsi_serdata_to_sample(sd, r.spare->get(), nullptr, nullptr);
    if (read && pixels && codec_.unprime_if_cut_short(index, *r.spare))
      read = ddsi_serdata_to_sample(sd, r.spare->get(), nullptr, nullptr);
    ddsi_serdata_unref(sd);
    if (!read) {
      r.spare.reset();
      throw InvalidInput("topic '" + topic_ + part.suffix + "': a " + part.ros_type + " sample could not be deserialised");
    }
    r.writer_left = false;
    r.spare->set_taken_s(clock_s());
    if (pixels) r.last_pixel_size = codec_.pixel_size(index, r.spare->get());
    r.queue.push_back(std::move(r.spare));
  }
}

void BridgeReader::recycle() {
  for (auto it = lent_.begin(); it != lent_.end();) {
    if (it->use_count() != 1) {
      ++it;
      continue;
    }
    // The last reference: nobody else can see the message any more, and it was made
    // non-const by the codec (const only through MessagePtr).
    std::vector<PixelBuffer> back(parts_.size());
    codec_.reclaim(const_cast<Message&>(**it), back);
    for (std::size_t k = 0; k < back.size(); ++k)
      if ((!back[k].bytes.empty() || !back[k].floats.empty()) && pool_[k].size() < kLent)
        pool_[k].push_back(std::move(back[k]));
    it = lent_.erase(it);
  }
}

bool BridgeReader::wait(std::chrono::milliseconds d) {
  const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(d.count()));
  return n > 0;
}

bool BridgeReader::publisher_alive(std::size_t part) const {
  const PartReader& r = part < parts_.size() ? parts_[part] : tick_;
  dds_liveliness_changed_status_t live;
  dds_subscription_matched_status_t matched;
  if (dds_get_liveliness_changed_status(r.reader, &live) < 0) return false;
  if (dds_get_subscription_matched_status(r.reader, &matched) < 0) return false;
  return live.alive_count > 0 && matched.current_count > 0;
}

bool BridgeReader::publisher_matched_once(std::size_t part) const {
  const PartReader& r = part < parts_.size() ? parts_[part] : tick_;
  dds_subscription_matched_status_t matched;
  return dds_get_subscription_matched_status(r.reader, &matched) == 0 && matched.total_count > 0;
}

void BridgeReader::check_discovery() const {
  void* ptrs[16] = {nullptr};
  dds_sample_info_t infos[16];
  const dds_return_t n = publications_ > 0 ? dds_take(publications_, ptrs, infos, 16, 16) : 0;
  std::string problem;
  for (dds_return_t i = 0; i < n && problem.empty(); ++i) {
    if (!infos[i].valid_data) continue;
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(ptrs[i]);
    if (!e->topic_name || !e->type_name) continue;
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      const Part& part = codec_.parts()[k];
      const std::string name = "rt" + topic_ + part.suffix;
      if (name == e->topic_name && std::string(e->type_name) != part.descriptor->m_typename)
        problem = "topic '" + topic_ + part.suffix + "': the publisher sends type '" + received_text(e->type_name) +
                  "' but this subscriber expects " + part.ros_type + " ('" + part.descriptor->m_typename +
                  "'): the two processes disagree on the message type";
    }
  }
  if (n > 0) dds_return_loan(publications_, ptrs, n);
  if (!problem.empty()) throw InvalidInput(problem);
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    dds_requested_incompatible_qos_status_t st;
    if (dds_get_requested_incompatible_qos_status(parts_[k].reader, &st) == 0 && st.total_count > 0)
      throw InvalidInput("topic '" + topic_ + codec_.parts()[k].suffix +
                         "': a publisher's QoS does not match this subscriber's (" + qos_.describe() + "): " +
                         policy_name(dds_qos_policy_id_t(st.last_policy_id)));
  }
}

void BridgeReader::wait_for_publisher() {
  const auto deadline = Clock::now() + std::chrono::duration<double>(opt_.wait_for_publisher_s);
  // A publisher that has been matched counts even when it is gone again: a short stream can be
  // written, acknowledged and its writer deleted before this first tick (a split run whose other
  // part opens slowly); what it sent is in the reader, and the stream then ends after it.
  auto seen = [&](std::size_t k) { return publisher_alive(k) || publisher_matched_once(k); };
  for (;;) {
    check_discovery();
    bool all = !opt_.ticks || seen(parts_.size());
    for (std::size_t k = 0; k < parts_.size(); ++k)
      if (codec_.parts()[k].required || opt_.ticks) all = all && seen(k);
    if (all) {
      ever_matched_ = true;
      return;
    }
    if (Clock::now() > deadline) {
      std::string missing;
      for (std::size_t k = 0; k < parts_.size(); ++k)
        if ((codec_.parts()[k].required || opt_.ticks) && !publisher_alive(k))
          missing += (missing.empty() ? "" : ", ") + topic_ + codec_.parts()[k].suffix + " (" + codec_.parts()[k].ros_type + ")";
      if (missing.empty()) missing = topic_ + "/tick (perspecta_msgs/msg/Tick)";
      throw InvalidInput("topic '" + topic_ + "': no publisher within " + std::to_string(opt_.wait_for_publisher_s) +
                         " s for " + missing +
                         " (is the publisher running, on the same DDS domain, and can discovery reach it?)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void BridgeReader::count(const Message& m) {
  ++received_;
  const std::int64_t idx = codec_.index_of(m);
  if (idx >= 0 && last_index_ >= 0 && idx > last_index_ + 1) lost_ += idx - last_index_ - 1;
  if (idx >= 0) last_index_ = idx;
}

MessagePtr BridgeReader::decode_front(const std::vector<bool>& use) {
  std::vector<OwnedSample*> samples(parts_.size(), nullptr);
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (use[k] && !parts_[k].queue.empty()) samples[k] = parts_[k].queue.front().get();
  auto pop = [&] {
    for (std::size_t k = 0; k < parts_.size(); ++k)
      if (use[k] && !parts_[k].queue.empty()) parts_[k].queue.pop_front();
  };
  MessagePtr m;
  try {
    m = codec_.decode_owned(samples, topic_);
  } catch (...) {
    pop();   // a malformed sample is reported once, not again at the next call
    throw;
  }
  arrival_.taken_s.assign(parts_.size(), 0.0);
  for (std::size_t k = 0; k < parts_.size(); ++k)
    if (samples[k]) arrival_.taken_s[k] = samples[k]->taken_s();
  arrival_.decoded_s = clock_s();
  bool lent = false;
  for (const OwnedSample* s : samples)
    if (s && s->pixels().taken) {
      ++zero_copy_;
      if (s->pixels().recycled) ++recycled_;
      lent = true;
    }
  pop();
  if (lent) {
    lent_.push_back(m);
    if (lent_.size() > kLent) lent_.pop_front();   // held on to downstream: not recycled
  }
  count(*m);
  return m;
}

Received BridgeReader::next(std::int64_t tick, bool finishing) {
  if (ended_) return Received{nullptr, true, false, "the stream of topic '" + topic_ + "' has ended"};
  return opt_.ticks ? tick_message(tick, finishing) : stamped_message();
}

Received BridgeReader::tick_message(std::int64_t tick, bool finishing) {
  static const Part kTickPart{"/tick", "perspecta_msgs/msg/Tick", &perspecta_msgs_msg_dds__Tick__desc, true};
  auto gone = [&] {
    return RuntimeFailure("topic '" + topic_ + "': the publisher left before the end of its stream (no liveliness within " +
                          std::to_string(qos_.liveliness_s) + " s); " + std::to_string(received_) +
                          " messages were received");
  };
  for (;;) {
    if (!pending_tick_) {
      drain(tick_, kTickPart, kNoPart);
      if (tick_.queue.empty()) {
        if (!publisher_alive(parts_.size())) throw gone();
        wait(std::chrono::milliseconds(50));
        continue;
      }
      const auto* t = static_cast<const perspecta_msgs_msg_dds__Tick_*>(tick_.queue.front()->get());
      const bool end = t->end;
      pending_tick_ = std::make_pair(t->tick, bool(t->finishing));
      tick_.queue.pop_front();
      if (end) {
        ended_ = true;
        pending_tick_.reset();
        return Received{nullptr, true, false, "end of stream on topic '" + topic_ + "'"};
      }
    }
    const auto [t, fin] = *pending_tick_;
    if (fin && !finishing) return Received{nullptr, true, false, "the publisher of '" + topic_ + "' finished"};
    if (!fin && t > tick) return Received{};
    if (!fin && t < tick)
      throw RuntimeFailure("topic '" + topic_ + "': a message of tick " + std::to_string(t) + " arrived at tick " +
                           std::to_string(tick) + " (the two parts of the graph are out of step)");
    bool complete = true;
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      drain(parts_[k], codec_.parts()[k], k);
      complete = complete && !parts_[k].queue.empty();
    }
    if (complete) {
      pending_tick_.reset();
      Received r;
      r.message = decode_front(std::vector<bool>(parts_.size(), true));
      r.finishing = fin;
      return r;
    }
    if (!publisher_alive(0)) throw gone();
    wait(std::chrono::milliseconds(50));
  }
}

Received BridgeReader::stamped_message() {
  const std::int64_t tol = std::int64_t(opt_.match_tolerance_s * 1e9);
  for (;;) {
    std::vector<bool> use(parts_.size());
    bool any_alive = false;
    for (std::size_t k = 0; k < parts_.size(); ++k) {
      drain(parts_[k], codec_.parts()[k], k);
      const bool alive = publisher_alive(k);
      any_alive = any_alive || (codec_.parts()[k].required && alive);
      use[k] = codec_.parts()[k].required || alive || !parts_[k].queue.empty();
    }
    // Oldest first: a part-0 sample whose partners can no longer come (a newer one is
    // already there) is dropped; one whose partners are all there is the next message.
    auto& first = parts_[0].queue;
    while (!first.empty()) {
      const std::int64_t s0 = codec_.stamp_ns(0, first.front()->get());
      bool complete = true, hopeless = false;
      for (std::size_t k = 1; k < parts_.size() && !hopeless; ++k) {
        if (!use[k]) continue;
        auto& q = parts_[k].queue;
        while (!q.empty() && codec_.stamp_ns(k, q.front()->get()) < s0 - tol) q.pop_front();   // partner lost
        if (q.empty()) {
          complete = false;
        } else if (codec_.stamp_ns(k, q.front()->get()) > s0 + tol) {
          hopeless = true;
        }
      }
      if (hopeless) {
        first.pop_front();
        ++dropped_;
        continue;
      }
      if (complete) {
        std::vector<bool> take = use;
        for (std::size_t k = 1; k < parts_.size(); ++k) take[k] = use[k] && !parts_[k].queue.empty();
        return Received{decode_front(take), false, false, {}};
      }
      break;
    }
    if (!any_alive && ever_matched_) {
      ended_ = true;
      return Received{nullptr, true, false,
                      "the publisher of topic '" + topic_ + "' is gone (no liveliness within " +
                          std::to_string(qos_.liveliness_s) + " s); ending the stream after " +
                          std::to_string(received_) + " messages"};
    }
    wait(std::chrono::milliseconds(50));
  }
}

}  // namespace perspecta::dds
