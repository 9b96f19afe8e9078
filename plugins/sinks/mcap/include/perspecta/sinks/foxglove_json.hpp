// perspecta messages as Foxglove's JSON-encoded message types (https://docs.foxglove.dev/docs/
// visualization/message-schemas): the converters sink.mcap (and a live view) write.
//
// Frames: "W" world, "R" robot root, "K" camera body, "K_optical" (the image frame: x right,
// y down, z forward) and "H<id>" each person's head (nose tip, x along the gaze).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "perspecta/messages.hpp"

namespace perspecta::sinks {

std::string base64(const void* data, std::size_t size);
// {sec, nsec} of a time in seconds (negative times clamp to 0).
nlohmann::json foxglove_time(double seconds);

nlohmann::json raw_image(const ColorImage& bgr, double stamp, const std::string& frame_id);
nlohmann::json raw_depth_image(const DepthImage& depth, double stamp, const std::string& frame_id);
nlohmann::json camera_calibration(const Intrinsics& in, double stamp);
// R <- K, K <- K_optical, W <- R (when the frame has a world pose) and K <- H<id> per head.
nlohmann::json frame_transforms(const RgbdFrame* frame, const HeadPoses* heads, double stamp);
nlohmann::json point_cloud(const PointCloud& cloud, double stamp);
// Heads (sphere + gaze arrow, frame K), objects (spheres + labels, frame R) and the lines of
// sight (green visible, red occluded, frame K), each entity replaced every tick.
nlohmann::json scene_update(const HeadPoses* heads, const Objects* objects, const VisibilityMatrix* visibility,
                            double stamp);

// The JSON schema (encoding "jsonschema") written for a Foxglove schema name, e.g.
// "foxglove.RawImage": the fields these converters fill, after Foxglove's documentation.
const std::string& foxglove_schema(const std::string& name);

}  // namespace perspecta::sinks
