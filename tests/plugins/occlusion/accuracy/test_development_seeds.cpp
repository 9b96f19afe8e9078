// Issue 12: how occlusion.surface_march's parameters were chosen. Only the development
// seeds 1-20 of the cluttered-table generator are used (the accuracy table's seeds
// 1001-1100 were fixed before and are not looked at here). Prints the accuracy of each
// variant on the same frames; the defaults are asserted at their measured level.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "perspecta/eval/visibility_eval.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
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
    const auto file = dir / ("cluttered_table_" + std::to_string(seed) + ".yaml");
    std::ofstream(file) << synthetic::generate_table_scene(
        seed, synthetic::SceneGeneratorOptions::defaults(synthetic::SceneKind::cluttered_table));
    perspecta::testing::Harness camera(std::make_unique<synthetic::SyntheticWorldNode>(), "camera");
    camera.param("scene", ParamValue(file.string())).param("noise", ParamValue(true)).seed(kNoiseSeed).open();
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
