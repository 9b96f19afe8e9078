// perspecta messages as Foxglove's JSON-encoded message types (https://docs.foxglove.dev/docs/
// visualization/message-schemas): the converters sink.mcap (and a live view) write.
//
// Frames: "W" world, "R" robot root, "K" camera body, "K_optical" (the image frame: x right,
// y down, z forward) and "H<id>" each person's head (nose tip, x along the gaze).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perspecta/messages.hpp"

namespace perspecta::sinks {

std::string base64(const void* data, std::size_t size);
void append_base64(std::string& out, const void* data, std::size_t size);

// A message with a large byte field "data" (images, clouds): the other fields as JSON, the
// bytes kept apart so that the text is written without a JSON string copy of megabytes.
struct JsonWithData {
  nlohmann::json fields;             // everything but "data"
  std::vector<std::uint8_t> owned;   // the bytes, when the converter packed them
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  // The JSON text: the fields and "data" as base64.
  std::string text() const;
};
// {sec, nsec} of a time in seconds (negative times clamp to 0).
nlohmann::json foxglove_time(double seconds);

// The image's pixels are referenced, not copied: the image must outlive the result.
JsonWithData raw_image(const ColorImage& bgr, double stamp, const std::string& frame_id);
JsonWithData raw_depth_image(const DepthImage& depth, double stamp, const std::string& frame_id);
nlohmann::json camera_calibration(const Intrinsics& in, double stamp);
// R <- K, K <- K_optical, W <- R (when the frame has a world pose) and K <- H<id> per head.
nlohmann::json frame_transforms(const RgbdFrame* frame, const HeadPoses* heads, double stamp);
// Every `stride`-th point of the cloud (1 = all) that is finite.
JsonWithData point_cloud(const PointCloud& cloud, double stamp, int stride = 1);
// Heads (sphere + gaze arrow, frame K), objects (spheres + labels, frame R) and the lines of
// sight (green visible, red occluded, frame K), each entity replaced every tick.
nlohmann::json scene_update(const HeadPoses* heads, const Objects* objects, const VisibilityMatrix* visibility,
                            double stamp);

// The JSON schema (encoding "jsonschema") written for a Foxglove schema name, e.g.
// "foxglove.RawImage": the fields these converters fill, after Foxglove's documentation.
const std::string& foxglove_schema(const std::string& name);

}  // namespace perspecta::sinks
