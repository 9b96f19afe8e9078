// Issue 12, acceptance 1 and 3: every tracer on the same frames against the scenes'
// analytic truth, with depth noise: 100 generated cluttered tables (uncurated) and the
// paper and demo scenes with all their frames. Prints the table of
// docs/perspective_taking.md ("Level 1"); each figure is asserted at its measured level.
//
// The evaluation seeds were fixed here before occlusion.surface_march's parameters were
// chosen; tuning looked only at the development seeds 1-20 (test_development_seeds.cpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "perspecta/eval/visibility_eval.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/synthetic_world_node.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
#include "perspecta/occlusion/octomap_tracer.hpp"
#endif
#ifdef PERSPECTA_HAVE_FOV_TRACER
#include "perspecta/occlusion/field_of_view_tracer.hpp"
#endif

using namespace perspecta;

namespace {

// Fixed before tuning (issue 12): cluttered_table scenes of seeds 1001-1100, 3 frames
// each, rendered with the scene's depth noise seeded by kNoiseSeed.
constexpr std::uint64_t kFirstEvaluationSeed = 1001;
constexpr int kEvaluationScenes = 100;
constexpr std::uint64_t kNoiseSeed = 3;

using Factory = std::function<std::unique_ptr<Node>()>;
std::vector<std::pair<std::string, Factory>> tracers() {
  std::vector<std::pair<std::string, Factory>> t;
  t.emplace_back("voxel_traversal", [] { return std::make_unique<occlusion::VoxelTraversalTracer>(); });
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
  t.emplace_back("octomap", [] { return std::make_unique<occlusion::OctomapTracer>(); });
#endif
#ifdef PERSPECTA_HAVE_FOV_TRACER
  t.emplace_back("field_of_view", [] { return std::make_unique<occlusion::FieldOfViewTracer>(); });
#endif
  t.emplace_back("surface_march", [] { return std::make_unique<occlusion::SurfaceMarchTracer>(); });
  return t;
}

struct Tally {
  eval::VisibilityCounts all;
  std::int64_t unknown = 0, unknown_correct = 0;   // pairs flagged unknown, and right among them
};

// Renders every frame of `file` and traces it with every tracer; adds to `into[tracer]`.
void evaluate(const std::string& file, std::map<std::string, Tally>& into) {
  perspecta::testing::Harness camera(std::make_unique<synthetic::SyntheticWorldNode>(), "camera");
  camera.param("scene", ParamValue(file)).param("noise", ParamValue(true)).seed(kNoiseSeed).open();
  std::vector<std::pair<std::string, std::unique_ptr<perspecta::testing::Harness>>> t;
  for (const auto& [name, make] : tracers()) {
    t.emplace_back(name, std::make_unique<perspecta::testing::Harness>(make(), "tracer"));
    t.back().second->open();
  }
  while (camera.tick()) {
    auto cloud = camera.output<PointCloud>("cloud");
    auto truth = camera.output<SceneTruth>("truth");
    for (auto& [name, h] : t) {
      h->push("cloud", cloud);
      h->push("heads", std::make_shared<HeadPoses>(truth->heads));
      h->push("objects", std::make_shared<Objects>(truth->objects));
      h->tick();
      const auto S = h->output<VisibilityMatrix>("visibility");
      ASSERT_TRUE(S) << name;
      Tally& tally = into[name];
      tally.all += eval::compare_visibility(*S, truth->visibility);
      for (int j = 0; j < S->heads; ++j)
        for (int i = 0; i < S->objects; ++i)
          if (S->at(j, i).unknown) {
            ++tally.unknown;
            tally.unknown_correct += S->visible(j, i) == truth->visibility.visible(j, i);
          }
    }
  }
}

std::string percent(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f%%", 100.0 * v);
  return b;
}

// Measured on this code (deterministic: fixed scenes and seeds); asserted to 0.15 points,
// which covers floating-point differences between machines and compilers, not behaviour.
// The targets of issue 12 for occlusion.surface_march were 98% (generated) and 99% (paper
// and demo): the second is met (99.9%), the first missed (94.6%); these are the measured
// levels, not the targets. Why the rest fail: test_failure_analysis.cpp.
const std::map<std::string, std::map<std::string, double>> kMeasured = {
    {"generated",
     {{"voxel_traversal", 0.8550}, {"octomap", 0.8550}, {"field_of_view", 0.8550}, {"surface_march", 3275.0 / 3462}}},
    {"paper_demo",
     {{"voxel_traversal", 0.9993}, {"octomap", 0.9993}, {"field_of_view", 0.9993}, {"surface_march", 1438.0 / 1440}}},
};
constexpr double kTolerance = 0.0015;

}  // namespace

TEST(OcclusionAccuracy, EveryTracerOnGeneratedAndPaperScenes) {
  const std::filesystem::path dir = perspecta::testing::fresh_test_dir("occlusion", "accuracy");
  std::map<std::string, std::map<std::string, Tally>> groups;   // group -> tracer -> tally
  std::ostringstream table;
  table << "| scenes | frames | tracer | pairs | correct | false visible | false occluded | accuracy | flagged "
           "unknown (correct) |\n|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const std::string& label, int frames, const std::string& name, const Tally& t) {
    const auto& c = t.all;
    table << "| " << label << " | " << frames << " | " << name << " | " << c.total() << " | " << c.tp + c.tn << " | "
          << c.fp << " | " << c.fn << " | " << percent(c.accuracy()) << " | "
          << (name == "surface_march" ? std::to_string(t.unknown) + " (" + std::to_string(t.unknown_correct) + ")"
                                      : std::string("-"))
          << " |\n";
  };
  // The paper's scenes (Fig. 6, Fig. 7) and the demo: all their frames.
  const std::vector<std::string> paper = {"fig6a_all_visible", "fig6b_one_hidden", "fig6c_two_hidden",
                                          "fig7_left_centre_right", "two_people_table"};
  int paper_frames = 0;
  for (const auto& name : paper) {
    const std::string file = std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/" + name + ".yaml";
    std::map<std::string, Tally> one;
    evaluate(file, one);
    const int frames = name == "two_people_table" ? 90 : 30;
    paper_frames += frames;
    for (const auto& [tracer, t] : one) {
      row(name, frames, tracer, t);
      Tally& g = groups["paper_demo"][tracer];
      g.all += t.all, g.unknown += t.unknown, g.unknown_correct += t.unknown_correct;
    }
  }
  for (int s = 0; s < kEvaluationScenes; ++s) {
    const std::uint64_t seed = kFirstEvaluationSeed + std::uint64_t(s);
    const auto file = dir / ("cluttered_table_" + std::to_string(seed) + ".yaml");
    std::ofstream(file) << synthetic::generate_table_scene(
        seed, synthetic::SceneGeneratorOptions::defaults(synthetic::SceneKind::cluttered_table));
    evaluate(file.string(), groups["generated"]);
  }
  for (const auto& [tracer, t] : groups["paper_demo"]) row("**paper and demo, all frames**", paper_frames, tracer, t);
  for (const auto& [tracer, t] : groups["generated"])
    row("**" + std::to_string(kEvaluationScenes) + " generated cluttered tables**", 3 * kEvaluationScenes, tracer, t);
  std::cout << table.str();
  for (const auto& [group, by_tracer] : groups)
    for (const auto& [tracer, t] : by_tracer) {
      const double measured = kMeasured.at(group).at(tracer);
      EXPECT_GE(t.all.accuracy(), measured - kTolerance) << group << " " << tracer;
      EXPECT_LE(t.all.accuracy(), measured + kTolerance) << group << " " << tracer << ": better than recorded";
    }
}
