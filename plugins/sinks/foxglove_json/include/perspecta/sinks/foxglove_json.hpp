// perspecta messages as Foxglove's JSON-encoded message types (https://docs.foxglove.dev/docs/
// visualization/message-schemas): the converters sink.mcap (and a live view) write.
//
// Frames: "W" world, "R" robot root, "K" camera body, "K_optical" (the image frame: x right,
// y down, z forward) and "H<id>" each person's head (nose tip, x along the gaze).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perspecta/messages.hpp"

namespace perspecta::sinks {

std::string base64(const void* data, std::size_t size);
void append_base64(std::string& out, const void* data, std::size_t size);
// Bytes of the base64 text of `size` bytes (padded: 4 characters per 3 bytes begun).
inline std::size_t base64_size(std::size_t size) { return (size + 2) / 3 * 4; }
// Writes the base64 text of `size` bytes at `out` (base64_size(size) characters, no NUL).
void write_base64(char* out, const void* data, std::size_t size);

// The JSON text of a message, in parts that a writer can place straight where the text goes
// (a recording's chunk, a frame of the live view), so that the megabytes of a base64 field
// are written once, with no intermediate string: `head`, then the base64 of `data`, then
// `tail`. A message without a byte field is all `head`.
struct JsonText {
  std::string head, tail;
  std::size_t data_size = 0;  // the bytes of the byte field (before base64)
  // Calls `emit(block, n)` for the byte field's bytes in order; every block but the last
  // holds a multiple of 3 bytes, so that the base64 of the blocks is the base64 of the whole.
  std::function<void(const std::function<void(const std::uint8_t*, std::size_t)>&)> blocks;

  std::size_t size() const { return head.size() + base64_size(data_size) + tail.size(); }
  // Writes exactly size() characters at `out`.
  void write(char* out) const;
  std::string str() const;
};

// A message with a large byte field "data" (images, clouds): the other fields as JSON, the
// bytes kept apart so that the text is written without a JSON string copy of megabytes.
struct JsonWithData {
  nlohmann::json fields;  // everything but "data"
  std::size_t size = 0;   // bytes of "data"
  // The bytes: contiguous at `data` (referenced, not copied), or packed block by block by
  // `blocks` (as JsonText::blocks) when they are not contiguous (a cloud's finite points).
  const std::uint8_t* data = nullptr;
  std::function<void(const std::function<void(const std::uint8_t*, std::size_t)>&)> blocks;
  // The JSON text: the fields and "data" as base64.
  JsonText json_text() const;
  std::string text() const { return json_text().str(); }
};
// {sec, nsec} of a time in seconds (negative times clamp to 0).
nlohmann::json foxglove_time(double seconds);

// The image's pixels are referenced, not copied: the image must outlive the result.
JsonWithData raw_image(const ColorImage& bgr, double stamp, const std::string& frame_id);
JsonWithData raw_depth_image(const DepthImage& depth, double stamp, const std::string& frame_id);
nlohmann::json camera_calibration(const Intrinsics& in, double stamp);
// R <- K, K <- K_optical, W <- R (when the frame has a world pose) and K <- H<id> per head.
nlohmann::json frame_transforms(const RgbdFrame* frame, const HeadPoses* heads, double stamp);
// Every `stride`-th point of the cloud (1 = all) that is finite; the points are packed when
// the text is written (the cloud must outlive the result).
JsonWithData point_cloud(const PointCloud& cloud, double stamp, int stride = 1);
// Heads (sphere + gaze arrow, frame K), objects (spheres + labels, frame R) and the lines of
// sight (green visible, red occluded, frame K), each entity replaced every tick.
nlohmann::json scene_update(const HeadPoses* heads, const Objects* objects, const VisibilityMatrix* visibility,
                            double stamp);

// The JSON schema (encoding "jsonschema") written for a Foxglove schema name, e.g.
// "foxglove.RawImage": the fields these converters fill, after Foxglove's documentation.
const std::string& foxglove_schema(const std::string& name);

}  // namespace perspecta::sinks
