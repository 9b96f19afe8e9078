#include "training_tables.hpp"

#include <random>
#include <set>
#include <sstream>

#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"

namespace perspecta::objects {

const std::vector<std::string>& known_object_lines() {
  // As in configs/scenes/two_people_table.yaml, fig6*.yaml and fig7*.yaml.
  static const std::vector<std::string> lines = {
      "label: clock, shape: cylinder, radius: 0.08, height: 0.04, color: white, pitch: 90, "
      "texture: { type: stripes, colors: [white, black], cells: 12 }",
      "label: clock, shape: cylinder, radius: 0.09, height: 0.05, color: white, pitch: 90, "
      "texture: { type: stripes, colors: [[250, 250, 250], [30, 30, 30]], cells: 12 }",
      "label: cup, shape: cylinder, radius: 0.04, height: 0.10, color: orange",
      "label: book, shape: box, size: [0.15, 0.22, 0.04], color: blue, "
      "texture: { type: stripes, colors: [[40, 60, 200], [230, 230, 230]], cells: 5 }",
      "label: ball, shape: sphere, radius: 0.06, color: red, texture: { type: checker, colors: [red, white], cells: 6 }",
      "label: bottle, shape: cylinder, radius: 0.035, height: 0.22, color: green",
      "label: toy_car, shape: box, size: [0.12, 0.06, 0.05], color: purple",
      "label: pen, shape: cylinder, radius: 0.012, height: 0.16, color: blue, pitch: 90",
      "label: joystick, shape: box, size: [0.12, 0.12, 0.10], color: black",
      "label: toy, shape: sphere, radius: 0.06, color: red, texture: { type: checker, colors: [red, yellow], cells: 6 }",
  };
  return lines;
}

std::vector<std::string> known_object_classes() {
  std::set<std::string> s;
  for (const auto& l : known_object_lines()) s.insert(l.substr(7, l.find(',') - 7));
  return {s.begin(), s.end()};
}

std::string random_table_scene(std::uint64_t seed, int frames) {
  std::mt19937_64 rng(seed);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](std::size_t n) { return std::size_t(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)); };
  std::ostringstream y;
  const double width = u(1.0, 1.2);
  y << "name: train_table_" << seed << "\nframes: " << frames << "\nrobot: { root_height_m: 0.85 }\n"
    << "camera: { mount: { height_m: 0.575, tilt_deg: 26 } }\n"
    << "table: { centre: [1.05, 0.0], size: [1.2, " << width << ", 0.75], color: wood }\n";
  std::vector<Eigen::Vector2d> at;
  auto free_spot = [&](double clearance, double x0, double x1) {
    for (int tries = 0; tries < 300; ++tries) {
      const Eigen::Vector2d p(u(x0, x1), u(-width / 2 + 0.1, width / 2 - 0.1));
      bool ok = true;
      for (const auto& q : at) ok = ok && (p - q).norm() > clearance;
      if (ok) return at.push_back(p), true;
    }
    return false;
  };
  // 0-1 occluders: a board standing on its long edge, or a tall box.
  if (pick(3) > 0 && free_spot(0.3, 0.7, 1.5)) {
    const bool board = pick(2) == 0;
    const Eigen::Vector3d size = board ? Eigen::Vector3d(0.02, u(0.25, 0.45), u(0.15, 0.32))
                                       : Eigen::Vector3d(u(0.06, 0.12), u(0.15, 0.25), u(0.25, 0.34));
    y << "barriers:\n  - { name: occluder, size: [" << size.x() << ", " << size.y() << ", " << size.z()
      << "], on_table: true, position: [" << at.back().x() << ", " << at.back().y() << "], ypr_deg: [" << u(-30, 30)
      << ", 0, 0], color: [" << int(u(60, 240)) << ", " << int(u(60, 240)) << ", " << int(u(60, 240)) << "] }\n";
  }
  y << "objects:\n";
  const int n = 4 + int(pick(5));
  const auto& lines = known_object_lines();
  for (int id = 0; id < n; ++id) {
    if (!free_spot(0.2, 0.6, 1.55)) break;
    std::string line = lines[pick(lines.size())];
    double pitch = 0;
    if (auto k = line.find(", pitch: 90"); k != std::string::npos) line.erase(k, 11), pitch = 90;
    y << "  - { id: " << id << ", " << line << ", on_table: true, position: [" << at.back().x() << ", "
      << at.back().y() << "], ypr_deg: [" << u(-90, 90) << ", " << pitch << ", 0] }\n";
  }
  // Half the scenes: a person at the far end, looking at the table.
  if (pick(2) == 0) {
    y << "people:\n  - { id: 0, name: p, head: { model: parametric }, body: { yaw_deg: 180 }, position: ["
      << u(1.95, 2.05) << ", " << u(-0.4, 0.4) << ", " << u(1.15, 1.25) << "], gaze_target: [1.1, 0.0, 0.8] }\n";
  }
  return y.str();
}

std::vector<LabelledFrame> render_table_scene(const std::string& yaml, const std::string& name, int frames,
                                              std::uint64_t seed) {
  synthetic::World world(synthetic::parse_scene(yaml, name));
  std::vector<LabelledFrame> out;
  for (int k = 0; k < frames; ++k) {
    synthetic::RenderedFrame r = world.render(k, true, seed, false);
    RgbdFrame f;
    f.index = k;
    f.rgb = std::move(r.buffers.rgb);
    f.depth = std::move(r.buffers.depth);
    f.intrinsics = r.intrinsics;
    f.T_R_K = r.T_R_K;
    LabelledFrame l;
    l.cloud = std::make_shared<PointCloud>(cloud_from_frame(f));
    l.truth = std::make_shared<SceneTruth>(synthetic::to_scene_truth(world.truth(k, seed)));
    const Eigen::Isometry3d T_R_W = (world.T_W_R(k)).inverse();
    for (const auto& b : world.scene().barriers) {
      Object o;
      o.label = kOccluderLabel;
      o.position_R = T_R_W * b.pose.position;
      l.occluders.push_back(o);
    }
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace perspecta::objects
