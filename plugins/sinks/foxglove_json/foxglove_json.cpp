#include "perspecta/sinks/foxglove_json.hpp"

#include "perspecta/sinks/recording_frames.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace perspecta::sinks {

using nlohmann::json;

void append_base64(std::string& out, const void* data, std::size_t size) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::size_t o = out.size();
  out.resize(o + (size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3, o += 4) {
    const std::uint32_t v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out[o] = k[v >> 18];
    out[o + 1] = k[(v >> 12) & 63];
    out[o + 2] = k[(v >> 6) & 63];
    out[o + 3] = k[v & 63];
  }
  if (i < size) {
    const std::uint32_t v = (p[i] << 16) | (i + 1 < size ? p[i + 1] << 8 : 0);
    out[o] = k[v >> 18];
    out[o + 1] = k[(v >> 12) & 63];
    out[o + 2] = i + 1 < size ? k[(v >> 6) & 63] : '=';
    out[o + 3] = '=';
  }
}

std::string base64(const void* data, std::size_t size) {
  std::string out;
  append_base64(out, data, size);
  return out;
}

std::string JsonWithData::text() const {
  std::string out = fields.dump(-1, ' ', false, json::error_handler_t::replace);
  out.pop_back();  // the closing brace
  out.reserve(out.size() + size / 3 * 4 + 16);
  if (out.size() > 1) out += ',';
  out += "\"data\":\"";
  append_base64(out, data, size);
  out += "\"}";
  return out;
}

json foxglove_time(double seconds) {
  const StampParts t = split_stamp(seconds);
  return {{"sec", t.sec}, {"nsec", t.nsec}};
}

namespace {

json vec3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}
json pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  return {{"position", vec3(p)}, {"orientation", quat(R)}};
}
json color(double r, double g, double b, double a = 1.0) { return {{"r", r}, {"g", g}, {"b", b}, {"a", a}}; }
json transform(const std::string& parent, const std::string& child, const Eigen::Isometry3d& T, double stamp) {
  return {{"timestamp", foxglove_time(stamp)}, {"parent_frame_id", parent}, {"child_frame_id", child},
          {"translation", vec3(T.translation())}, {"rotation", quat(T.linear())}};
}
json entity(const std::string& id, const std::string& frame, double stamp) {
  json e = {{"timestamp", foxglove_time(stamp)}, {"frame_id", frame}, {"id", id},
            {"lifetime", {{"sec", 0}, {"nsec", 0}}}, {"frame_locked", false}, {"metadata", json::array()}};
  for (const char* k : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) e[k] = json::array();
  return e;
}
JsonWithData image(int width, int height, const char* encoding, int step, const void* data, std::size_t size,
                   double stamp, const std::string& frame_id) {
  JsonWithData m;
  m.fields = {{"timestamp", foxglove_time(stamp)}, {"frame_id", frame_id}, {"width", width}, {"height", height},
              {"encoding", encoding}, {"step", step}};
  m.data = static_cast<const std::uint8_t*>(data);
  m.size = size;
  return m;
}

}  // namespace

JsonWithData raw_image(const ColorImage& bgr, double stamp, const std::string& frame_id) {
  return image(bgr.width, bgr.height, "bgr8", bgr.width * 3, bgr.data.data(), bgr.data.size(), stamp, frame_id);
}

JsonWithData raw_depth_image(const DepthImage& depth, double stamp, const std::string& frame_id) {
  return image(depth.width, depth.height, "32FC1", depth.width * 4, depth.data.data(), depth.data.size() * 4, stamp,
               frame_id);
}

json camera_calibration(const Intrinsics& in, double stamp) {
  return {{"timestamp", foxglove_time(stamp)}, {"frame_id", "K_optical"}, {"width", in.width}, {"height", in.height},
          {"distortion_model", "plumb_bob"}, {"D", json::array()},
          {"K", {in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0}},
          {"R", {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}},
          {"P", {in.fx, 0.0, in.cx, 0.0, 0.0, in.fy, in.cy, 0.0, 0.0, 0.0, 1.0, 0.0}}};
}

json frame_transforms(const RgbdFrame* frame, const HeadPoses* heads, double stamp) {
  json list = json::array();
  for (const auto& t : recorded_transforms(frame, heads)) list.push_back(transform(t.parent, t.child, t.T_parent_child, stamp));
  return {{"transforms", list}};
}

JsonWithData point_cloud(const PointCloud& cloud, double stamp, int stride_points) {
  const bool colours = cloud.has_colors();
  const int stride = colours ? 16 : 12;
  JsonWithData m;
  std::vector<std::uint8_t>& data = m.owned;
  const std::size_t step = std::size_t(std::max(stride_points, 1));
  data.reserve(cloud.size() / step * stride + stride);
  for (std::size_t i = 0; i < cloud.size(); i += step) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;  // organized clouds keep invalid pixels as NaN
    const auto* b = reinterpret_cast<const std::uint8_t*>(p.data());
    data.insert(data.end(), b, b + 12);
    if (colours) {
      const auto& c = cloud.colors[i];  // BGR -> r, g, b, a bytes
      data.insert(data.end(), {c[2], c[1], c[0], 255});
    }
  }
  json fields = json::array({{{"name", "x"}, {"offset", 0}, {"type", 7}},
                             {{"name", "y"}, {"offset", 4}, {"type", 7}},
                             {{"name", "z"}, {"offset", 8}, {"type", 7}}});
  if (colours) {
    for (int k = 0; k < 4; ++k) fields.push_back({{"name", std::string(1, "rgba"[k])}, {"offset", 12 + k}, {"type", 1}});
  }
  m.fields = {{"timestamp", foxglove_time(stamp)}, {"frame_id", cloud.frame}, {"pose", pose(Eigen::Vector3d::Zero())},
              {"point_stride", stride}, {"fields", fields}};
  m.data = data.data();
  m.size = data.size();
  return m;
}

json scene_update(const HeadPoses* heads, const Objects* objects, const VisibilityMatrix* visibility, double stamp) {
  json entities = json::array();
  if (heads) {
    json e = entity("heads", "K", stamp);
    for (const auto& h : heads->heads) {
      e["spheres"].push_back({{"pose", pose(h.centre_K)}, {"size", vec3({0.18, 0.18, 0.22})}, {"color", color(1, 0.8, 0.2, 0.6)}});
      e["arrows"].push_back({{"pose", pose(h.nose_K(), h.T_K_H.linear())}, {"shaft_length", 0.4}, {"shaft_diameter", 0.02},
                             {"head_length", 0.08}, {"head_diameter", 0.05}, {"color", color(1, 0.6, 0)}});
      e["texts"].push_back({{"pose", pose(h.centre_K + Eigen::Vector3d(0, 0, 0.2))}, {"billboard", true}, {"font_size", 14.0},
                            {"scale_invariant", true}, {"color", color(1, 1, 1)}, {"text", "person " + std::to_string(h.id)}});
    }
    entities.push_back(e);
  }
  if (objects) {
    json e = entity("objects", "R", stamp);
    for (const auto& o : objects->objects) {
      const double d = 2 * std::max(o.radius, 0.02);
      e["spheres"].push_back({{"pose", pose(o.position_R)}, {"size", vec3({d, d, d})}, {"color", color(0.2, 0.5, 1, 0.7)}});
      e["texts"].push_back({{"pose", pose(o.position_R + Eigen::Vector3d(0, 0, d))}, {"billboard", true}, {"font_size", 12.0},
                            {"scale_invariant", true}, {"color", color(1, 1, 1)}, {"text", o.label}});
    }
    entities.push_back(e);
  }
  if (visibility) {
    json e = entity("lines_of_sight", "K", stamp);
    json visible = json::array(), occluded = json::array();
    for (const auto& t : visibility->traces) {
      (t.visible ? visible : occluded).push_back(vec3(t.from_K));
      (t.visible ? visible : occluded).push_back(vec3(t.visible ? t.to_K : t.end_K));
    }
    for (const auto& [points, c] : {std::pair{visible, color(0, 1, 0)}, std::pair{occluded, color(1, 0, 0)}}) {
      if (points.empty()) continue;
      e["lines"].push_back({{"type", 2}, {"pose", pose(Eigen::Vector3d::Zero())}, {"thickness", 0.01},
                            {"scale_invariant", false}, {"points", points}, {"color", c}, {"colors", json::array()},
                            {"indices", json::array()}});
    }
    entities.push_back(e);
  }
  return {{"deletions", json::array()}, {"entities", entities}};
}

const std::string& foxglove_schema(const std::string& name) {
  // Compact JSON schemas of the fields written (types as Foxglove documents them); Foxglove
  // selects its panels by the schema name.
  static const std::map<std::string, std::string> schemas = [] {
    const json time = {{"type", "object"}, {"properties", {{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}}}}}};
    const json str = {{"type", "string"}}, integer = {{"type", "integer"}},
               object = {{"type", "object"}}, array = {{"type", "array"}};
    const json base64_string = {{"type", "string"}, {"contentEncoding", "base64"}};
    auto schema = [](const std::string& title, const json& properties) {
      json required = json::array();
      for (auto it = properties.begin(); it != properties.end(); ++it) required.push_back(it.key());
      return json{{"title", title}, {"type", "object"}, {"properties", properties}, {"required", required}}.dump();
    };
    std::map<std::string, std::string> m;
    m["foxglove.RawImage"] = schema("foxglove.RawImage", {{"timestamp", time}, {"frame_id", str}, {"width", integer},
                                                          {"height", integer}, {"encoding", str}, {"step", integer},
                                                          {"data", base64_string}});
    m["foxglove.CameraCalibration"] = schema("foxglove.CameraCalibration",
                                             {{"timestamp", time}, {"frame_id", str}, {"width", integer}, {"height", integer},
                                              {"distortion_model", str}, {"D", array}, {"K", array}, {"R", array}, {"P", array}});
    m["foxglove.FrameTransforms"] = schema("foxglove.FrameTransforms", {{"transforms", array}});
    m["foxglove.PointCloud"] = schema("foxglove.PointCloud", {{"timestamp", time}, {"frame_id", str}, {"pose", object},
                                                              {"point_stride", integer}, {"fields", array},
                                                              {"data", base64_string}});
    m["foxglove.SceneUpdate"] = schema("foxglove.SceneUpdate", {{"deletions", array}, {"entities", array}});
    return m;
  }();
  const auto it = schemas.find(name);
  if (it == schemas.end()) throw std::out_of_range("no Foxglove schema '" + name + "'");
  return it->second;
}

}  // namespace perspecta::sinks
