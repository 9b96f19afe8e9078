// Issue 12, step 3: the demo graph's S (configs/perspective_taking.yaml, variant `truth`: true
// heads and objects, so S judges the tracer alone) with its tracer, occlusion.surface_march
// (the demo's since session 6, issue 11), and with the voxel tracer of Algorithm 1,
// occlusion.voxel_traversal (the demo's until then), in its place, on the same development
// scenes of the people-around-table generator (seeds 2001-2050, 2 frames each; not the
// markerless test's seeds 1-50 nor the accuracy table's 1001-1100). The config is copied (its
// ../ paths made absolute) with one more variant, `truth_voxel`: the `truth` patch with the
// visibility node of the config's variant `tracer_voxel` (the plugin swapped, the demo's xi,
// delta and head clearance).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "../../../core/cli_runner.hpp"
#include "../../../support/config_copy.hpp"
#include "../../perspective/markerless/final_metrics.hpp"
#include "perspecta/synthetic/scene_generator.hpp"

namespace fs = std::filesystem;

namespace {
const fs::path kConfigDir = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
constexpr int kFirstSeed = 2001, kScenes = 50, kFrames = 2;

// Measured by this test (2026-12-22, session 5; deterministic, printed), asserted at ± 0.0005,
// less than one entry of 1,314 (rounding only): voxel_traversal 1,182 right, surface_march 1,287.
// Session 6 (the demo's tracer switched, the voxel tracer as the variant): the same counts.
constexpr double kEntries = 1314;
constexpr double kVoxelTraversalS = 0.8995;
constexpr double kSurfaceMarchS = 0.9795;
}  // namespace

TEST(MarkerlessTracers, SOfTheDemoGraphWithEitherTracerOnDevelopmentScenes) {
  const fs::path dir = perspecta_test::temp_dir("markerless-tracers");
  YAML::Node config = YAML::LoadFile((kConfigDir / "perspective_taking.yaml").string());
  perspecta::testing::absolutise_parent_paths(config["nodes"], kConfigDir);
  // The sinks write files only; their outputs do not reach S.
  for (const char* sink : {"images", "json"}) {
    config["nodes"].remove(sink);
    for (auto v : config["variants"]) v.second.remove(sink);
  }
  ASSERT_EQ(config["nodes"]["visibility"]["plugin"].as<std::string>(), "occlusion.surface_march");
  ASSERT_TRUE(config["variants"]["tracer_voxel"]["visibility"].IsMap());
  YAML::Node patch = YAML::Clone(config["variants"]["truth"]);
  for (const auto& e : config["variants"]["tracer_voxel"]["visibility"])
    patch["visibility"][e.first.as<std::string>()] = YAML::Clone(e.second);
  config["variants"]["truth_voxel"] = patch;
  const fs::path cfg = dir / "perspective_taking.yaml";
  std::ofstream(cfg) << config;

  std::map<std::string, std::map<std::string, double>> sum;
  for (int seed = kFirstSeed; seed < kFirstSeed + kScenes; ++seed) {
    perspecta::synthetic::SceneGeneratorOptions o;
    o.frames = kFrames;
    const fs::path scene = dir / ("scene_" + std::to_string(seed) + ".yaml");
    std::ofstream(scene) << perspecta::synthetic::generate_table_scene(std::uint64_t(seed), o);
    for (const std::string variant : {"truth", "truth_voxel"}) {
      const fs::path out = dir / ("run_" + std::to_string(seed) + "_" + variant);
      const auto r = perspecta_test::run_perspecta("run " + cfg.string() + " --set camera.scene=" + scene.string() +
                                                       " --frames " + std::to_string(kFrames) + " --variant " +
                                                       variant + " --quiet --out " + out.string(),
                                                   false);
      ASSERT_EQ(r.exit_code, 0) << scene << " " << variant << "\n" << r.err << r.out;
      for (const auto& [k, v] : perspecta_test::final_metrics(out)) sum[variant][k] += v;
      fs::remove_all(out);
    }
  }
  fs::remove_all(dir);
  for (const auto& [variant, s] : sum)
    std::printf("%s: %d scenes x %d frames, entries %.0f: S %.4f (%.0f right), L %.4f, P %.4f\n", variant.c_str(),
                kScenes, kFrames, s.at("entries"), s.at("S_right") / s.at("entries"), s.at("S_right"),
                s.at("L_right") / s.at("entries"), s.at("P_right") / s.at("entries"));
  const double entries = sum["truth"]["entries"];
  EXPECT_EQ(entries, kEntries);
  EXPECT_EQ(sum["truth_voxel"]["entries"], entries);
  EXPECT_NEAR(sum["truth"]["S_right"] / entries, kSurfaceMarchS, 0.0005);
  EXPECT_NEAR(sum["truth_voxel"]["S_right"] / entries, kVoxelTraversalS, 0.0005);
}
