#include "perspecta/dds/subscribe_node.hpp"

#include "perspecta/errors.hpp"
#include "perspecta/messages/metrics.hpp"

namespace perspecta::dds {

void DdsSubscribe::setup(Spec& s) {
  s.describe("Receives a DDS topic (Cyclone DDS) with ROS 2 topic and type names: one message per tick, a frame "
             "reassembled from Image + Image + CameraInfo (+ TF) by header stamp. The stream ends when the "
             "publisher ends it or leaves (after its liveliness lease).");
  s.output<AnyMessage>("out", "the received messages (of the type named by 'type')");
  s.output<Metrics>("loss", "at the end, with report_loss: dds_received, dds_lost (gaps in the index), dds_dropped, "
                               "dds_zero_copy_images, dds_recycled_images");
  p_.declare(s);
  s.param(ro_.wait_for_publisher_s, "wait_for_publisher_s", "fail if no publisher appears within this time", 10.0)
      .range(0, 3600);
  s.param(ro_.match_tolerance_s, "match_tolerance_s", "parts of a frame whose header stamps differ by at most this "
                                                      "belong together (ROS 2 peers)", 0.0)
      .range(0, 10);
  s.param(report_loss_, "report_loss", "emit the loss metrics at the end (metrics.jsonl)", false);
  s.param(frames_, "frames", "end the stream after this many messages (0 = when the publisher ends it)", std::int64_t(0))
      .range(0, 1e12);
}

void DdsSubscribe::open(Context& c) {
  ctx_ = &c;
  const Codec& codec = p_.codec("dds.subscribe");
  ro_.ticks = p_.ticks;
  std::string note;
  participant_ = Participant::get(p_.network(), &note);
  if (!note.empty()) c.log(note);
  reader_ = std::make_unique<BridgeReader>(participant_, codec, p_.topic, p_.qos(), ro_);
  restart_stream();
}

void DdsSubscribe::emit(Context& c, const Received& r) {
  if (!r.message) return;
  // The port is typed "*": the message is whatever `type` names (checked by the codec).
  c.emit_message("out", r.message);
}

bool DdsSubscribe::produce(Context& c, std::int64_t) {
  if (!waited_) {
    // At the first tick, not in open() (see DdsPublish::process).
    reader_->wait_for_publisher();
    waited_ = true;
  }
  if (frames_ > 0 && reader_->received() >= frames_) return false;
  const Received r = reader_->next(c.tick(), false);
  if (r.end) {
    c.log(r.note);
    return false;
  }
  emit(c, r);
  return true;
}

void DdsSubscribe::finish(Context& c) {
  if (p_.ticks) {
    const Received r = reader_->next(c.tick(), true);
    if (r.finishing) emit(c, r);
  }
  if (report_loss_) {
    auto m = std::make_shared<Metrics>();
    m->index = c.tick();
    m->set("dds_received", double(reader_->received()));
    m->set("dds_lost", double(reader_->lost()));
    m->set("dds_dropped", double(reader_->dropped()));
    m->set("dds_zero_copy_images", double(reader_->zero_copy_images()));
    m->set("dds_recycled_images", double(reader_->recycled_images()));
    c.emit("loss", m);
  }
}

void DdsSubscribe::close() {
  if (reader_ && ctx_)
    ctx_->log("dds.subscribe topic '" + p_.topic + "': " + std::to_string(reader_->received()) + " received, " +
              std::to_string(reader_->lost()) + " lost (index gaps), " + std::to_string(reader_->dropped()) +
              " incomplete dropped");
  reader_.reset();
  participant_.reset();
}

}  // namespace perspecta::dds
