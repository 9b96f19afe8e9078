#include "perspecta/synthetic/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/names.hpp"
#include "perspecta/yaml_syntax.hpp"

namespace perspecta::synthetic {

namespace fs = std::filesystem;

namespace {

// Collects every problem of a scene with its location, then throws them together.
class Reader {
 public:
  explicit Reader(fs::path file) : file_(std::move(file)) {}

  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    std::ostringstream s;
    s << file_.string();
    if (n.IsDefined()) {
      const YAML::Mark m = n.Mark();
      if (m.line >= 0) s << ":" << m.line + 1 << ":" << m.column + 1;
    }
    // Keys and values come from the file: quote them as \xNN when they are not UTF-8, so the
    // message stays writable into run.json (issue 16, found by fuzz/targets/scene.cpp).
    auto utf8 = [](const std::string& t) { return invalid_utf8_at(t) ? quoted_text(t, t.size()) : t; };
    s << ": " << (path.empty() ? "(top level)" : utf8(path)) << ": " << utf8(msg);
    errors_.push_back(s.str());
  }
  bool ok() const { return errors_.empty(); }
  void throw_if_errors() const {
    if (errors_.empty()) return;
    std::string all;
    for (const auto& e : errors_) all += (all.empty() ? "" : "\n") + e;
    throw InvalidInput(all);
  }

  // A map with only the given keys (unknown keys are reported with the closest valid one).
  bool map(const YAML::Node& n, const std::string& path, std::initializer_list<const char*> keys) {
    if (!n.IsMap()) {
      error(n, path, std::string("expected a map, got ") + kind(n));
      return false;
    }
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      std::vector<std::string> names(keys.begin(), keys.end());
      if (std::find(names.begin(), names.end(), k) == names.end()) {
        std::string valid;
        for (const char* c : keys) valid += std::string(valid.empty() ? "" : ", ") + c;
        const std::string best = closest_name(k, names);
        error(kv.first, join(path, k),
              "unknown key" + (best.empty() ? std::string() : " (did you mean '" + best + "'?)") +
                  "; valid keys: " + valid);
      }
    }
    return true;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }
  static const char* kind(const YAML::Node& n) {
    switch (n.Type()) {
      case YAML::NodeType::Map: return "a map";
      case YAML::NodeType::Sequence: return "a list";
      case YAML::NodeType::Scalar: return "a scalar";
      case YAML::NodeType::Null: return "nothing";
      default: return "an undefined value";
    }
  }

  std::optional<double> number(const YAML::Node& n, const std::string& path) {
    if (!n.IsScalar()) {
      error(n, path, std::string("expected a number, got ") + kind(n));
      return std::nullopt;
    }
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) throw YAML::BadConversion(n.Mark());
      return v;
    } catch (const YAML::Exception&) {
      error(n, path, "expected a number, got '" + n.Scalar() + "'");
      return std::nullopt;
    }
  }
  // Reads map[key] into `out` when present; checks [lo, hi].
  void real(const YAML::Node& m, const std::string& path, const char* key, double& out,
            double lo = -1e300, double hi = 1e300, const char* range_text = nullptr) {
    const YAML::Node n = m[key];
    if (!n) return;
    if (auto v = number(n, join(path, key))) {
      if (*v < lo || *v > hi) {
        std::ostringstream o;
        o << *v << " is out of range" << (range_text ? std::string(" (") + range_text + ")" : "");
        error(n, join(path, key), o.str());
        return;
      }
      out = *v;
    }
  }
  void positive(const YAML::Node& m, const std::string& path, const char* key, double& out) {
    real(m, path, key, out, 1e-9, 1e300, "must be > 0");
  }
  // > 0 and at most `hi` (sizes: a value beyond any room is refused, issue 16).
  void positive_at_most(const YAML::Node& m, const std::string& path, const char* key, double& out, double hi,
                        const char* hi_text) {
    double v = out;
    positive(m, path, key, v);
    if (v > hi) return real(m, path, key, out, -1e300, hi, hi_text);
    out = v;
  }
  void angle_deg(const YAML::Node& m, const std::string& path, const char* key, double& out_rad) {
    double d = rad2deg(out_rad);
    real(m, path, key, d);
    out_rad = deg2rad(d);
  }
  void integer(const YAML::Node& m, const std::string& path, const char* key, int& out, long lo = -(1L << 30),
               long hi = 1L << 30) {
    const YAML::Node n = m[key];
    if (!n) return;
    if (!n.IsScalar()) return error(n, join(path, key), std::string("expected an integer, got ") + kind(n));
    try {
      const long v = n.as<long>();
      if (v < lo || v > hi)
        return error(n, join(path, key),
                     std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      out = int(v);
    } catch (const YAML::Exception&) {
      error(n, join(path, key), "expected an integer, got '" + n.Scalar() + "'");
    }
  }
  void boolean(const YAML::Node& m, const std::string& path, const char* key, bool& out) {
    const YAML::Node n = m[key];
    if (!n) return;
    try {
      if (!n.IsScalar()) throw YAML::BadConversion(n.Mark());
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      error(n, join(path, key), "expected true or false, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string(kind(n))));
    }
  }
  void text(const YAML::Node& m, const std::string& path, const char* key, std::string& out) {
    const YAML::Node n = m[key];
    if (!n) return;
    if (!n.IsScalar()) return error(n, join(path, key), std::string("expected a string, got ") + kind(n));
    out = n.Scalar();
  }
  // A list of exactly `size` numbers (any of `sizes`).
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& path,
                                             std::initializer_list<std::size_t> sizes) {
    std::string want;
    for (std::size_t s : sizes) want += std::string(want.empty() ? "" : " or ") + std::to_string(s);
    if (!n.IsSequence()) {
      error(n, path, "expected a list of " + want + " numbers, got " + kind(n));
      return std::nullopt;
    }
    if (std::find(sizes.begin(), sizes.end(), n.size()) == sizes.end()) {
      error(n, path, "expected a list of " + want + " numbers, got " + std::to_string(n.size()));
      return std::nullopt;
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      auto x = number(n[i], index(path, i));
      if (!x) return std::nullopt;
      v.push_back(*x);
    }
    return v;
  }
  // Scene positions and sizes (metres) far outside any room are refused: they make
  // rendering and tracing unbounded (issue 16). `limit` bounds every component.
  static constexpr double kMaxCoordinateM = 100.0;
  std::optional<std::vector<double>> coordinates(const YAML::Node& n, const std::string& path,
                                                 std::initializer_list<std::size_t> sizes,
                                                 double limit = kMaxCoordinateM, const char* unit = "m") {
    auto v = numbers(n, path, sizes);
    if (!v) return std::nullopt;
    for (std::size_t i = 0; i < v->size(); ++i)
      if (std::abs((*v)[i]) > limit) {
        std::ostringstream o;
        o << (*v)[i] << " is far outside any room (accepted: -" << limit << " to " << limit << " " << unit << ")";
        error(n[i], index(path, i), o.str());
        return std::nullopt;
      }
    return v;
  }
  std::optional<Eigen::Vector3d> place3(const YAML::Node& n, const std::string& path,
                                        double limit = kMaxCoordinateM, const char* unit = "m") {
    auto v = coordinates(n, path, {3}, limit, unit);
    if (!v) return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }
  std::optional<Eigen::Vector3d> vec3(const YAML::Node& n, const std::string& path) {
    auto v = numbers(n, path, {3});
    if (!v) return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }
  std::optional<Eigen::Vector3d> ypr_deg(const YAML::Node& n, const std::string& path) {
    auto v = vec3(n, path);
    if (!v) return std::nullopt;
    return Eigen::Vector3d(deg2rad(v->x()), deg2rad(v->y()), deg2rad(v->z()));
  }
  fs::path file_path(const YAML::Node& n, const std::string& path, bool must_exist = true) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n, path, std::string("expected a file name, got ") + kind(n));
      return {};
    }
    fs::path p(n.Scalar());
    if (p.is_relative()) p = file_.parent_path() / p;
    if (must_exist && !fs::is_regular_file(p)) error(n, path, "file '" + p.string() + "' does not exist");
    return p;
  }

  const fs::path& file() const { return file_; }

 private:
  fs::path file_;
  std::vector<std::string> errors_;
};

const std::map<std::string, Bgr>& named_colours() {
  // BGR.
  static const std::map<std::string, Bgr> c = {
      {"white", {255, 255, 255}}, {"black", {20, 20, 20}},    {"grey", {128, 128, 128}}, {"gray", {128, 128, 128}},
      {"red", {40, 40, 200}},     {"green", {60, 160, 60}},   {"blue", {190, 90, 40}},   {"yellow", {40, 210, 230}},
      {"orange", {30, 130, 240}}, {"brown", {40, 80, 130}},   {"wood", {90, 140, 185}},  {"skin", {150, 180, 225}},
      {"purple", {140, 50, 120}}, {"cyan", {200, 200, 40}},   {"pink", {180, 150, 240}}, {"beige", {200, 225, 235}},
      {"navy", {90, 40, 20}},     {"silver", {192, 192, 192}}};
  return c;
}

std::optional<Bgr> colour(Reader& r, const YAML::Node& n, const std::string& path) {
  if (n.IsScalar()) {
    auto it = named_colours().find(n.Scalar());
    if (it != named_colours().end()) return it->second;
    std::string names;
    for (const auto& kv : named_colours()) names += (names.empty() ? "" : ", ") + kv.first;
    r.error(n, path, "unknown colour '" + n.Scalar() + "' (use [r, g, b] in 0..255 or one of: " + names + ")");
    return std::nullopt;
  }
  auto v = r.numbers(n, path, {3});
  if (!v) return std::nullopt;
  for (std::size_t i = 0; i < 3; ++i)
    if ((*v)[i] < 0 || (*v)[i] > 255) {
      r.error(n[i], Reader::index(path, i), "colour components are 0..255");
      return std::nullopt;
    }
  return Bgr{std::uint8_t(std::lround((*v)[2])), std::uint8_t(std::lround((*v)[1])), std::uint8_t(std::lround((*v)[0]))};
}

// `color` and `texture` of a map into an Appearance.
void appearance(Reader& r, const YAML::Node& m, const std::string& path, Appearance& out) {
  if (const YAML::Node c = m["color"])
    if (auto v = colour(r, c, Reader::join(path, "color"))) out.color = *v;
  const YAML::Node t = m["texture"];
  if (!t) return;
  const std::string tp = Reader::join(path, "texture");
  if (!r.map(t, tp, {"type", "colors", "cells", "file"})) return;
  auto tex = std::make_shared<Texture>();
  std::string type = "checker";
  r.text(t, tp, "type", type);
  if (type == "checker")
    tex->kind = Texture::Kind::checker;
  else if (type == "stripes")
    tex->kind = Texture::Kind::stripes;
  else if (type == "image")
    tex->kind = Texture::Kind::image;
  else
    return r.error(t["type"], Reader::join(tp, "type"), "unknown texture type '" + type + "' (checker, stripes, image)");
  tex->a = out.color;
  tex->b = {Bgr::value_type(out.color[0] / 3), Bgr::value_type(out.color[1] / 3), Bgr::value_type(out.color[2] / 3)};
  if (const YAML::Node cs = t["colors"]) {
    if (!cs.IsSequence() || cs.size() != 2) {
      r.error(cs, Reader::join(tp, "colors"), "expected a list of two colours");
    } else {
      if (auto a = colour(r, cs[0], Reader::join(tp, "colors[0]"))) tex->a = *a;
      if (auto b = colour(r, cs[1], Reader::join(tp, "colors[1]"))) tex->b = *b;
    }
  }
  r.positive(t, tp, "cells", tex->cells);
  if (tex->kind == Texture::Kind::image) {
    if (!t["file"]) return r.error(t, tp, "an image texture needs 'file'");
    const fs::path f = r.file_path(t["file"], Reader::join(tp, "file"));
    if (fs::is_regular_file(f)) {
      try {
        tex->image = read_texture_image(f);
      } catch (const InvalidInput& e) {
        return r.error(t["file"], Reader::join(tp, "file"), e.what());
      }
    }
  } else if (t["file"]) {
    r.error(t["file"], Reader::join(tp, "file"), "'file' is only used by type: image");
  }
  out.texture = std::move(tex);
}

void motion(Reader& r, const YAML::Node& n, const std::string& path, Motion& out, bool allow_gaze) {
  if (!r.map(n, path, {"keyframes", "scripts"})) return;
  if (const YAML::Node ks = n["keyframes"]) {
    const std::string kp = Reader::join(path, "keyframes");
    if (!ks.IsSequence()) return r.error(ks, kp, std::string("expected a list, got ") + Reader::kind(ks));
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const std::string p = Reader::index(kp, i);
      const YAML::Node k = ks[i];
      if (!r.map(k, p, {"frame", "position", "ypr_deg", "gaze_target"})) continue;
      Keyframe f;
      if (!k["frame"]) r.error(k, p, "missing 'frame'");
      r.integer(k, p, "frame", f.frame, 0);
      if (k["position"]) f.position = r.place3(k["position"], Reader::join(p, "position"));
      if (k["ypr_deg"]) f.ypr = r.ypr_deg(k["ypr_deg"], Reader::join(p, "ypr_deg"));
      if (k["gaze_target"]) {
        if (!allow_gaze)
          r.error(k["gaze_target"], Reader::join(p, "gaze_target"), "only a person's head has a gaze target");
        else
          f.gaze_target = r.place3(k["gaze_target"], Reader::join(p, "gaze_target"));
      }
      if (f.ypr && f.gaze_target) r.error(k, p, "give either 'ypr_deg' or 'gaze_target', not both");
      if (!out.keyframes.empty() && f.frame <= out.keyframes.back().frame)
        r.error(k["frame"] ? k["frame"] : k, Reader::join(p, "frame"), "keyframes must have increasing frames");
      out.keyframes.push_back(f);
    }
  }
  if (const YAML::Node ss = n["scripts"]) {
    const std::string sp = Reader::join(path, "scripts");
    if (!ss.IsSequence()) return r.error(ss, sp, std::string("expected a list, got ") + Reader::kind(ss));
    for (std::size_t i = 0; i < ss.size(); ++i) {
      const std::string p = Reader::index(sp, i);
      const YAML::Node s = ss[i];
      if (!r.map(s, p, {"type", "velocity", "angular_velocity_deg", "channel", "amplitude", "period_s", "phase_deg",
                        "start_frame"}))
        continue;
      ScriptedMotion m;
      std::string type;
      if (!s["type"]) r.error(s, p, "missing 'type' (linear or oscillate)");
      r.text(s, p, "type", type);
      r.integer(s, p, "start_frame", m.start_frame, 0);
      if (type == "linear") {
        m.kind = ScriptedMotion::Kind::linear;
        if (s["velocity"])
          if (auto v = r.place3(s["velocity"], Reader::join(p, "velocity"), 10.0, "m/s")) m.velocity = *v;
        if (s["angular_velocity_deg"])
          if (auto v = r.ypr_deg(s["angular_velocity_deg"], Reader::join(p, "angular_velocity_deg")))
            m.angular_velocity = *v;
        for (const char* k : {"channel", "amplitude", "period_s", "phase_deg"})
          if (s[k]) r.error(s[k], Reader::join(p, k), "only used by type: oscillate");
      } else if (type == "oscillate") {
        m.kind = ScriptedMotion::Kind::oscillate;
        static const char* channels[] = {"x", "y", "z", "yaw", "pitch", "roll"};
        std::string ch;
        if (!s["channel"]) r.error(s, p, "missing 'channel' (x, y, z, yaw, pitch or roll)");
        r.text(s, p, "channel", ch);
        m.channel = -1;
        for (int c = 0; c < 6; ++c)
          if (ch == channels[c]) m.channel = c;
        if (m.channel < 0 && s["channel"])
          r.error(s["channel"], Reader::join(p, "channel"), "unknown channel '" + ch + "' (x, y, z, yaw, pitch, roll)");
        if (!s["amplitude"]) r.error(s, p, "missing 'amplitude' (metres, or degrees for angles)");
        r.real(s, p, "amplitude", m.amplitude, -Reader::kMaxCoordinateM, Reader::kMaxCoordinateM,
               "-100 to 100 (m, or degrees for angles)");
        if (m.channel >= 3) m.amplitude = deg2rad(m.amplitude);
        r.positive(s, p, "period_s", m.period_s);
        r.angle_deg(s, p, "phase_deg", m.phase);
        for (const char* k : {"velocity", "angular_velocity_deg"})
          if (s[k]) r.error(s[k], Reader::join(p, k), "only used by type: linear");
        if (m.channel < 0) m.channel = 0;
      } else if (s["type"]) {
        r.error(s["type"], Reader::join(p, "type"), "unknown script type '" + type + "' (linear, oscillate)");
      }
      out.scripts.push_back(m);
    }
  }
}

void frame_range(Reader& r, const YAML::Node& m, const std::string& path, FrameRange& out) {
  const YAML::Node n = m["frames"];
  if (!n) return;
  auto v = r.numbers(n, Reader::join(path, "frames"), {2});
  if (!v) return;
  // Checked as doubles before the conversion: a number beyond int's range (2.99e108, found by
  // fuzz_scene) made int(...) undefined behaviour.
  const double first = (*v)[0], last = (*v)[1];
  const auto whole_frame = [](double x) { return x >= 0 && x <= double(std::numeric_limits<int>::max()) && x == std::floor(x); };
  if (!whole_frame(first) || !whole_frame(last) || last < first) {
    r.error(n, Reader::join(path, "frames"), "expected [first, last] frame numbers with 0 <= first <= last");
    return;
  }
  out.first = int(first);
  out.last = int(last);
}

// position (3 values, or 2 when on_table), ypr_deg, motion.
void pose(Reader& r, const YAML::Node& m, const std::string& path, PoseSpec& out, bool on_table, bool allow_gaze) {
  if (const YAML::Node p = m["position"]) {
    if (on_table) {
      if (auto v = r.coordinates(p, Reader::join(path, "position"), {2, 3})) out.position = {(*v)[0], (*v)[1], 0};
    } else if (auto v = r.place3(p, Reader::join(path, "position"))) {
      out.position = *v;
    }
  } else {
    r.error(m, path, on_table ? "missing 'position' ([x, y] on the table)" : "missing 'position' ([x, y, z], metres)");
  }
  if (m["ypr_deg"])
    if (auto v = r.ypr_deg(m["ypr_deg"], Reader::join(path, "ypr_deg"))) out.ypr = *v;
  if (allow_gaze && m["gaze_target"]) {
    if (m["ypr_deg"]) r.error(m["gaze_target"], Reader::join(path, "gaze_target"), "give either 'ypr_deg' or 'gaze_target', not both");
    out.gaze_target = r.place3(m["gaze_target"], Reader::join(path, "gaze_target"));
  }
  if (const YAML::Node mo = m["motion"]) motion(r, mo, Reader::join(path, "motion"), out.motion, allow_gaze);
}

void camera(Reader& r, const YAML::Node& n, CameraSpec& c) {
  const std::string p = "camera";
  if (!r.map(n, p, {"width", "height", "fx", "fy", "cx", "cy", "near_m", "mount", "T_R_K"})) return;
  Intrinsics& K = c.intrinsics;
  r.integer(n, p, "width", K.width, 8, 8192);
  r.integer(n, p, "height", K.height, 8, 8192);
  K.cx = (K.width - 1) / 2.0;
  K.cy = (K.height - 1) / 2.0;
  r.positive(n, p, "fx", K.fx);
  K.fy = K.fx;
  r.positive(n, p, "fy", K.fy);
  r.real(n, p, "cx", K.cx);
  r.real(n, p, "cy", K.cy);
  r.positive(n, p, "near_m", c.near_m);
  if (n["mount"] && n["T_R_K"]) r.error(n["T_R_K"], p + ".T_R_K", "give either 'mount' or 'T_R_K', not both");
  if (const YAML::Node m = n["mount"]) {
    const std::string mp = p + ".mount";
    if (r.map(m, mp, {"height_m", "tilt_deg", "forward_m", "yaw_deg"})) {
      double h = 0.575, tilt = deg2rad(26.0), fwd = 0, yaw = 0;
      r.real(m, mp, "height_m", h, -Reader::kMaxCoordinateM, Reader::kMaxCoordinateM, "-100 to 100 m");
      r.angle_deg(m, mp, "tilt_deg", tilt);
      r.real(m, mp, "forward_m", fwd, -Reader::kMaxCoordinateM, Reader::kMaxCoordinateM, "-100 to 100 m");
      r.angle_deg(m, mp, "yaw_deg", yaw);
      c.T_R_K = camera_mount(h, tilt, fwd, yaw);
    }
  }
  if (const YAML::Node t = n["T_R_K"]) {
    const std::string tp = p + ".T_R_K";
    if (r.map(t, tp, {"position", "ypr_deg"})) {
      Eigen::Vector3d pos = Eigen::Vector3d::Zero(), ypr = Eigen::Vector3d::Zero();
      if (t["position"])
        if (auto v = r.place3(t["position"], tp + ".position")) pos = *v;
      if (t["ypr_deg"])
        if (auto v = r.ypr_deg(t["ypr_deg"], tp + ".ypr_deg")) ypr = *v;
      c.T_R_K = pose_from_ypr(pos, ypr[0], ypr[1], ypr[2]);
    }
  }
}

void head(Reader& r, const YAML::Node& n, const std::string& p, HeadSpec& h, const fs::path& makehuman_dir,
          const YAML::Node& makehuman_dir_node) {
  if (!r.map(n, p, {"model", "depth_m", "width_m", "height_m", "nose_length_m", "nose_width_m", "neck_length_m",
                    "targets", "crop_height_m", "file", "scale", "ypr_deg", "color", "texture"}))
    return;
  std::string model = "parametric";
  r.text(n, p, "model", model);
  appearance(r, n, p, h.skin);
  auto only = [&](std::initializer_list<const char*> keys, const char* for_model) {
    for (const char* k : keys)
      if (n[k]) r.error(n[k], Reader::join(p, k), std::string("only used by model: ") + for_model);
  };
  if (model == "parametric") {
    h.model = HeadSpec::Model::parametric;
    ParametricHeadOptions& o = h.parametric;
    r.positive(n, p, "depth_m", o.depth_m);
    r.positive(n, p, "width_m", o.width_m);
    r.positive(n, p, "height_m", o.height_m);
    r.real(n, p, "nose_length_m", o.nose_length_m, 0.001, 0.1, "0.001 to 0.1");
    r.positive(n, p, "nose_width_m", o.nose_width_m);
    r.real(n, p, "neck_length_m", o.neck_length_m, 0, 1, "0 to 1");
    only({"targets", "crop_height_m"}, "makehuman");
    only({"file", "scale", "ypr_deg"}, "obj");
  } else if (model == "makehuman") {
    h.model = HeadSpec::Model::makehuman;
    only({"depth_m", "width_m", "height_m", "nose_length_m", "nose_width_m", "neck_length_m"}, "parametric");
    only({"file", "scale", "ypr_deg"}, "obj");
    r.real(n, p, "crop_height_m", h.makehuman.crop_height_m, -1, 1, "-1 to 1 m in MakeHuman's frame");
    const bool have_dir = fs::is_directory(makehuman_dir);
    if (!have_dir) {
      r.error(n["model"], Reader::join(p, "model"),
              "MakeHuman data folder '" + makehuman_dir.string() + "' does not exist" +
                  (makehuman_dir_node ? std::string(" (from makehuman_dir)")
                                      : std::string(" (set PERSPECTA_DATA, or makehuman_dir in the scene)")) +
                  "; use model: parametric to run without it");
    }
    if (const YAML::Node t = n["targets"]) {
      const std::string tp = Reader::join(p, "targets");
      if (!t.IsMap()) {
        r.error(t, tp, std::string("expected a map of target: weight, got ") + Reader::kind(t));
      } else {
        for (const auto& kv : t) {
          const std::string name = kv.first.Scalar();
          const std::string kp = Reader::join(tp, name);
          if (auto w = r.number(kv.second, kp)) h.makehuman.targets[name] = *w;
          std::string file = name;
          if (file.size() < 7 || file.compare(file.size() - 7, 7, ".target") != 0) file += ".target";
          if (have_dir && !fs::is_regular_file(makehuman_dir / "targets" / file))
            r.error(kv.first, kp, "no such MakeHuman target: " + (makehuman_dir / "targets" / file).string());
        }
      }
    }
  } else if (model == "obj") {
    h.model = HeadSpec::Model::obj;
    only({"depth_m", "width_m", "height_m", "nose_length_m", "nose_width_m", "neck_length_m"}, "parametric");
    only({"targets", "crop_height_m"}, "makehuman");
    if (!n["file"])
      r.error(n, p, "model: obj needs 'file'");
    else
      h.obj_file = r.file_path(n["file"], Reader::join(p, "file"));
    r.positive_at_most(n, p, "scale", h.obj_scale, 1e4, "at most 10000");
    if (n["ypr_deg"])
      if (auto v = r.ypr_deg(n["ypr_deg"], Reader::join(p, "ypr_deg"))) h.obj_ypr = *v;
  } else {
    r.error(n["model"], Reader::join(p, "model"), "unknown head model '" + model + "' (parametric, makehuman, obj)");
  }
}

}  // namespace

Scene parse_scene(const std::string& yaml_text, const fs::path& file, const SceneLoadOptions& options) {
  Reader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InvalidInput(yaml_syntax_error(e).located(file.string()));
  }
  Scene s;
  s.file = file;
  s.name = file.stem().string();
  // Defaults that read well in the colour image.
  s.room.floor.color = {150, 160, 170};
  {
    auto t = std::make_shared<Texture>();
    t->kind = Texture::Kind::checker;
    t->a = {160, 170, 180};
    t->b = {120, 130, 140};
    t->cells = 2;   // 0.5 m squares
    s.room.floor.texture = t;
  }
  s.room.walls.color = {200, 215, 225};

  if (!root.IsMap()) {
    r.error(root, "", std::string("a scene is a map of keys, got ") + Reader::kind(root));
    r.throw_if_errors();
  }
  r.map(root, "", {"name", "frames", "fps", "makehuman_dir", "camera", "robot", "room", "table", "barriers", "objects",
                   "people", "noise", "truth", "lighting"});
  r.text(root, "", "name", s.name);
  r.integer(root, "", "frames", s.frames, 1, 1 << 24);
  r.positive(root, "", "fps", s.fps);
  s.makehuman_dir = options.makehuman_dir;
  if (const YAML::Node m = root["makehuman_dir"]) {
    if (!m.IsScalar()) {
      r.error(m, "makehuman_dir", "expected a folder name");
    } else {
      fs::path d(m.Scalar());
      s.makehuman_dir = d.is_relative() ? file.parent_path() / d : d;
    }
  }
  if (const YAML::Node c = root["camera"]) camera(r, c, s.camera);

  if (const YAML::Node n = root["robot"]) {
    const std::string p = "robot";
    if (r.map(n, p, {"root_height_m", "position", "yaw_deg", "motion"})) {
      r.real(n, p, "root_height_m", s.robot.root_height_m, 0, 10, "0 to 10 m");
      if (n["position"])
        if (auto v = r.coordinates(n["position"], p + ".position", {2})) s.robot.x = (*v)[0], s.robot.y = (*v)[1];
      r.angle_deg(n, p, "yaw_deg", s.robot.yaw);
      if (n["motion"]) motion(r, n["motion"], p + ".motion", s.robot.motion, false);
    }
  }

  if (const YAML::Node n = root["room"]) {
    const std::string p = "room";
    if (n.IsScalar()) {
      r.boolean(root, "", "room", s.room.enabled);
    } else if (r.map(n, p, {"enabled", "centre", "size", "floor", "walls"})) {
      r.boolean(n, p, "enabled", s.room.enabled);
      if (n["centre"])
        if (auto v = r.coordinates(n["centre"], p + ".centre", {2})) s.room.centre = {(*v)[0], (*v)[1]};
      if (n["size"])
        if (auto v = r.place3(n["size"], p + ".size")) {
          if (v->minCoeff() <= 0)
            r.error(n["size"], p + ".size", "sizes must be > 0");
          else
            s.room.size = *v;
        }
      for (const char* part : {"floor", "walls"})
        if (const YAML::Node a = n[part])
          if (r.map(a, p + "." + part, {"color", "texture"}))
            appearance(r, a, p + "." + part, part[0] == 'f' ? s.room.floor : s.room.walls);
    }
  }

  if (const YAML::Node n = root["table"]) {
    const std::string p = "table";
    TableSpec t;
    t.appearance.color = {70, 110, 150};   // wood, BGR
    if (r.map(n, p, {"centre", "size", "yaw_deg", "top_thickness_m", "leg_width_m", "color", "texture"})) {
      if (n["centre"])
        if (auto v = r.coordinates(n["centre"], p + ".centre", {2})) t.centre = {(*v)[0], (*v)[1]};
      if (n["size"])
        if (auto v = r.place3(n["size"], p + ".size")) {
          if (v->minCoeff() <= 0)
            r.error(n["size"], p + ".size", "sizes must be > 0");
          else
            t.size = *v;
        }
      r.angle_deg(n, p, "yaw_deg", t.yaw);
      r.positive(n, p, "top_thickness_m", t.top_thickness_m);
      r.positive(n, p, "leg_width_m", t.leg_width_m);
      appearance(r, n, p, t.appearance);
      if (t.top_thickness_m >= t.size.z()) r.error(n, p, "top_thickness_m must be below the table height");
    }
    s.table = t;
  }

  if (const YAML::Node list = root["barriers"]) {
    if (!list.IsSequence()) r.error(list, "barriers", std::string("expected a list, got ") + Reader::kind(list));
    for (std::size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
      const std::string p = Reader::index("barriers", i);
      const YAML::Node n = list[i];
      BoxSpec b;
      b.name = "barrier" + std::to_string(i);
      b.appearance.color = {60, 60, 60};
      if (!r.map(n, p, {"name", "size", "on_table", "position", "ypr_deg", "color", "texture", "motion"})) continue;
      r.text(n, p, "name", b.name);
      if (!n["size"])
        r.error(n, p, "missing 'size' ([x, y, z], metres)");
      else if (auto v = r.place3(n["size"], p + ".size")) {
        if (v->minCoeff() <= 0)
          r.error(n["size"], p + ".size", "sizes must be > 0");
        else
          b.size = *v;
      }
      r.boolean(n, p, "on_table", b.on_table);
      if (b.on_table && !root["table"]) r.error(n["on_table"], p + ".on_table", "the scene has no table");
      pose(r, n, p, b.pose, b.on_table, false);
      appearance(r, n, p, b.appearance);
      s.barriers.push_back(b);
    }
  }

  if (const YAML::Node list = root["objects"]) {
    if (!list.IsSequence()) r.error(list, "objects", std::string("expected a list, got ") + Reader::kind(list));
    std::set<int> ids;
    for (std::size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
      const std::string p = Reader::index("objects", i);
      const YAML::Node n = list[i];
      ObjectSpec o;
      o.id = int(i);
      if (!r.map(n, p, {"id", "label", "shape", "size", "radius", "height", "mesh", "scale", "on_table", "position",
                        "ypr_deg", "color", "texture", "render", "frames", "motion"}))
        continue;
      r.integer(n, p, "id", o.id, 0);
      if (!ids.insert(o.id).second) r.error(n["id"] ? n["id"] : n, p + ".id", "id " + std::to_string(o.id) + " is used twice");
      if (!n["label"]) r.error(n, p, "missing 'label' (the object's class, e.g. clock)");
      r.text(n, p, "label", o.label);
      std::string shape;
      if (!n["shape"]) r.error(n, p, "missing 'shape' (box, cylinder, sphere or mesh)");
      r.text(n, p, "shape", shape);
      auto unused = [&](std::initializer_list<const char*> keys) {
        for (const char* k : keys)
          if (n[k]) r.error(n[k], p + "." + k, "not used by shape: " + shape);
      };
      if (shape == "box") {
        o.shape = Shape::box;
        if (!n["size"]) r.error(n, p, "shape: box needs 'size' ([x, y, z], metres)");
        else if (auto v = r.place3(n["size"], p + ".size")) {
          if (v->minCoeff() <= 0) r.error(n["size"], p + ".size", "sizes must be > 0");
          else o.size = *v;
        }
        unused({"radius", "height", "mesh", "scale"});
      } else if (shape == "cylinder") {
        o.shape = Shape::cylinder;
        if (!n["radius"] || !n["height"]) r.error(n, p, "shape: cylinder needs 'radius' and 'height' (metres)");
        r.positive_at_most(n, p, "radius", o.radius, Reader::kMaxCoordinateM, "at most 100 m");
        r.positive_at_most(n, p, "height", o.height, Reader::kMaxCoordinateM, "at most 100 m");
        unused({"size", "mesh", "scale"});
      } else if (shape == "sphere") {
        o.shape = Shape::sphere;
        if (!n["radius"]) r.error(n, p, "shape: sphere needs 'radius' (metres)");
        r.positive_at_most(n, p, "radius", o.radius, Reader::kMaxCoordinateM, "at most 100 m");
        unused({"size", "height", "mesh", "scale"});
      } else if (shape == "mesh") {
        o.shape = Shape::mesh;
        if (!n["mesh"]) r.error(n, p, "shape: mesh needs 'mesh' (an OBJ file)");
        else o.mesh_file = r.file_path(n["mesh"], p + ".mesh");
        r.positive_at_most(n, p, "scale", o.mesh_scale, 1e4, "at most 10000");
        unused({"size", "radius", "height"});
      } else if (n["shape"]) {
        r.error(n["shape"], p + ".shape", "unknown shape '" + shape + "' (box, cylinder, sphere, mesh)");
      }
      r.boolean(n, p, "on_table", o.on_table);
      if (o.on_table && !root["table"]) r.error(n["on_table"], p + ".on_table", "the scene has no table");
      pose(r, n, p, o.pose, o.on_table, false);
      appearance(r, n, p, o.appearance);
      r.boolean(n, p, "render", o.render);
      frame_range(r, n, p, o.frames);
      s.objects.push_back(o);
    }
  }

  if (const YAML::Node list = root["people"]) {
    if (!list.IsSequence()) r.error(list, "people", std::string("expected a list, got ") + Reader::kind(list));
    std::set<int> ids;
    for (std::size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
      const std::string p = Reader::index("people", i);
      const YAML::Node n = list[i];
      PersonSpec ps;
      ps.id = int(i);
      ps.name = "person" + std::to_string(i);
      ps.head.skin.color = named_colours().at("skin");
      ps.body.appearance.color = {140, 90, 50};
      if (!r.map(n, p, {"id", "name", "head", "body", "position", "ypr_deg", "gaze_target", "frames", "motion"})) continue;
      r.integer(n, p, "id", ps.id, 0);
      if (!ids.insert(ps.id).second) r.error(n["id"] ? n["id"] : n, p + ".id", "id " + std::to_string(ps.id) + " is used twice");
      r.text(n, p, "name", ps.name);
      if (const YAML::Node h = n["head"]) head(r, h, p + ".head", ps.head, s.makehuman_dir, root["makehuman_dir"]);
      if (const YAML::Node b = n["body"]) {
        const std::string bp = p + ".body";
        if (b.IsScalar()) {
          r.boolean(n, p, "body", ps.body.enabled);
        } else if (r.map(b, bp, {"enabled", "shoulder_width_m", "depth_m", "height_m", "neck_drop_m", "back_offset_m",
                                 "yaw_deg", "color", "texture"})) {
          r.boolean(b, bp, "enabled", ps.body.enabled);
          r.positive(b, bp, "shoulder_width_m", ps.body.shoulder_width_m);
          r.positive(b, bp, "depth_m", ps.body.depth_m);
          r.positive(b, bp, "height_m", ps.body.height_m);
          r.real(b, bp, "neck_drop_m", ps.body.neck_drop_m, 0, 1, "0 to 1 m");
          r.real(b, bp, "back_offset_m", ps.body.back_offset_m, -1, 1, "-1 to 1 m");
          if (b["yaw_deg"]) {
            double y = 0;
            r.angle_deg(b, bp, "yaw_deg", y);
            ps.body.yaw = y;
          }
          appearance(r, b, bp, ps.body.appearance);
        }
      }
      pose(r, n, p, ps.pose, false, true);
      frame_range(r, n, p, ps.frames);
      s.people.push_back(ps);
    }
  }

  if (const YAML::Node n = root["noise"]) {
    const std::string p = "noise";
    DepthNoiseParams& d = s.noise;
    if (r.map(n, p, {"sigma_const_m", "sigma_quad_per_m", "quantise", "baseline_m", "subpixel", "min_range_m",
                     "max_range_m", "edge_jump", "edge_width_px", "max_incidence_deg", "dropout_probability"})) {
      r.real(n, p, "sigma_const_m", d.sigma_const_m, 0, 1, "0 to 1 m");
      r.real(n, p, "sigma_quad_per_m", d.sigma_quad_per_m, 0, 1, "0 to 1 per m");
      r.boolean(n, p, "quantise", d.quantise);
      r.positive(n, p, "baseline_m", d.baseline_m);
      r.positive(n, p, "subpixel", d.subpixel);
      r.real(n, p, "min_range_m", d.min_range_m, 0, 100, "0 to 100 m");
      r.real(n, p, "max_range_m", d.max_range_m, 0, 100, "0 to 100 m");
      r.real(n, p, "edge_jump", d.edge_jump, 0, 10, "0 (off) to 10, a fraction of the depth");
      r.integer(n, p, "edge_width_px", d.edge_width_px, 0, 16);
      r.real(n, p, "max_incidence_deg", d.max_incidence_deg, 0, 90, "0 to 90 degrees");
      r.real(n, p, "dropout_probability", d.dropout_probability, 0, 1, "0 to 1");
      if (d.min_range_m >= d.max_range_m) r.error(n, p, "min_range_m must be below max_range_m");
    }
  }
  if (const YAML::Node n = root["truth"]) {
    const std::string p = "truth";
    if (r.map(n, p, {"theta_deg", "skeleton_noise_m"})) {
      double th = rad2deg(s.truth.theta);
      r.real(n, p, "theta_deg", th, 0, 90, "0 to 90 degrees");
      s.truth.theta = deg2rad(th);
      r.real(n, p, "skeleton_noise_m", s.truth.skeleton_noise_m, 0, 1, "0 to 1 m");
    }
  }
  if (const YAML::Node n = root["lighting"]) {
    const std::string p = "lighting";
    if (r.map(n, p, {"direction", "ambient", "diffuse", "background"})) {
      if (n["direction"])
        if (auto v = r.vec3(n["direction"], p + ".direction")) {
          if (v->norm() < 1e-9)
            r.error(n["direction"], p + ".direction", "must not be zero");
          else
            s.lighting.direction_W = v->normalized();
        }
      r.real(n, p, "ambient", s.lighting.ambient, 0, 1, "0 to 1");
      r.real(n, p, "diffuse", s.lighting.diffuse, 0, 1, "0 to 1");
      if (n["background"])
        if (auto c = colour(r, n["background"], p + ".background")) s.lighting.background = *c;
    }
  }
  r.throw_if_errors();
  return s;
}

Scene load_scene(const fs::path& file, const SceneLoadOptions& options) {
  std::ifstream in(file);
  if (!in) throw InvalidInput(file.string() + ": cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), file, options);
}

}  // namespace perspecta::synthetic
