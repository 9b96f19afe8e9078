// The Foxglove channels of one tick, shared by sink.mcap (a file) and sink.foxglove (a live
// view): which topic carries which input under which schema (docs/foxglove.md, "Channels").
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/context.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_json.hpp"
#include "perspecta/spec.hpp"

namespace perspecta::sinks {

// One tick's inputs of a Foxglove sink; each may be null.
struct FoxgloveTick {
  std::shared_ptr<const RgbdFrame> frame;
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const HeadPoses> heads;
  std::shared_ptr<const Objects> objects;
  std::shared_ptr<const VisibilityMatrix> visibility;
  std::shared_ptr<const ImageSet> views;
  std::vector<std::pair<std::string, MessagePtr>> as_json;  // topic -> message written as its own JSON
};

// Declares the optional inputs frame, cloud, heads, objects, visibility, views, perception,
// metrics and metrics2, each documented with the topics it feeds.
void declare_foxglove_inputs(Spec& s);
// Reads those inputs.
FoxgloveTick foxglove_tick(const Context& c);

// Log time of a tick: the frame's stamp; without a frame (or a stamp), tick / 30 Hz.
double foxglove_stamp(const FoxgloveTick& t, std::int64_t tick);

struct FoxgloveMessage {
  std::string topic;
  std::string schema;  // "foxglove.RawImage", ... or the perspecta type name
  // The JSON text in parts, built on demand (holds its inputs); the byte field of the parts
  // refers to the inputs' pixels or points: use the parts while this message lives.
  std::function<JsonText()> json;
  std::string text() const { return json().str(); }
};

// The messages of a tick, in a fixed order: /camera/rgb, /camera/depth, /camera/calibration,
// /tf, /cloud (every `cloud_stride`-th point), /scene, /views/<name>, /perception, /metrics,
// /metrics2 (those with input).
std::vector<FoxgloveMessage> foxglove_messages(const FoxgloveTick& t, double stamp, int cloud_stride = 1);

// The JSON schema text of a channel's schema: foxglove_schema() for "foxglove.*", else an
// object schema titled with the perspecta type name.
std::string channel_schema(const std::string& schema);

}  // namespace perspecta::sinks
