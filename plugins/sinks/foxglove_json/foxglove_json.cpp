#include "perspecta/sinks/foxglove_json.hpp"

#include "perspecta/sinks/recording_frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace perspecta::sinks {

using nlohmann::json;

namespace {

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The two base64 characters of every 12-bit value: two lookups per 3 bytes instead of four
// (RFC 4648 §4: each 24-bit group is four 6-bit indexes into the alphabet).
struct Base64Pairs {
  char c[4096 * 2];
  constexpr Base64Pairs() : c() {
    for (int v = 0; v < 4096; ++v) {
      c[2 * v] = kBase64[v >> 6];
      c[2 * v + 1] = kBase64[v & 63];
    }
  }
};
constexpr Base64Pairs kBase64Pairs;

inline void put_pair(char* out, std::uint32_t v12) { std::memcpy(out, kBase64Pairs.c + 2 * v12, 2); }

}  // namespace

void write_base64(char* out, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::size_t i = 0;
  // 6 bytes -> 8 characters from one 8-byte load (its last two bytes unused).
  for (; i + 8 <= size; i += 6, out += 8) {
    std::uint64_t v;
    std::memcpy(&v, p + i, 8);
    v = __builtin_bswap64(v) >> 16;  // the 6 bytes as a big-endian 48-bit number
    put_pair(out, std::uint32_t(v >> 36) & 0xFFF);
    put_pair(out + 2, std::uint32_t(v >> 24) & 0xFFF);
    put_pair(out + 4, std::uint32_t(v >> 12) & 0xFFF);
    put_pair(out + 6, std::uint32_t(v) & 0xFFF);
  }
  for (; i + 3 <= size; i += 3, out += 4) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    put_pair(out, v >> 12);
    put_pair(out + 2, v & 0xFFF);
  }
  if (i < size) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (i + 1 < size ? std::uint32_t(p[i + 1]) << 8 : 0);
    out[0] = kBase64[v >> 18];
    out[1] = kBase64[(v >> 12) & 63];
    out[2] = i + 1 < size ? kBase64[(v >> 6) & 63] : '=';
    out[3] = '=';
  }
}

void append_base64(std::string& out, const void* data, std::size_t size) {
  const std::size_t o = out.size();
  out.resize(o + base64_size(size));
  write_base64(out.data() + o, data, size);
}

std::string base64(const void* data, std::size_t size) {
  std::string out;
  append_base64(out, data, size);
  return out;
}

void JsonText::write(char* out) const {
  std::memcpy(out, head.data(), head.size());
  out += head.size();
  if (data_size > 0) {
    std::size_t written = 0;
    blocks([&](const std::uint8_t* block, std::size_t n) {
      // A block after a partial one, or more bytes than announced, would corrupt the text.
      if (written % 3 != 0 || written + n > data_size) {
        throw std::logic_error("JsonText: byte blocks of " + std::to_string(written + n) + " bytes after " +
                               std::to_string(written) + " (announced " + std::to_string(data_size) +
                               ", blocks but the last a multiple of 3)");
      }
      write_base64(out, block, n);
      out += base64_size(n);
      written += n;
    });
    if (written != data_size) {
      throw std::logic_error("JsonText: " + std::to_string(written) + " bytes written of " + std::to_string(data_size));
    }
  }
  std::memcpy(out, tail.data(), tail.size());
}

std::string JsonText::str() const {
  std::string out(size(), '\0');
  write(out.data());
  return out;
}

JsonText JsonWithData::json_text() const {
  JsonText t;
  t.head = fields.dump(-1, ' ', false, json::error_handler_t::replace);
  t.head.pop_back();  // the closing brace
  if (t.head.size() > 1) t.head += ',';
  t.head += "\"data\":\"";
  t.tail = "\"}";
  t.data_size = size;
  if (blocks) {
    t.blocks = blocks;
  } else {
    t.blocks = [data = data, size = size](const std::function<void(const std::uint8_t*, std::size_t)>& emit) {
      emit(data, size);
    };
  }
  return t;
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
  const std::size_t step = std::size_t(std::max(stride_points, 1));
  std::size_t finite = 0;
  for (std::size_t i = 0; i < cloud.size(); i += step) finite += cloud.points[i].allFinite();
  JsonWithData m;
  m.size = finite * std::size_t(stride);
  // The points are packed (x, y, z float32, then r, g, b, a bytes) into a small buffer of 3 * 256
  // points at a time, a multiple of 3 bytes, straight before their base64 is written.
  m.blocks = [&cloud, colours, step, stride](const std::function<void(const std::uint8_t*, std::size_t)>& emit) {
    constexpr std::size_t kPoints = 3 * 256;
    std::uint8_t buffer[kPoints * 16];
    std::size_t n = 0;
    for (std::size_t i = 0; i < cloud.size(); i += step) {
      const Eigen::Vector3f& p = cloud.points[i];
      if (!p.allFinite()) continue;  // organized clouds keep invalid pixels as NaN
      std::uint8_t* b = buffer + n * std::size_t(stride);
      std::memcpy(b, p.data(), 12);
      if (colours) {
        const auto& c = cloud.colors[i];  // BGR -> r, g, b, a bytes
        b[12] = c[2];
        b[13] = c[1];
        b[14] = c[0];
        b[15] = 255;
      }
      if (++n == kPoints) {
        emit(buffer, n * std::size_t(stride));
        n = 0;
      }
    }
    if (n > 0) emit(buffer, n * std::size_t(stride));
  };
  json fields = json::array({{{"name", "x"}, {"offset", 0}, {"type", 7}},
                             {{"name", "y"}, {"offset", 4}, {"type", 7}},
                             {{"name", "z"}, {"offset", 8}, {"type", 7}}});
  if (colours) {
    for (int k = 0; k < 4; ++k) fields.push_back({{"name", std::string(1, "rgba"[k])}, {"offset", 12 + k}, {"type", 1}});
  }
  m.fields = {{"timestamp", foxglove_time(stamp)}, {"frame_id", cloud.frame}, {"pose", pose(Eigen::Vector3d::Zero())},
              {"point_stride", stride}, {"fields", fields}};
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
