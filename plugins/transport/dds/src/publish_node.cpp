#include "perspecta/dds/publish_node.hpp"

#include <algorithm>
#include <thread>

#include "perspecta/errors.hpp"

namespace perspecta::dds {

void DdsPublish::setup(Spec& s) {
  s.describe("Publishes its input on a DDS topic (Cyclone DDS), with ROS 2 topic and type names and CDR, so ROS 2 "
             "nodes and other perspecta processes receive it. A frame becomes Image + Image + CameraInfo + TF "
             "(+ perspecta_msgs/FrameInfo for the exact values).");
  s.input<AnyMessage>("in", "the messages to publish (of the type named by 'type')");
  p_.declare(s);
  s.param(enc_.color_encoding, "color_encoding", "colour image encoding on the wire", "bgr8").choices({"bgr8", "rgb8"});
  s.param(enc_.depth_encoding, "depth_encoding", "depth image encoding: 32FC1 (metres, exact) or 16UC1 (millimetres)",
          "32FC1")
      .choices({"32FC1", "16UC1"});
  s.param(wait_for_subscribers_, "wait_for_subscribers", "before the first message, wait for this many subscribers "
                                                         "(volatile topics: earlier messages would miss them)", 0)
      .range(0, 1000);
  s.param(wait_for_subscribers_s_, "wait_for_subscribers_s",
          "how long to wait for them before failing, and at the end (at least 5 s) for every matched reader to "
          "acknowledge what was written", 10.0)
      .range(0, 3600);
  s.param(max_rate_hz_, "max_rate_hz", "publish at most this often (0 = as fast as the graph runs)", 0.0).range(0, 10000);
}

void DdsPublish::open(Context& c) {
  ctx_ = &c;
  const Codec& codec = p_.codec("dds.publish");
  std::string note;
  participant_ = Participant::get(p_.network(), &note);
  if (!note.empty()) c.log(note);
  writer_ = std::make_unique<BridgeWriter>(participant_, codec, p_.topic, p_.qos(), p_.ticks);
}

void DdsPublish::process(Context& c) {
  MessagePtr m = c.get_message("in");
  if (!m) return;
  if (m->type_name() != p_.type)
    throw InvalidInput("dds.publish topic '" + p_.topic + "': the input carries " + std::string(m->type_name()) +
                       " but the node publishes " + p_.type + " (parameter 'type')");
  if (!waited_) {
    // Not in open(): the parts of a split graph open their bridges one after another, so
    // waiting there for the other part's reader could wait for a node that opens later.
    writer_->wait_for_readers(wait_for_subscribers_, wait_for_subscribers_s_);
    waited_ = true;
  }
  if (max_rate_hz_ > 0) {
    const auto now = std::chrono::steady_clock::now();
    if (next_slot_ > now) std::this_thread::sleep_until(next_slot_);
    next_slot_ = std::max(now, next_slot_) + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                 std::chrono::duration<double>(1.0 / max_rate_hz_));
  }
  writer_->write(*m, enc_, c.tick(), c.finishing());
}

void DdsPublish::close() {
  if (!writer_) return;
  // Returns as soon as every matched reader acknowledged (or left): a long wait costs nothing
  // when all is well, and on a loaded machine a reader can take seconds to discover this writer
  // and ask for what it missed (a split run under the sanitizers lost a topic with 5 s).
  writer_->finish(std::max(5.0, wait_for_subscribers_s_));
  const WriterFlow f = writer_->flow();
  if (ctx_)
    ctx_->log("dds.publish topic '" + p_.topic + "': " + std::to_string(writer_->written()) + " messages written; " +
              std::to_string(f.throttled) + " writes waited for acknowledgements (" +
              std::to_string(f.throttled_s * 1e3) + " ms in all), " + std::to_string(f.retransmitted_bytes) +
              " bytes retransmitted");
  writer_.reset();
  participant_.reset();
}

}  // namespace perspecta::dds
