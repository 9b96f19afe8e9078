#include "perspecta/synthetic/scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <Eigen/Core>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"

namespace perspecta::synthetic {

namespace {

// SplitMix64 with its own uniform mapping: the same numbers on every standard library
// (std:: distributions are implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double a, double b) { return a + (b - a) * double(next() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }   // [lo, hi]
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::uint64_t state_;
};

// An oriented rectangle on the table plane (a footprint).
struct Footprint {
  Eigen::Vector2d centre;
  double yaw = 0;
  Eigen::Vector2d half;   // half extents along the rotated x and y
};

// Separating-axis test: true when the rectangles come closer than `gap`.
bool overlap(const Footprint& a, const Footprint& b, double gap) {
  const Eigen::Vector2d d = b.centre - a.centre;
  const Eigen::Vector2d ax[4] = {{std::cos(a.yaw), std::sin(a.yaw)}, {-std::sin(a.yaw), std::cos(a.yaw)},
                                 {std::cos(b.yaw), std::sin(b.yaw)}, {-std::sin(b.yaw), std::cos(b.yaw)}};
  for (const Eigen::Vector2d& n : ax) {
    const double ra = a.half.x() * std::abs(n.dot(ax[0])) + a.half.y() * std::abs(n.dot(ax[1]));
    const double rb = b.half.x() * std::abs(n.dot(ax[2])) + b.half.y() * std::abs(n.dot(ax[3]));
    if (std::abs(d.dot(n)) > ra + rb + gap) return false;
  }
  return true;
}

// The known classes the synthetic world renders (as in configs/scenes): shape, size
// ranges, colour. `lying`: a cylinder on its side (pitch 90 degrees).
struct ObjectClass {
  const char* label;
  char shape;   // 'b' box, 'c' cylinder, 's' sphere
  bool lying;
  double a0, a1, b0, b1, c0, c1;   // box: x, y, z; cylinder: radius, height; sphere: radius
  const char* colour;
};
constexpr ObjectClass kClasses[] = {
    {"clock", 'c', true, 0.07, 0.09, 0.03, 0.05, 0, 0, "white"},
    {"cup", 'c', false, 0.035, 0.045, 0.08, 0.11, 0, 0, "orange"},
    {"book", 'b', false, 0.14, 0.16, 0.20, 0.24, 0.03, 0.05, "blue"},
    {"ball", 's', false, 0.05, 0.07, 0, 0, 0, 0, "red"},
    {"bottle", 'c', false, 0.03, 0.04, 0.18, 0.24, 0, 0, "green"},
    {"toy_car", 'b', false, 0.11, 0.13, 0.055, 0.065, 0.045, 0.055, "purple"},
    {"pen", 'c', true, 0.01, 0.014, 0.14, 0.17, 0, 0, "navy"},
    {"joystick", 'b', false, 0.11, 0.13, 0.11, 0.13, 0.09, 0.11, "black"},
};

struct Table {
  Eigen::Vector2d centre;
  Eigen::Vector3d size;   // length (x), width (y), height of the top
  Footprint footprint() const { return {centre, 0.0, size.head<2>() / 2}; }
  bool holds(const Footprint& f, double margin) const {   // f lies on the top, `margin` inside
    const double c = std::cos(f.yaw), s = std::sin(f.yaw);
    const double ex = std::abs(c) * f.half.x() + std::abs(s) * f.half.y();
    const double ey = std::abs(s) * f.half.x() + std::abs(c) * f.half.y();
    return std::abs(f.centre.x() - centre.x()) + ex <= size.x() / 2 - margin &&
           std::abs(f.centre.y() - centre.y()) + ey <= size.y() / 2 - margin;
  }
  double distance(const Eigen::Vector2d& p) const {   // from the top's rectangle (0 inside)
    const Eigen::Vector2d q = ((p - centre).cwiseAbs() - size.head<2>() / 2).cwiseMax(0.0);
    return q.norm();
  }
};

struct PlacedObject {
  const ObjectClass* cls;
  double a, b, c, yaw;
  Footprint foot;
  Eigen::Vector3d centre;   // world frame
};
struct PlacedBox {
  Eigen::Vector3d size;
  Footprint foot;
  Eigen::Vector3i rgb;
};
struct Person {
  Eigen::Vector3d head;   // head centre G
  std::vector<std::pair<int, Eigen::Vector3d>> gaze;   // keyframes: frame, target
  Eigen::Vector3i body_rgb;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", std::abs(v) < 5e-5 ? 0.0 : v);
  std::string s(b);
  while (s.size() > 1 && s.back() == '0' && s[s.size() - 2] != '.') s.pop_back();
  return s;
}
std::string vec(std::initializer_list<double> v) {
  std::string s = "[";
  for (double x : v) s += (s.size() > 1 ? ", " : "") + num(x);
  return s + "]";
}
std::string rgb(const Eigen::Vector3i& c) {
  return "[" + std::to_string(c.x()) + ", " + std::to_string(c.y()) + ", " + std::to_string(c.z()) + "]";
}

class Generator {
 public:
  Generator(std::uint64_t seed, const SceneGeneratorOptions& o) : seed_(seed), o_(o), rng_(seed) {}

  std::string run() {
    table_.centre = {1.05 + rng_.uniform(-0.05, 0.1), rng_.uniform(-0.1, 0.1)};
    table_.size = {rng_.uniform(0.9, 1.3), rng_.uniform(0.8, 1.2), rng_.uniform(0.72, 0.78)};
    const int people = rng_.integer(o_.min_people, o_.max_people);
    for (int j = 0; j < people; ++j) place_person();
    const int objects = rng_.integer(o_.min_objects, o_.max_objects);
    for (int i = 0; i < objects; ++i) place_object();
    const int occluders = rng_.integer(o_.min_occluders, o_.max_occluders);
    for (int k = 0; k < occluders; ++k) {
      if (o_.kind == SceneKind::cluttered_table && rng_.chance(o_.grazing_share) && !people_.empty())
        place_across_a_line();
      else if (o_.kind == SceneKind::cluttered_table)
        place_beside_an_object();
      else
        place_on_table();
    }
    for (Person& p : people_) plan_gaze(p);
    return yaml();
  }

 private:
  bool free(const Footprint& f, double gap) const {
    for (const auto& o : objects_)
      if (overlap(o.foot, f, gap)) return false;
    for (const auto& b : boxes_)
      if (overlap(b.foot, f, gap)) return false;
    return true;
  }

  void place_person() {
    for (int tries = 0; tries < 200; ++tries) {
      const double gap = rng_.uniform(o_.min_table_gap_m, o_.max_table_gap_m);
      const Eigen::Vector2d c = table_.centre, h = table_.size.head<2>() / 2;
      Eigen::Vector2d p;
      const int side = rng_.integer(0, 3);   // far end twice as likely as each side
      if (side <= 1)
        p = {c.x() + h.x() + gap, c.y() + rng_.uniform(-h.y(), h.y())};
      else
        p = {rng_.uniform(c.x(), c.x() + h.x()), c.y() + (side == 2 ? 1 : -1) * (h.y() + gap)};
      if (std::abs(std::atan2(p.y(), p.x())) > deg2rad(27.0)) continue;   // inside the camera's view
      if (table_.distance(p) < o_.min_table_gap_m) continue;
      bool clear = true;
      for (const auto& q : people_) clear = clear && (q.head.head<2>() - p).norm() >= 0.56;   // 0.55 after rounding
      if (!clear) continue;
      Person person;
      person.head = {p.x(), p.y(), rng_.uniform(1.08, 1.3)};
      person.body_rgb = {rng_.integer(40, 200), rng_.integer(40, 200), rng_.integer(40, 200)};
      people_.push_back(person);
      return;
    }
  }

  void place_object() {
    for (int tries = 0; tries < 300; ++tries) {
      const ObjectClass& k = kClasses[rng_.integer(0, int(std::size(kClasses)) - 1)];
      PlacedObject o{&k, rng_.uniform(k.a0, k.a1), rng_.uniform(k.b0, k.b1), rng_.uniform(k.c0, k.c1),
                     rng_.uniform(-180, 180), {}, {}};
      Eigen::Vector2d half;
      double height;   // of the centre above the top
      if (k.shape == 'b') half = {o.a / 2, o.b / 2}, height = o.c / 2;
      else if (k.shape == 's') half = {o.a, o.a}, height = o.a;
      else if (k.lying) half = {o.b / 2, o.a}, height = o.a;
      else half = {o.a, o.a}, height = o.b / 2;
      const Eigen::Vector2d h = table_.size.head<2>() / 2;
      const Eigen::Vector2d p(table_.centre.x() + rng_.uniform(-h.x(), h.x()),
                              table_.centre.y() + rng_.uniform(-h.y(), h.y()));
      o.foot = {p, deg2rad(o.yaw), half};
      if (!table_.holds(o.foot, 0.03) || !free(o.foot, 0.01)) continue;
      o.centre = {p.x(), p.y(), table_.size.z() + height};
      objects_.push_back(o);
      return;
    }
  }

  bool add_box(const Eigen::Vector3d& size, const Eigen::Vector2d& at, double yaw_rad) {
    const Footprint f{at, yaw_rad, size.head<2>() / 2};
    if (!table_.holds(f, 0.0) || !free(f, 0.01)) return false;
    const int g = rng_.integer(70, 200);
    boxes_.push_back({size, f, {g, g, rng_.integer(70, 200)}});
    return true;
  }

  void place_on_table() {
    for (int tries = 0; tries < 200; ++tries) {
      const Eigen::Vector3d size(rng_.uniform(0.02, 0.08), rng_.uniform(0.10, 0.35), rng_.uniform(0.10, 0.32));
      const Eigen::Vector2d h = table_.size.head<2>() / 2;
      const Eigen::Vector2d p(table_.centre.x() + rng_.uniform(-h.x(), h.x()),
                              table_.centre.y() + rng_.uniform(-h.y(), h.y()));
      if (add_box(size, p, deg2rad(rng_.uniform(-40, 40)))) return;
    }
  }

  // A board across the line from a head to an object, whose side edge or top passes
  // within grazing_offset_m of the line (on either side): the truth decides.
  void place_across_a_line() {
    for (int tries = 0; tries < 200 && !objects_.empty(); ++tries) {
      const Person& person = people_[std::size_t(rng_.integer(0, int(people_.size()) - 1))];
      const PlacedObject& target = objects_[std::size_t(rng_.integer(0, int(objects_.size()) - 1))];
      const Eigen::Vector3d nose = person.head + 0.1 * (target.centre - person.head).normalized();   // roughly
      const Eigen::Vector3d p = target.centre + rng_.uniform(0.25, 0.75) * (nose - target.centre);
      const Eigen::Vector2d d = (nose - target.centre).head<2>().normalized();
      const Eigen::Vector2d n(-d.y(), d.x());
      const double above = p.z() - table_.size.z();   // the line's height over the top at p
      const double t = rng_.uniform(0.02, 0.05), w = rng_.uniform(0.10, 0.30);
      const double offset = rng_.uniform(-o_.grazing_offset_m, o_.grazing_offset_m);
      const double yaw = std::atan2(d.y(), d.x()) + deg2rad(rng_.uniform(-25, 25));
      Eigen::Vector2d at;
      double height;
      if (rng_.chance(0.5)) {   // a side edge at `offset` from the line
        const double s = rng_.chance(0.5) ? 1.0 : -1.0;
        at = p.head<2>() + n * (s * (w / 2 + offset));
        height = std::min(0.45, above + rng_.uniform(0.03, 0.15));
      } else {                  // the top at `offset` below or above the line
        at = p.head<2>() + n * rng_.uniform(-w / 4, w / 4);
        height = above + offset;
      }
      if (height < 0.03 || height > 0.45) continue;
      if (add_box({t, w, height}, at, yaw)) return;
    }
  }

  // A box or board standing 1-6 cm from an object.
  void place_beside_an_object() {
    for (int tries = 0; tries < 200 && !objects_.empty(); ++tries) {
      const PlacedObject& o = objects_[std::size_t(rng_.integer(0, int(objects_.size()) - 1))];
      const double a = rng_.uniform(-kPi, kPi);
      const Eigen::Vector3d size(rng_.uniform(0.02, 0.10), rng_.uniform(0.08, 0.30), rng_.uniform(0.08, 0.32));
      const Eigen::Vector2d dir(std::cos(a), std::sin(a));
      const double reach = o.foot.half.norm() + rng_.uniform(0.01, 0.06) + size.x() / 2;
      if (add_box(size, o.foot.centre + reach * dir, a)) return;
    }
  }

  // Keyframes turning the head from object to object: one object per ~30 frames (at most
  // four), held, then a 10-frame turn to the next.
  void plan_gaze(Person& p) {
    if (objects_.empty()) return;
    const int f = o_.frames;
    const int n = std::clamp(f / 30, 1, 4);
    int previous = -1;
    for (int k = 0; k < n; ++k) {
      int i = rng_.integer(0, int(objects_.size()) - 1);
      if (i == previous && objects_.size() > 1) i = (i + 1) % int(objects_.size());
      previous = i;
      const int b0 = k * f / n, b1 = (k + 1) * f / n;
      const int start = k == 0 ? 0 : b0 + 5, end = k == n - 1 ? f - 1 : b1 - 5;
      p.gaze.emplace_back(start, objects_[std::size_t(i)].centre);
      if (end > start) p.gaze.emplace_back(end, objects_[std::size_t(i)].centre);
    }
  }

  std::string yaml() const {
    std::ostringstream y;
    y << "# Generated by scene_generator --kind " << to_string(o_.kind) << " --seed " << seed_
      << " --frames " << o_.frames << " (perspecta::synthetic::generate_table_scene); uncurated.\n"
      << "name: " << to_string(o_.kind) << "_" << seed_ << "\nframes: " << o_.frames << "\nfps: 30\n"
      << "robot: { root_height_m: 0.85 }\ncamera: { mount: { height_m: 0.575, tilt_deg: 26 } }\n"
      << "room: { centre: [1.5, 0.0], size: [6.0, 5.0, 3.0] }\n"
      << "table: { centre: " << vec({table_.centre.x(), table_.centre.y()})
      << ", size: " << vec({table_.size.x(), table_.size.y(), table_.size.z()}) << ", color: wood }\n";
    if (!boxes_.empty()) y << "barriers:\n";
    for (std::size_t k = 0; k < boxes_.size(); ++k) {
      const PlacedBox& b = boxes_[k];
      y << "  - { name: occluder" << k << ", size: " << vec({b.size.x(), b.size.y(), b.size.z()})
        << ", on_table: true, position: " << vec({b.foot.centre.x(), b.foot.centre.y()})
        << ", ypr_deg: " << vec({rad2deg(b.foot.yaw), 0, 0}) << ", color: " << rgb(b.rgb) << " }\n";
    }
    if (!objects_.empty()) y << "objects:\n";
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      const PlacedObject& o = objects_[i];
      y << "  - { id: " << i << ", label: " << o.cls->label << ", ";
      if (o.cls->shape == 'b') y << "shape: box, size: " << vec({o.a, o.b, o.c});
      else if (o.cls->shape == 's') y << "shape: sphere, radius: " << num(o.a);
      else y << "shape: cylinder, radius: " << num(o.a) << ", height: " << num(o.b);
      y << ", on_table: true, position: " << vec({o.foot.centre.x(), o.foot.centre.y()})
        << ", ypr_deg: " << vec({o.yaw, o.cls->lying ? 90.0 : 0.0, 0}) << ", color: " << o.cls->colour << " }\n";
    }
    if (!people_.empty()) y << "people:\n";
    for (std::size_t j = 0; j < people_.size(); ++j) {
      const Person& p = people_[j];
      y << "  - id: " << j << "\n    name: person" << j << "\n    head: { model: parametric }\n"
        << "    body: { color: " << rgb(p.body_rgb) << " }\n"
        << "    position: " << vec({p.head.x(), p.head.y(), p.head.z()}) << "\n";
      if (p.gaze.size() == 1) {
        const Eigen::Vector3d& g = p.gaze.front().second;
        y << "    gaze_target: " << vec({g.x(), g.y(), g.z()}) << "\n";
      } else if (p.gaze.size() > 1) {
        y << "    motion:\n      keyframes:\n";
        for (const auto& [frame, g] : p.gaze)
          y << "        - { frame: " << frame << ", gaze_target: " << vec({g.x(), g.y(), g.z()}) << " }\n";
      }
    }
    return y.str();
  }

  std::uint64_t seed_;
  SceneGeneratorOptions o_;
  Random rng_;
  Table table_;
  std::vector<PlacedObject> objects_;
  std::vector<PlacedBox> boxes_;
  std::vector<Person> people_;
};

void check(bool ok, const std::string& what) {
  if (!ok) throw InvalidInput("scene generator: " + what);
}

}  // namespace

SceneKind scene_kind_from_string(const std::string& kind) {
  if (kind == "people" || kind == "people_around_table") return SceneKind::people_around_table;
  if (kind == "clutter" || kind == "cluttered_table") return SceneKind::cluttered_table;
  throw InvalidInput("scene generator: unknown kind '" + kind +
                     "' (expected people_around_table / people, or cluttered_table / clutter)");
}

const char* to_string(SceneKind kind) {
  return kind == SceneKind::people_around_table ? "people_around_table" : "cluttered_table";
}

SceneGeneratorOptions SceneGeneratorOptions::defaults(SceneKind kind) {
  SceneGeneratorOptions o;
  o.kind = kind;
  if (kind == SceneKind::cluttered_table) {
    o.frames = 3;
    o.min_people = 1, o.max_people = 2;
    o.min_objects = 6, o.max_objects = 10;
    o.min_occluders = 2, o.max_occluders = 4;
    o.min_table_gap_m = 0.27, o.max_table_gap_m = 0.35;   // close to the table
  }
  return o;
}

std::string generate_table_scene(std::uint64_t seed, const SceneGeneratorOptions& o) {
  check(o.frames >= 1 && o.frames <= 100000, "frames must be 1 to 100000, got " + std::to_string(o.frames));
  check(o.min_people >= 0 && o.min_people <= o.max_people && o.max_people <= 3,
        "people must satisfy 0 <= min_people <= max_people <= 3");
  check(o.min_objects >= 1 && o.min_objects <= o.max_objects && o.max_objects <= 12,
        "objects must satisfy 1 <= min_objects <= max_objects <= 12");
  check(o.min_occluders >= 0 && o.min_occluders <= o.max_occluders && o.max_occluders <= 6,
        "occluders must satisfy 0 <= min_occluders <= max_occluders <= 6");
  check(o.min_table_gap_m >= 0.25 && o.min_table_gap_m <= o.max_table_gap_m && o.max_table_gap_m <= 1.0,
        "table gaps must satisfy 0.25 <= min_table_gap_m <= max_table_gap_m <= 1 (metres; a torso needs 0.25)");
  check(o.grazing_share >= 0 && o.grazing_share <= 1, "grazing_share must be 0 to 1");
  check(o.grazing_offset_m >= 0 && o.grazing_offset_m <= 0.2, "grazing_offset_m must be 0 to 0.2 m");
  return Generator(seed, o).run();
}

}  // namespace perspecta::synthetic
