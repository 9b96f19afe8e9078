// Issue 12: how occlusion.surface_march's parameters were chosen. Only the development
// seeds 1-20 of the cluttered-table generator are used (the accuracy table's seeds
// 1001-1100 were fixed before and are not looked at here). Prints the accuracy of each
// variant on the same frames; the defaults are asserted at their measured level.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "perspecta/eval/visibility_eval.hpp"
#include "perspecta/occlusion/range_image.hpp"
#include "perspecta/occlusion/surface_march.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/roles/occlusion_trace_params.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/synthetic_world_node.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

using namespace perspecta;

namespace {

constexpr std::uint64_t kFirstDevelopmentSeed = 1;
constexpr int kDevelopmentScenes = 20;
constexpr std::uint64_t kNoiseSeed = 3;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Variant {
  std::string name;
  std::map<std::string, ParamValue> params;
};

// The camera (noise on, noise seed 3) on the generated cluttered table of `seed`.
std::unique_ptr<perspecta::testing::Harness> development_camera(const std::filesystem::path& dir, std::uint64_t seed) {
  const auto file = dir / ("cluttered_table_" + std::to_string(seed) + ".yaml");
  std::ofstream(file) << synthetic::generate_table_scene(
      seed, synthetic::SceneGeneratorOptions::defaults(synthetic::SceneKind::cluttered_table));
  auto camera = std::make_unique<perspecta::testing::Harness>(std::make_unique<synthetic::SyntheticWorldNode>(), "camera");
  camera->param("scene", ParamValue(file.string())).param("noise", ParamValue(true)).seed(kNoiseSeed).open();
  return camera;
}

}  // namespace

TEST(OcclusionDevelopment, SurfaceMarchVariantsOnDevelopmentSeeds) {
  const std::filesystem::path dir = perspecta::testing::fresh_test_dir("occlusion", "development");
  // The defaults (3 mrad pixels, thickness prior 4 cm, noise band 4 mm + 4 mm/m² D², no
  // smoothing) and one change at a time.
  const auto d = [](double v) { return ParamValue(v); };
  std::vector<Variant> variants = {{"defaults", {}}, {"no thickness prior", {{"thickness_m", d(0.0)}}}};
  for (double t : {0.02, 0.03, 0.05, 0.06, 0.08})
    variants.push_back({"thickness_m " + num(t), {{"thickness_m", d(t)}}});
  for (double px : {2.5, 4.0}) variants.push_back({"pixel_mrad " + num(px), {{"pixel_mrad", d(px)}}});
  variants.push_back({"smooth_radius_px 1", {{"smooth_radius_px", ParamValue(std::int64_t(1))}}});
  for (double tc : {0.002, 0.008}) variants.push_back({"tau_const_m " + num(tc), {{"tau_const_m", d(tc)}}});
  for (double tq : {0.001, 0.002}) variants.push_back({"tau_quad_per_m " + num(tq), {{"tau_quad_per_m", d(tq)}}});
  std::vector<eval::VisibilityCounts> counts(variants.size());
  for (int s = 0; s < kDevelopmentScenes; ++s) {
    const std::uint64_t seed = kFirstDevelopmentSeed + std::uint64_t(s);
    const auto camera_node = development_camera(dir, seed);
    perspecta::testing::Harness& camera = *camera_node;
    std::vector<std::unique_ptr<perspecta::testing::Harness>> t;
    for (const Variant& v : variants) {
      t.push_back(std::make_unique<perspecta::testing::Harness>(std::make_unique<occlusion::SurfaceMarchTracer>(), "tracer"));
      for (const auto& [k, value] : v.params) t.back()->param(k, value);
      t.back()->open();
    }
    while (camera.tick()) {
      auto cloud = camera.output<PointCloud>("cloud");
      auto truth = camera.output<SceneTruth>("truth");
      for (std::size_t k = 0; k < t.size(); ++k) {
        t[k]->push("cloud", cloud);
        t[k]->push("heads", std::make_shared<HeadPoses>(truth->heads));
        t[k]->push("objects", std::make_shared<Objects>(truth->objects));
        t[k]->tick();
        const auto S = t[k]->output<VisibilityMatrix>("visibility");
        ASSERT_TRUE(S);
        counts[k] += eval::compare_visibility(*S, truth->visibility);
      }
    }
  }
  // Measured on this code (deterministic), asserted exactly: {false visible, false occluded}.
  const std::vector<std::pair<int, int>> kMeasured = {{19, 3}, {37, 3}, {25, 3}, {21, 3}, {17, 7},
                                                      {16, 12}, {6, 19}, {21, 6}, {22, 4}, {19, 4},
                                                      {19, 3}, {18, 6}, {20, 6}, {18, 4}};
  ASSERT_EQ(kMeasured.size(), variants.size());
  std::cout << "| variant | pairs | false visible | false occluded | accuracy |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const auto& c = counts[k];
    std::printf("| %s | %lld | %lld | %lld | %.1f%% |\n", variants[k].name.c_str(), (long long)c.total(),
                (long long)c.fp, (long long)c.fn, 100.0 * c.accuracy());
    EXPECT_EQ(c.total(), 699) << variants[k].name;
    EXPECT_EQ(c.fp, kMeasured[k].first) << variants[k].name;
    EXPECT_EQ(c.fn, kMeasured[k].second) << variants[k].name;
  }
}

// The surface march's empty-space skipping (blocks of 64, 16 and 4 pixels, in front, deep
// behind, without measurement) gives the sample-by-sample answers on the development
// scenes' real frames: every line of sight of the scenes' people and 400 more per head and
// frame (to random measured points, the lengths of real queries, and to random points of
// the cloud's box), field by field.
TEST(OcclusionDevelopment, SurfaceMarchSkippingIsExactOnDevelopmentScenes) {
  const std::filesystem::path dir = perspecta::testing::fresh_test_dir("occlusion", "skip_exact");
  occlusion::SurfaceMarchParams fast, reference;
  reference.skip_empty = false;
  std::mt19937_64 rng(2026);
  long lines = 0, blocked = 0, unknown = 0;
  for (int s = 0; s < 5; ++s) {
    const std::uint64_t seed = kFirstDevelopmentSeed + std::uint64_t(s);
    const auto camera_node = development_camera(dir, seed);
    perspecta::testing::Harness& camera = *camera_node;
    occlusion::RangeImage img;
    while (camera.tick()) {
      const auto cloud = camera.output<PointCloud>("cloud");
      const auto truth = camera.output<SceneTruth>("truth");
      const Eigen::Isometry3d T_K_cloud = cloud_from_K(*cloud, "test").inverse();
      img.build(cloud->points.data(), cloud->points.size(), T_K_cloud);
      std::vector<Eigen::Vector3d> measured;
      Eigen::AlignedBox3d box;
      for (const auto& p : cloud->points)
        if (p.allFinite()) measured.push_back(T_K_cloud * p.cast<double>()), box.extend(measured.back());
      ASSERT_GT(measured.size(), 1000u);
      const Eigen::Isometry3d T_K_R = truth->heads.T_R_K.inverse();
      std::uniform_real_distribution<double> one(0.0, 1.0);
      const auto check = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double zone) {
        const occlusion::MarchResult f = occlusion::march_line(img, a, b, fast, zone);
        const occlusion::MarchResult r = occlusion::march_line(img, a, b, reference, zone);
        ++lines;
        blocked += !r.visible;
        unknown += r.unknown;
        ASSERT_EQ(f.visible, r.visible) << "seed " << seed << " line " << lines;
        ASSERT_EQ(f.unknown, r.unknown) << "seed " << seed << " line " << lines;
        ASSERT_EQ(f.end, r.end) << "seed " << seed << " line " << lines;
        ASSERT_EQ(f.samples, r.samples) << "seed " << seed << " line " << lines;
        ASSERT_EQ(f.unobserved_m, r.unobserved_m) << "seed " << seed << " line " << lines;
      };
      for (const auto& h : truth->heads.heads) {
        const Eigen::Vector3d nose = h.nose_K();
        for (const auto& o : truth->objects.objects) {
          const Eigen::Vector3d to = T_K_R * o.position_R;
          const Eigen::Vector3d u = (to - nose).normalized();
          check(nose + 0.15 * u, to, std::max(0.03, o.radius + 0.02));
        }
        for (int i = 0; i < 200; ++i) {
          const Eigen::Vector3d to = measured[rng() % measured.size()];
          const Eigen::Vector3d u = (to - nose).normalized();
          check(nose + 0.15 * u, to - 0.05 * u, 0.0);
          const Eigen::Vector3d q = box.min() + (box.max() - box.min()).cwiseProduct(
                                                    Eigen::Vector3d(one(rng), one(rng), one(rng)));
          check(nose, q, 0.05);
        }
      }
    }
  }
  std::printf("%ld lines, %ld blocked, %ld flagged unknown: the same with and without skipping\n", lines, blocked,
              unknown);
  EXPECT_GT(lines, 5000);
  EXPECT_GT(blocked, lines / 10);
  EXPECT_LT(blocked, lines - lines / 10);
  EXPECT_GT(unknown, 100);
}
