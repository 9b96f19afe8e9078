// Issue 11 acceptance, unseen scenes: the markerless demo graph on 50 scenes of the seeded
// scene generator (people_around_table: 1-3 people around the table, 4-10 objects of the
// known classes, 0-3 occluders, heads turning). The seeds 1-50 were fixed before any
// tuning and are not among the classifier's training or test scenes (tools/train_objects
// uses generator seeds 1061-1120 and 100021-100040). Each asserted level is a named constant: the measured
// figure less the stated margin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../../../core/cli_runner.hpp"
#include "generated_runs.hpp"

namespace fs = std::filesystem;

namespace {
constexpr int kScenes = 50, kFrames = 2;
// The config's five variants, on the same rendered frames of each scene (`perspecta ab`):
// tracer_voxel is the markerless graph with the demo's tracer until session 6
// (occlusion.voxel_traversal in place of occlusion.surface_march).
const std::vector<std::string> kVariants = {"markerless", "true_heads", "true_objects", "truth", "tracer_voxel",
                                           "markerless_line_of_sight"};
// Added to the copy: head_pose.normalise with P turned to the camera's line of sight (`axis`),
// the remedy of the heads beyond the forest's training views found on the development seeds
// 2001-2050 (test_markerless_head_failures.cpp); not the config's default.
const std::vector<perspecta_test::ParamVariant> kExtra = {
    {"markerless_line_of_sight", "markerless", "heads", "axis", "line_of_sight"}};

// Levels: measured by this test (it prints the figures; the run is deterministic, the
// margin only absorbs rounding), with session 4's models/heads.forest (run E's trees of
// docs/head_pose.md, trained on normalised views, with the mode of the angle votes and the
// trainer's calibration, 2026-12-22) and the models/objects.json of session 3 (clusters with
// point gaps, the brightness-spread feature, object permanence, heads low over the table
// ignored by the person filter):
//   ctest --test-dir build -R GeneratedScenes --output-on-failure
// Measured (session 6, the demo's tracer occlusion.surface_march): heads 172/172; objects
// 677/702 (0.964; target 0.95 met; session 2: 652, 0.929), 23 spurious, labels 1.000 (target
// 0.95 met), person parts in 0 of 100 frames (target <= 1% met), entries 1236: S 0.892, L 0.762,
// P 0.741 (916/1236; target 0.85 missed). Session 4-5 with occlusion.voxel_traversal (the
// variant tracer_voxel now, which reproduces it): S 0.811, L 0.762, P 0.678. With run E's trees and
// the release's mean of the votes (session 3): S 0.824, L 0.719, P 0.646. Each session-3
// branch alone: the new objects with the camera-view forest P 0.561; run E with the session-2
// objects P 0.616.
// Of the 702 true objects, 4 (object-frames) have no pixel in the camera's image in any
// frame so far; they stay counted as missed (perspecta-train-objects --diagnose, models/README.md).
constexpr double kObjectRecall = 0.964;
constexpr double kLabelAccuracy = 0.995;
constexpr double kPersonPartFrames = 0.01;
constexpr double kPAccuracy = 0.736;
// P of the other variants (same run, same frames; measured 1096/1214 = 0.903, 960/1204 = 0.797,
// 1148/1182 = 0.971, 838/1236 = 0.678 and 960/1236 = 0.777, less 0.005 for rounding): what the
// estimated objects (true_heads), the estimated heads (true_objects) and the tracer and judge
// alone (truth) cost, the markerless graph with the voxel tracer (tracer_voxel: session 5's
// 0.678 to the entry), and the markerless graph with P turned to the line of sight (head angle
// error 12.27 -> 5.69 deg). Session 6: the per-stage table of docs/perspective_taking.md; 50
// scenes x 6 variants took 9.6 min wall on the 2-core machine loaded by 5 engineers (load 11-16).
// Session 5 (voxel tracer in every variant): 0.824, 0.720, 0.871, -, 0.710.
const std::map<std::string, double> kVariantP = {{"true_heads", 0.898},
                                                 {"true_objects", 0.792},
                                                 {"truth", 0.966},
                                                 {"tracer_voxel", 0.673},
                                                 {"markerless_line_of_sight", 0.772}};
}  // namespace

TEST(GeneratedScenes, MarkerlessOnFiftyUnseenScenes) {
  const auto dir = perspecta_test::temp_dir("generated");
  std::map<std::string, std::map<std::string, double>> sums;   // variant -> eval.perception's counts
  for (int seed = 1; seed <= kScenes; ++seed) {
    const auto g = perspecta_test::run_generated_scene(std::uint64_t(seed), kFrames, kVariants, dir, kExtra);
    ASSERT_TRUE(g.ok) << "seed " << seed << ":\n" << g.log;
    for (const auto& [variant, run] : g.variants) {
      for (const auto& [k, v] : run.final) sums[variant][k] += v;
      const auto a = run.final.find("head_angle_error_deg"), n = run.final.find("found_heads");
      if (a != run.final.end() && n != run.final.end() && std::isfinite(a->second))
        sums[variant]["angle_error_sum_deg"] += a->second * n->second;   // the run's mean, weighted by its heads
    }
  }
  fs::remove_all(dir);
  // The per-stage table (docs/perspective_taking.md, "Unseen generated scenes").
  std::printf("| variant | heads found | head angle error (deg) | objects found | S | L | P (of entries) |\n");
  for (const auto& variant : kVariants) {
    auto& s = sums[variant];
    std::printf("| %s | %.0f/%.0f | %.2f | %.0f/%.0f | %.3f | %.3f | %.3f (%.0f/%.0f) |\n", variant.c_str(),
                s["found_heads"], s["true_heads"], s["angle_error_sum_deg"] / std::max(1.0, s["found_heads"]),
                s["found_objects"], s["true_objects"], s["S_right"] / s["entries"], s["L_right"] / s["entries"],
                s["P_right"] / s["entries"], s["P_right"], s["entries"]);
  }
  auto& sum = sums["markerless"];
  const double recall = sum["found_objects"] / sum["true_objects"];
  const double labels = sum["right_labels"] / sum["found_objects"];
  const double person = sum["person_part_frames"] / sum["frames"];
  const double P = sum["P_right"] / sum["entries"];
  const double S = sum["S_right"] / sum["entries"], L = sum["L_right"] / sum["entries"];
  std::printf("%d scenes x %d frames: heads %.0f/%.0f found; objects %.0f/%.0f found (%.3f), %.0f spurious, labels "
              "%.3f, person part in %.0f of %.0f frames (%.3f); entries %.0f: S %.3f, L %.3f, P %.3f\n",
              kScenes, kFrames, sum["found_heads"], sum["true_heads"], sum["found_objects"], sum["true_objects"],
              recall, sum["spurious_objects"], labels, sum["person_part_frames"], sum["frames"], person, sum["entries"],
              S, L, P);
  EXPECT_GE(recall, kObjectRecall);
  EXPECT_GE(labels, kLabelAccuracy);
  EXPECT_LE(person, kPersonPartFrames);
  EXPECT_GE(P, kPAccuracy);
  for (const auto& [variant, level] : kVariantP)
    EXPECT_GE(sums[variant]["P_right"] / sums[variant]["entries"], level) << variant;
}
