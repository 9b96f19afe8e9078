// Issue 12, step 1: why do the tracers fail on the generated scenes? For every pair a
// tracer gets wrong on the accuracy table's generated scenes (same seeds, noise, frames),
// the geometry: what the true segment hits (blocker, entry and exit), where the tracer
// stopped, and what the camera observed there (the exact rendered depth and labels).
// Each failure is put in one class; the counts per class are printed (and the first
// pairs of each class in full) and asserted at their measured level.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "perspecta/geometry.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/synthetic_world_node.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

using namespace perspecta;

namespace {

constexpr std::uint64_t kFirstEvaluationSeed = 1001;   // as test_accuracy_table.cpp
constexpr int kEvaluationScenes = 100;
constexpr std::uint64_t kNoiseSeed = 3;
constexpr double kOnBand = 0.01;   // a point within 1 cm of the exact depth is on the observed surface

// What the camera observed at a point (exact depth, no noise): where the point lies
// relative to the first surface along its camera ray.
enum class Seen { outside, nothing, front, on, shadow };
const char* to_string(Seen s) {
  switch (s) {
    case Seen::outside: return "outside-view";
    case Seen::nothing: return "no-depth";
    case Seen::front: return "in-front";
    case Seen::on: return "on-surface";
    case Seen::shadow: return "in-shadow";
  }
  return "?";
}

struct Camera {
  const synthetic::RenderedFrame* frame;
  Eigen::Isometry3d T_K_W;
  struct Look {
    Seen seen = Seen::outside;
    std::uint16_t label = 0;
    double depth = 0, x = 0;   // exact measured depth, the point's depth
  };
  Look look(const Eigen::Vector3d& p_W) const {
    Look l;
    const Eigen::Vector3d p_K = T_K_W * p_W;
    l.x = p_K.x();
    if (!(p_K.x() > 0.05)) return l;
    const Eigen::Vector3d p_C = R_body_optical().transpose() * p_K;
    const Eigen::Vector2d uv = frame->intrinsics.project_optical(p_C);
    const long u = std::lround(uv.x()), v = std::lround(uv.y());
    const auto& d = frame->buffers.depth;
    if (u < 0 || v < 0 || u >= d.width || v >= d.height) return l;
    l.depth = d.at(int(u), int(v));
    l.label = frame->buffers.label.at(int(u), int(v));
    if (!(l.depth > 0)) {
      l.seen = Seen::nothing;
      return l;
    }
    l.seen = l.x < l.depth - kOnBand ? Seen::front : l.x > l.depth + kOnBand ? Seen::shadow : Seen::on;
    return l;
  }
};

std::string label_name(std::uint16_t label, int viewer) {
  if (label == 0) return "none";
  if (label == synthetic::kLabelRoom) return "room";
  if (label == synthetic::kLabelTable) return "table";
  if (label >= synthetic::kLabelPerson) return int(label) - synthetic::kLabelPerson == viewer ? "viewer" : "other person";
  if (label >= synthetic::kLabelObject) return "object " + std::to_string(label - synthetic::kLabelObject);
  if (label >= synthetic::kLabelBarrier) return "barrier " + std::to_string(label - synthetic::kLabelBarrier);
  return "label " + std::to_string(label);
}

std::string v3(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f %.3f %.3f)", p.x(), p.y(), p.z());
  return b;
}

struct Classes {
  std::map<std::string, int> count;
  std::map<std::string, std::vector<std::string>> examples;
  void add(const std::string& c, const std::string& detail) {
    ++count[c];
    if (examples[c].size() < 3) examples[c].push_back(detail);
  }
};

using Factory = std::function<std::unique_ptr<Node>()>;

}  // namespace

TEST(OcclusionFailures, ClassifyGeneratedSceneFailures) {
  const std::filesystem::path dir = perspecta::testing::fresh_test_dir("occlusion", "failures");
  const std::vector<std::pair<std::string, Factory>> tracers = {
      {"voxel_traversal", [] { return std::make_unique<occlusion::VoxelTraversalTracer>(); }},
      {"surface_march", [] { return std::make_unique<occlusion::SurfaceMarchTracer>(); }},
  };
  std::map<std::string, Classes> classes;   // tracer -> classes
  std::vector<int> shadow_visible(12, 0), shadow_blocked(12, 0);   // 1 cm bins, >= 10 cm, never in shadow
  for (int s = 0; s < kEvaluationScenes; ++s) {
    const std::uint64_t seed = kFirstEvaluationSeed + std::uint64_t(s);
    const auto file = dir / ("cluttered_table_" + std::to_string(seed) + ".yaml");
    std::ofstream(file) << synthetic::generate_table_scene(
        seed, synthetic::SceneGeneratorOptions::defaults(synthetic::SceneKind::cluttered_table));
    perspecta::testing::Harness camera(std::make_unique<synthetic::SyntheticWorldNode>(), "camera");
    camera.param("scene", ParamValue(file.string())).param("noise", ParamValue(true)).seed(kNoiseSeed).open();
    const synthetic::World& world = *dynamic_cast<synthetic::SyntheticWorldNode&>(camera.node()).world();
    std::vector<std::unique_ptr<perspecta::testing::Harness>> t;
    for (const auto& [name, make] : tracers) {
      t.push_back(std::make_unique<perspecta::testing::Harness>(make(), "tracer"));
      t.back()->open();
    }
    for (std::int64_t k = 0; camera.tick(); ++k) {
      auto cloud = camera.output<PointCloud>("cloud");
      auto truth = camera.output<SceneTruth>("truth");
      const synthetic::FrameTruth ft = world.truth(k, kNoiseSeed);
      const synthetic::RenderedFrame exact = world.render(k, false, kNoiseSeed, true);
      const Camera cam{&exact, (exact.T_W_R * exact.T_R_K).inverse()};
      const Eigen::Isometry3d T_W_K = cam.T_K_W.inverse();
      // Scene object index of each truth object, person index of each head (by id = index).
      for (std::size_t ti = 0; ti < tracers.size(); ++ti) {
        auto& h = *t[ti];
        h.push("cloud", cloud);
        h.push("heads", std::make_shared<HeadPoses>(truth->heads));
        h.push("objects", std::make_shared<Objects>(truth->objects));
        h.tick();
        const auto S = h.output<VisibilityMatrix>("visibility");
        ASSERT_TRUE(S);
        for (int j = 0; j < S->heads; ++j)
          for (int i = 0; i < S->objects; ++i) {
            const LineOfSight& est = S->at(j, i);
            const synthetic::FrameTruth::Sight& sg = ft.sight(std::size_t(j), std::size_t(i));
            if (ti == 0) {
              // Over every pair (not only failures): how far behind the observed surface the
              // judged part of the true segment passes where it is in the camera's shadow
              // (exact depth). A thickness prior T blocks a line whose minimum is below T.
              const Eigen::Vector3d a = sg.from_W, b = sg.to_W;
              const double L = (b - a).norm();
              const double zone_end = std::max(0.03, ft.objects[std::size_t(i)].radius + 0.02);
              double m = std::numeric_limits<double>::infinity();
              for (double x = 0.15; x < L - zone_end; x += 0.003) {
                const Camera::Look lk = cam.look(a + x / L * (b - a));
                if (lk.seen == Seen::shadow) m = std::min(m, lk.x - lk.depth);
              }
              const int bin = std::isfinite(m) ? std::min(10, int(m / 0.01)) : 11;
              (sg.visible ? shadow_visible : shadow_blocked)[std::size_t(bin)]++;
            }
            if (est.visible == sg.visible) continue;
            const int viewer = ft.heads[std::size_t(j)].id, target = ft.objects[std::size_t(i)].id;
            const Eigen::Vector3d from = sg.from_W, to = sg.to_W;
            const double radius = ft.objects[std::size_t(i)].radius, zone = std::max(0.03, radius + 0.02);
            std::ostringstream d;
            d << "scene " << seed << " frame " << k << " head " << viewer << " object " << target << " ("
              << ft.objects[std::size_t(i)].label << ", r " << radius << ") len " << (to - from).norm();
            std::string cls;
            if (!sg.visible) {
              // False visible: the truth is blocked. Entry E, exit X of the blocking part
              // (the reverse segment from the target, ignoring it, meets the last exit).
              const Eigen::Vector3d E = sg.end_W;
              const synthetic::FrameTruth::Sight back = world.line_of_sight(k, to, from, target, viewer);
              const Eigen::Vector3d X = back.end_W;
              int on = 0, shadow = 0, samples = 0;
              const double len = (X - E).norm();
              for (double a = 0; a <= len + 1e-9; a += 0.004, ++samples) {
                const Seen sn = cam.look(E + (len > 0 ? a / len : 0.0) * (X - E)).seen;
                on += sn == Seen::on;
                shadow += sn == Seen::shadow;
              }
              const Camera::Look le = cam.look(E), lx = cam.look(X);
              d << " | blocker " << sg.blocker << " entry " << v3(E) << " at " << (E - from).norm() << " m, "
                << (E - to).norm() << " m from the centre (zone " << zone << "), exit at " << (X - from).norm()
                << " [entry " << to_string(le.seen) << " " << label_name(le.label, viewer) << ", exit "
                << to_string(lx.seen) << " " << label_name(lx.label, viewer) << "; blocked part " << samples
                << " samples: " << on << " on the observed surface, " << shadow << " in shadow] tracer end "
                << v3(T_W_K * est.end_K) << (est.unknown ? " unknown" : "");
              const std::string who = sg.blocker.rfind("object", 0) == 0 ? "object" : sg.blocker.rfind("barrier", 0) == 0 ? "barrier" : sg.blocker;
              if ((E - to).norm() <= zone) cls = "FV " + who + ": blocked inside the target's own zone";
              else if (on > 0) cls = "FV " + who + ": blocking surface observed on the line";
              else if (shadow == samples) cls = "FV " + who + ": blocking part wholly in camera shadow";
              else cls = "FV " + who + ": blocking part not observed (shadow/no depth/outside)";
            } else {
              // False occluded: the truth is clear. Where the tracer stopped, what the camera
              // saw there, and how close the exact surface comes to the line there.
              const Eigen::Vector3d B = T_W_K * est.end_K;
              const Camera::Look lb = cam.look(B);
              const double along = (B - from).norm();
              d << " | tracer stopped at " << v3(B) << " " << along << " m from the nose, " << (B - to).norm()
                << " m from the centre [" << to_string(lb.seen) << " " << label_name(lb.label, viewer) << ", depth "
                << lb.depth << " vs " << lb.x << "]";
              // Clearance of the true segment from the exact surface near B: the nearest
              // unprojected exact depth pixel within 7x7 pixels of B's projection.
              double best = 1e9;
              std::string near_label = "none";
              {
                const Eigen::Vector3d p_K = cam.T_K_W * B;
                if (p_K.x() > 0.05) {
                  const Eigen::Vector2d uv = exact.intrinsics.project_optical(R_body_optical().transpose() * p_K);
                  const Eigen::Vector3d a_K = cam.T_K_W * from, b_K = cam.T_K_W * to;
                  for (int dv = -6; dv <= 6; ++dv)
                    for (int du = -6; du <= 6; ++du) {
                      const long u = std::lround(uv.x()) + du, v = std::lround(uv.y()) + dv;
                      if (u < 0 || v < 0 || u >= exact.buffers.depth.width || v >= exact.buffers.depth.height) continue;
                      const float z = exact.buffers.depth.at(int(u), int(v));
                      if (!(z > 0)) continue;
                      const Eigen::Vector3d q = R_body_optical() * exact.intrinsics.unproject_optical(double(u), double(v), z);
                      const Eigen::Vector3d ab = b_K - a_K;
                      const double tt = std::clamp((q - a_K).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
                      const double dist = (a_K + tt * ab - q).norm();
                      if (dist < best) best = dist, near_label = label_name(exact.buffers.label.at(int(u), int(v)), viewer);
                    }
                }
              }
              d << " nearest exact surface to the line there: " << best << " m (" << near_label << ")";
              // Named by the exact surface nearest to the line where the tracer stopped (the
              // label at the stop itself is often the background behind a quantised stop).
              const std::string what = along < 0.3 && label_name(lb.label, viewer) == "viewer" ? "viewer" : near_label;
              const std::string kind = what == "viewer" ? "viewer's own body/head"
                                       : what.rfind("object", 0) == 0 ? (what == "object " + std::to_string(target) ? "the target itself" : "another object")
                                       : what.rfind("barrier", 0) == 0 ? "barrier" : what;
              if (along < 0.3 && what == "viewer") cls = "FO viewer's own body/head";
              else if (best < 0.01) cls = "FO " + kind + ": exact surface within 1 cm of the line (grazing)";
              else if (best < 0.03) cls = "FO " + kind + ": exact surface 1-3 cm from the line";
              else cls = "FO " + kind + ": exact surface farther than 3 cm";
            }
            classes[tracers[ti].first].add(cls, d.str());
          }
      }
    }
  }
  std::cout << "min depth behind the observed surface (judged part, exact depth): bin | visible | blocked\n";
  for (int b = 0; b < 12; ++b)
    std::cout << (b < 10 ? std::to_string(b) + "-" + std::to_string(b + 1) + " cm" : b == 10 ? std::string(">= 10 cm") : std::string("never in shadow"))
              << " | " << shadow_visible[std::size_t(b)] << " | " << shadow_blocked[std::size_t(b)] << "\n";
  for (const auto& [tracer, c] : classes) {
    std::cout << "## " << tracer << "\n";
    for (const auto& [name, n] : c.count) {
      std::cout << "| " << name << " | " << n << " |\n";
      for (const auto& e : c.examples.at(name)) std::cout << "    " << e << "\n";
    }
  }
  // Measured on this code (deterministic: fixed scenes, seeds and noise), asserted exactly.
  // The sums per tracer are the accuracy table's false visible / false occluded.
  const std::vector<int> kShadowVisible = {0, 27, 27, 36, 24, 24, 51, 33, 39, 36, 450, 1209};
  const std::vector<int> kShadowBlocked = {0, 1260, 33, 27, 30, 21, 21, 6, 6, 6, 30, 66};
  EXPECT_EQ(shadow_visible, kShadowVisible);
  EXPECT_EQ(shadow_blocked, kShadowBlocked);
  const std::map<std::string, std::map<std::string, int>> kMeasured = {
      {"surface_march",
       {{"FO another object: exact surface 1-3 cm from the line", 7},
        {"FO another object: exact surface within 1 cm of the line (grazing)", 8},
        {"FO barrier: exact surface 1-3 cm from the line", 27},
        {"FO barrier: exact surface farther than 3 cm", 1},
        {"FO barrier: exact surface within 1 cm of the line (grazing)", 16},
        {"FO the target itself: exact surface within 1 cm of the line (grazing)", 4},
        {"FV barrier: blocked inside the target's own zone", 19},
        {"FV barrier: blocking part not observed (shadow/no depth/outside)", 20},
        {"FV barrier: blocking part wholly in camera shadow", 14},
        {"FV barrier: blocking surface observed on the line", 34},
        {"FV object: blocked inside the target's own zone", 7},
        {"FV object: blocking part not observed (shadow/no depth/outside)", 8},
        {"FV object: blocking part wholly in camera shadow", 12},
        {"FV object: blocking surface observed on the line", 14}}},
      {"voxel_traversal",
       {{"FO another object: exact surface 1-3 cm from the line", 76},
        {"FO another object: exact surface farther than 3 cm", 4},
        {"FO another object: exact surface within 1 cm of the line (grazing)", 29},
        {"FO barrier: exact surface 1-3 cm from the line", 133},
        {"FO barrier: exact surface farther than 3 cm", 3},
        {"FO barrier: exact surface within 1 cm of the line (grazing)", 99},
        {"FO table: exact surface 1-3 cm from the line", 6},
        {"FO table: exact surface farther than 3 cm", 1},
        {"FO the target itself: exact surface 1-3 cm from the line", 7},
        {"FO the target itself: exact surface within 1 cm of the line (grazing)", 17},
        {"FO viewer's own body/head", 15},
        {"FV barrier: blocked inside the target's own zone", 26},
        {"FV barrier: blocking part not observed (shadow/no depth/outside)", 21},
        {"FV barrier: blocking part wholly in camera shadow", 23},
        {"FV barrier: blocking surface observed on the line", 16},
        {"FV object: blocked inside the target's own zone", 3},
        {"FV object: blocking part not observed (shadow/no depth/outside)", 5},
        {"FV object: blocking part wholly in camera shadow", 12},
        {"FV object: blocking surface observed on the line", 6}}},
  };
  for (const auto& [tracer, expected] : kMeasured) EXPECT_EQ(classes[tracer].count, expected) << tracer;
}
