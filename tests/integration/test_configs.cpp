// The configs users run: each validates; the README's demo and the head-pose A/B run
// end to end through the real `perspecta` command and the real plugins.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../core/cli_runner.hpp"
#include "../plugins/perspective/markerless/final_metrics.hpp"
#include "perspecta/data.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const fs::path kConfigs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";

std::vector<fs::path> user_configs() {
  std::vector<fs::path> out;
  // configs/ and configs/experiments/ hold graphs (configs/scenes/ holds scenes).
  for (const fs::path& dir : {kConfigs, kConfigs / "experiments"})
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class UserConfig : public ::testing::TestWithParam<fs::path> {};

TEST_P(UserConfig, Validates) {
  const auto r = run_perspecta("validate " + GetParam().string(), false);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid"), std::string::npos) << r.out;
}

TEST_P(UserConfig, DrawsAsDot) {
  const auto r = run_perspecta("graph " + GetParam().string(), false);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("digraph perspecta"), std::string::npos);
}

std::string name_of(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = info.param.stem().string();
  if (info.param.parent_path().filename() == "experiments") s = "experiments_" + s;
  for (char& c : s)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Configs, UserConfig, ::testing::ValuesIn(user_configs()), name_of);

// Issue 11: the demo is markerless, and its evaluation can fail. The levels are the figures
// measured on 10 frames with the committed models (less the margin stated), one constant
// each; re-measure with
//   build/bin/perspecta run configs/perspective_taking.yaml --frames 10 --out runs/demo
// (node `evaluate`'s final lines in runs/demo/metrics.jsonl). The head figures depend on
// models/heads.forest (measured with session 4's: run E's trees, mode of the angle votes and
// the trainer's calibration, 2026-12-22): re-measure after a new forest. Session 6 switched the
// demo's tracer to occlusion.surface_march (variant tracer_voxel: the voxel tracer before):
// re-measured, every figure here and in the two tests below the same to the entry.
constexpr double kDemoHeadDetection = 1.0;        // measured 20/20
constexpr double kDemoMaxHeadAngleDeg = 4.5;      // measured 4.06 deg, yaw 1.99 (run E's mean: 8.5; cfbfa9f's: 14.5)
constexpr double kDemoObjectRecall = 1.0;         // measured 60/60
constexpr double kDemoLabelAccuracy = 1.0;        // measured 60/60
constexpr double kDemoS = 0.98;                   // measured 120/120
constexpr double kDemoL = 0.90;                   // measured 0.908 (109/120; run E's mean: 0.725); margin 1 entry
constexpr double kDemoP = 0.90;                   // measured 0.908 (issue 11's demo target 0.90)
constexpr double kDemoTruthP = 1.0;               // variant truth: measured 120/120

using perspecta_test::final_metrics;

TEST(Demo, MarkerlessPerspectiveTakingScoresEveryStageAgainstTheTruth) {
  const fs::path cfg = kConfigs / "perspective_taking.yaml";
  ASSERT_TRUE(fs::exists(cfg)) << cfg;
  const auto dir = perspecta_test::temp_dir("demo");
  const auto r = run_perspecta("run " + cfg.string() + " --frames 10 --out " + (dir / "run").string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto run = nlohmann::json::parse(slurp(dir / "run" / "run.json"));
  EXPECT_EQ(run["status"], "ok");
  EXPECT_EQ(run["ticks"], 10);
  // The graph is markerless: no truth node feeds P.
  std::map<std::string, std::string> plugin;
  for (const auto& n : run["nodes"]) plugin[n["name"].get<std::string>()] = n["plugin"].get<std::string>();
  EXPECT_EQ(plugin["heads"], "head_pose.normalise");
  EXPECT_EQ(plugin["objects"], "objects.tabletop");
  // P is printed for each person.
  EXPECT_NE(r.out.find("P, frame 9, person"), std::string::npos) << r.out;
  auto m = final_metrics(dir / "run");
  EXPECT_GE(m["head_detection"], kDemoHeadDetection);
  EXPECT_LE(m["head_angle_error_deg"], kDemoMaxHeadAngleDeg);
  EXPECT_GE(m["object_recall"], kDemoObjectRecall);
  EXPECT_GE(m["label_accuracy"], kDemoLabelAccuracy);
  EXPECT_EQ(m["person_parts"], 0.0);
  EXPECT_GE(m["S_accuracy"], kDemoS);
  EXPECT_GE(m["L_accuracy"], kDemoL);
  EXPECT_GE(m["P_accuracy"], kDemoP);
  EXPECT_EQ(m["entries"], 120.0);   // 2 people x 6 objects x 10 frames: missed ones count
  // Heads and objects from the truth: what the tracer and judge alone give, on the same frames.
  const auto t = run_perspecta("run " + cfg.string() + " --variant truth --frames 10 --quiet --out " +
                                   (dir / "truth").string(),
                               false);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_GE(final_metrics(dir / "truth")["P_accuracy"], kDemoTruthP);
}

// The figures of `scripts/demo` (all 30 frames) quoted in docs/perspective_taking.md and the
// README's demo: measured 2026-12-22 with session 4's forest (run E's trees, mode and
// calibration): heads 60/60 (4.40 deg, yaw 2.63 deg), objects 180/180, S 1.000, L = P 0.844
// (304/360; run E's mean: 8.0 deg, 0.803). Deterministic; the margin covers one entry.
// head_pose.normalise with P turned to the camera's line of sight (`axis: line_of_sight`, not
// the default; docs/perspective_taking.md "Unseen generated scenes"): worse on the demo's
// first 10 frames, measured 2026-12-22 (deterministic): yaw error 3.4 deg, L = P 104/120 = 0.867
// (robot_x: 2.0 deg, 0.908).
TEST(Demo, LineOfSightAxisOnTheFirstTenFrames) {
  const fs::path cfg = kConfigs / "perspective_taking.yaml";
  const auto dir = perspecta_test::temp_dir("demo-los");
  const auto r = run_perspecta("run " + cfg.string() + " --frames 10 --quiet --set heads.axis=line_of_sight --out " +
                                   (dir / "run").string(),
                               false);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  auto m = final_metrics(dir / "run");
  EXPECT_EQ(m["entries"], 120.0);
  EXPECT_GE(m["head_detection"], 1.0);
  EXPECT_LE(m["head_yaw_error_deg"], 3.45);
  EXPECT_GE(m["S_accuracy"], 1.0 - 1e-9);
  EXPECT_GE(m["P_accuracy"], 104.0 / 120.0 - 1e-9);
  EXPECT_LE(m["P_accuracy"], 109.0 / 120.0 + 1e-9);   // not better than robot_x's 0.908 (109/120)
}

TEST(Demo, AllThirtyFramesAsScriptsDemoRunsThem) {
  const fs::path cfg = kConfigs / "perspective_taking.yaml";
  const auto dir = perspecta_test::temp_dir("demo30");
  const auto r = run_perspecta("run " + cfg.string() + " --quiet --out " + (dir / "run").string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  auto m = final_metrics(dir / "run");
  EXPECT_EQ(m["entries"], 360.0);
  EXPECT_GE(m["head_detection"], 1.0);
  EXPECT_LE(m["head_angle_error_deg"], 4.9);
  EXPECT_GE(m["object_recall"], 1.0);
  EXPECT_GE(m["S_accuracy"], 1.0 - 1e-9);
  EXPECT_GE(m["L_accuracy"], 303.0 / 360.0 - 1e-9);
  EXPECT_GE(m["P_accuracy"], 303.0 / 360.0 - 1e-9);
}

TEST(Demo, IsDeterministic) {
  const fs::path cfg = kConfigs / "perspective_taking.yaml";
  ASSERT_TRUE(fs::exists(cfg)) << cfg;
  const auto a = perspecta_test::temp_dir("demo-a"), b = perspecta_test::temp_dir("demo-b");
  ASSERT_EQ(run_perspecta("run " + cfg.string() + " --frames 2 --quiet --out " + a.string(), false).exit_code, 0);
  // One thread: the serial executor, and head_pose.normalise's anchors one after another.
  ASSERT_EQ(run_perspecta("run " + cfg.string() + " --frames 2 --quiet --serial --threads 1 --out " + b.string(), false)
                .exit_code,
            0);
  EXPECT_EQ(slurp(a / "metrics.jsonl"), slurp(b / "metrics.jsonl"));
  EXPECT_EQ(slurp(a / "inputs.jsonl"), slurp(b / "inputs.jsonl"));
  const std::string P = slurp(a / "perception" / "perception.jsonl");
  EXPECT_FALSE(P.empty());
  EXPECT_EQ(P, slurp(b / "perception" / "perception.jsonl"));
}

// Issue 6 acceptance 1 and 3: the head-pose A/B report, its numbers equal to each
// variant run alone, and byte-identical input in every variant.
TEST(HeadPoseAb, ReportNumbersEqualSoloRunsOnIdenticalInput) {
  const fs::path cfg = kConfigs / "head_pose_ab.yaml";
  ASSERT_TRUE(fs::exists(cfg)) << cfg;
  const auto dir = perspecta_test::temp_dir("hp-ab");
  const auto r = run_perspecta("ab " + cfg.string() + " --frames 4 --quiet --out " + (dir / "ab").string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("identical input in every variant"), std::string::npos) << r.out;
  std::vector<std::string> variants;
  for (const auto& e : fs::directory_iterator(dir / "ab" / "variants")) variants.push_back(e.path().filename().string());
  std::sort(variants.begin(), variants.end());
  ASSERT_GE(variants.size(), 2u);
  const std::string recorded = slurp(dir / "ab" / "recording" / "inputs.jsonl");
  ASSERT_FALSE(recorded.empty());
  for (const auto& v : variants) {
    EXPECT_EQ(slurp(dir / "ab" / "variants" / v / "inputs.jsonl"), recorded) << v;
    const auto solo = dir / ("solo-" + v);
    const auto s = run_perspecta("run " + cfg.string() + " --variant " + v + " --frames 4 --quiet --out " + solo.string(), false);
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_EQ(slurp(solo / "metrics.jsonl"), slurp(dir / "ab" / "variants" / v / "metrics.jsonl")) << v;
    EXPECT_EQ(slurp(solo / "inputs.jsonl"), recorded) << v;
  }
  const auto md = slurp(dir / "ab" / "report" / "report.md");
  EXPECT_NE(md.find("Wilcoxon"), std::string::npos);
}

}  // namespace

namespace {

std::vector<fs::path> scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kConfigs / "scenes"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class Scene : public ::testing::TestWithParam<fs::path> {};

// Issue 3 acceptance 3: `perspecta run` on each scene writes PNG frames.
TEST_P(Scene, RendersToReadablePictures) {
  const fs::path scene = GetParam();
  if (perspecta_test::slurp(scene).find("makehuman") != std::string::npos &&
      !fs::exists(perspecta::data_path("makehuman")))
    GTEST_SKIP() << "data folder missing: " << perspecta::data_path("makehuman");
  const auto dir = perspecta_test::temp_dir("scene-" + scene.stem().string());
  const auto r = run_perspecta("run " + (kConfigs / "render_scene.yaml").string() + " --set camera.scene=" +
                                   scene.string() + " --quiet --out " + (dir / "run").string(),
                               false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"overlay_000000.png", "depth_000000.png", "topdown_000000.png"}) {
    const fs::path p = dir / "run" / "images" / png;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 10000u) << p << " is suspiciously small";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Scene, ::testing::ValuesIn(scenes()), name_of);

}  // namespace

namespace {
// Issue 8 acceptance 3: from 5 synthetic demonstrations (rendered, tracked, posed) the
// generalised trajectory is within 1 cm RMSE of the true underlying trajectory.
TEST(PbdLearning, GeneralisedTrajectoryWithinOneCentimetreOfTheTruth) {
  const fs::path cfg = kConfigs / "pbd_learning.yaml";
  ASSERT_TRUE(fs::exists(cfg)) << cfg;
  const auto dir = perspecta_test::temp_dir("pbd");
  const auto r = run_perspecta("run " + cfg.string() + " --quiet --out " + (dir / "run").string(), false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(slurp(dir / "run" / "metrics.jsonl"));
  std::string line;
  double rmse = -1;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["metric"] == "rmse_aligned" && j["node"] == "evaluate") rmse = j["value"].get<double>();
  }
  ASSERT_GE(rmse, 0.0) << "no rmse_aligned metric";
  EXPECT_LT(rmse, 0.01);
}
}  // namespace

namespace {
// docs/plugins.md is generated from the plugins' specs; it must match what is built.
TEST(Docs, PluginReferenceMatchesTheBuiltPlugins) {
  const auto r = run_perspecta("describe --markdown", false);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto committed = slurp(fs::path(PERSPECTA_SOURCE_DIR) / "docs" / "plugins.md");
  EXPECT_TRUE(r.out == committed)
      << "docs/plugins.md is out of date: regenerate it with\n  build/bin/perspecta describe --markdown > docs/plugins.md";
}
}  // namespace

