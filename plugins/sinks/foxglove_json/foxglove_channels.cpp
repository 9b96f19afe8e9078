#include "perspecta/sinks/foxglove_channels.hpp"

#include <nlohmann/json.hpp>

#include "perspecta/sinks/foxglove_json.hpp"

namespace perspecta::sinks {

void declare_foxglove_inputs(Spec& s) {
  s.optional_input<RgbdFrame>("frame", "camera frame: /camera/rgb, /camera/depth, /camera/calibration, /tf");
  s.optional_input<PointCloud>("cloud", "the frame's cloud or the map: /cloud");
  s.optional_input<HeadPoses>("heads", "the people (frame K): /scene and /tf (H<id>)");
  s.optional_input<Objects>("objects", "the objects (frame R): /scene");
  s.optional_input<VisibilityMatrix>("visibility", "lines of sight (frame K): /scene");
  s.optional_input<ImageSet>("views", "each person's rendered view: /views/<name>");
  s.optional_input<PerceptionMatrix>("perception", "P: /perception");
  s.optional_input<Metrics>("metrics", "metrics: /metrics");
  s.optional_input<Metrics>("metrics2", "more metrics: /metrics2");
}

FoxgloveTick foxglove_tick(const Context& c) {
  FoxgloveTick t;
  t.frame = c.get_if<RgbdFrame>("frame");
  t.cloud = c.get_if<PointCloud>("cloud");
  t.heads = c.get_if<HeadPoses>("heads");
  t.objects = c.get_if<Objects>("objects");
  t.visibility = c.get_if<VisibilityMatrix>("visibility");
  t.views = c.get_if<ImageSet>("views");
  for (const auto& [port, topic] : {std::pair{"perception", "/perception"}, std::pair{"metrics", "/metrics"},
                                     std::pair{"metrics2", "/metrics2"}}) {
    if (MessagePtr m = c.get_message(port)) t.as_json.emplace_back(topic, std::move(m));
  }
  return t;
}

double foxglove_stamp(const FoxgloveTick& t, std::int64_t tick) {
  return t.frame && t.frame->stamp > 0 ? t.frame->stamp : double(tick) / 30.0;
}

namespace {

JsonText dump(const nlohmann::json& j) {
  JsonText t;
  t.head = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return t;
}

}  // namespace

std::vector<FoxgloveMessage> foxglove_messages(const FoxgloveTick& t, double stamp, int cloud_stride) {
  std::vector<FoxgloveMessage> out;
  if (const auto& frame = t.frame) {
    if (!frame->rgb.empty()) {
      out.push_back({"/camera/rgb", "foxglove.RawImage", [frame, stamp] { return raw_image(frame->rgb, stamp, "K_optical").json_text(); }});
    }
    if (!frame->depth.empty()) {
      out.push_back({"/camera/depth", "foxglove.RawImage",
                     [frame, stamp] { return raw_depth_image(frame->depth, stamp, "K_optical").json_text(); }});
    }
    out.push_back({"/camera/calibration", "foxglove.CameraCalibration",
                   [frame, stamp] { return dump(camera_calibration(frame->intrinsics, stamp)); }});
  }
  if (t.frame || t.heads) {
    out.push_back({"/tf", "foxglove.FrameTransforms",
                   [frame = t.frame, heads = t.heads, stamp] { return dump(frame_transforms(frame.get(), heads.get(), stamp)); }});
  }
  if (const auto& cloud = t.cloud) {
    out.push_back({"/cloud", "foxglove.PointCloud",
                   [cloud, stamp, cloud_stride] { return point_cloud(*cloud, stamp, cloud_stride).json_text(); }});
  }
  if (t.heads || t.objects || t.visibility) {
    out.push_back({"/scene", "foxglove.SceneUpdate", [heads = t.heads, objects = t.objects, visibility = t.visibility, stamp] {
                     return dump(scene_update(heads.get(), objects.get(), visibility.get(), stamp));
                   }});
  }
  if (const auto& views = t.views) {
    for (std::size_t k = 0; k < views->images.size() && k < views->names.size(); ++k) {
      out.push_back({"/views/" + views->names[k], "foxglove.RawImage",
                     [views, k, stamp] { return raw_image(views->images[k], stamp, "K_optical").json_text(); }});
    }
  }
  for (const auto& [topic, message] : t.as_json) {
    out.push_back({topic, std::string(message->type_name()), [m = message] {
                     nlohmann::json j;
                     m->to_json(j);
                     return dump(j);
                   }});
  }
  return out;
}

std::string channel_schema(const std::string& schema) {
  return schema.rfind("foxglove.", 0) == 0 ? foxglove_schema(schema)
                                            : nlohmann::json{{"title", schema}, {"type", "object"}}.dump();
}

}  // namespace perspecta::sinks
