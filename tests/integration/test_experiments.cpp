// The papers' experiments as graphs (issue 15): every config under configs/experiments/
// runs through the real `perspecta ab`, and each headline figure its docs report is
// asserted here at its measured level. The runs are deterministic (seeded sources, the
// ab recording replayed into every variant): two runs gave identical reports, so the
// tolerances only absorb the rounding of the printed tables. Tests that need
// ${PERSPECTA_DATA} skip, naming the folder, when it is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <nlohmann/json.hpp>

#include "../core/cli_runner.hpp"
#include "perspecta/data.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const fs::path kExperiments = fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "experiments";

// `perspecta ab <config> <extra>`; returns report.json.
nlohmann::json run_ab_config(const fs::path& config, const std::string& extra = "") {
  const auto dir = perspecta_test::temp_dir("exp-" + config.stem().string());
  const auto r = run_perspecta("ab " + config.string() + " " + extra + " --quiet --out " + (dir / "ab").string(), false);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  if (r.exit_code != 0) return nlohmann::json();
  auto report = nlohmann::json::parse(slurp(dir / "ab" / "report" / "report.json"));
  fs::remove_all(dir);
  return report;
}

// `perspecta ab configs/experiments/<name>.yaml <extra>`; returns report.json.
nlohmann::json run_ab(const std::string& name, const std::string& extra = "") {
  return run_ab_config(kExperiments / (name + ".yaml"), extra);
}

// Mean of a per-frame metric ("node.metric") of one variant.
double mean_of(const nlohmann::json& report, const std::string& metric, const std::string& variant) {
  const auto& v = report["metrics"][metric]["per_variant"][variant];
  if (v.is_null() || v["mean"].is_null()) {
    ADD_FAILURE() << "no mean of " << metric << " for " << variant;
    return NAN;
  }
  return v["mean"].get<double>();
}

}  // namespace

// Paper A Fig. 6a-c (docs/experiments.md): level-1 accuracy of every tracer and of
// Algorithm 1 at every leaf size, all 30 frames of each scene. Measured (2026-12-22, with the
// surface march of issue 12's fourth session: through-the-measured-surface rule, noise band
// 4 mm + 4 mm/m² D²): every variant 100% on Fig. 6a, 6b and 6c (surface_march was 98.9% on
// Fig. 6a after the second round, and 80.0% on 6c before it).
TEST(Experiments, Level1Fig6TracersAndLeafSizes) {
  const std::vector<std::string> variants = {"voxel_traversal", "octomap",     "field_of_view", "surface_march",
                                             "leaf_m=0.005",    "leaf_m=0.01", "leaf_m=0.015",  "leaf_m=0.03"};
  for (const std::string scene : {"fig6a", "fig6b", "fig6c"}) {
    const auto report = run_ab("level1_" + scene);
    ASSERT_FALSE(report.is_null()) << scene;
    EXPECT_TRUE(report["input_hashes"]["identical"].get<bool>()) << scene;
    for (const auto& v : variants) {
      EXPECT_NEAR(mean_of(report, "eval_visibility.accuracy", v), 1.0, 1e-9) << scene << " " << v;
      EXPECT_EQ(report["metrics"]["eval_visibility.accuracy"]["per_variant"][v]["n"].get<int>(), 30) << scene << " " << v;
    }
  }
}

// Paper A Fig. 7 (docs/experiments.md): left / central / right of the joystick, toy and
// cup, all 30 frames. Measured: 100% with the true heads at every θ of the sweep and with
// 5° of head-angle noise; 93.3% with 10° (one of the three objects on the wrong side on 6 of
// the 30 frames); level 1 100% in every variant.
TEST(Experiments, Level2Fig7SidesWithExactAndNoisyHeads) {
  const auto report = run_ab("level2_fig7");
  ASSERT_FALSE(report.is_null());
  const std::map<std::string, double> sides = {{"true_heads", 1.0},      {"heads_noise_5deg", 1.0},
                                               {"heads_noise_10deg", 28.0 / 30.0}, {"theta_deg=2.5", 1.0},
                                               {"theta_deg=5", 1.0},     {"theta_deg=10", 1.0},
                                               {"theta_deg=20", 1.0}};
  for (const auto& [v, want] : sides) {
    EXPECT_NEAR(mean_of(report, "eval_sides.accuracy", v), want, 1e-9) << v;
    EXPECT_NEAR(mean_of(report, "eval_visibility.accuracy", v), 1.0, 1e-9) << v;
  }
}

// Paper B tracking on the 5 synthetic demonstrations (docs/tracking.md, "Result"): five
// variants of the config on the first 372 of its 930 frames (the trackers are causal, so
// these frames are those of the full run; the docs list their figures beside the full
// table). About 30 s of CPU, mostly the source's rendering.
TEST(Experiments, TrackingOnTheDemonstrations) {
  const auto report = run_ab("tracking_demos", "--variants weighted,unweighted,csrt,pose_on_truth,pose_on_truth_surface_axis --frames 372");
  ASSERT_FALSE(report.is_null());
  const auto stat = [&](const std::string& metric, const std::string& v, const std::string& what) {
    return report["metrics"]["evaluate." + metric]["per_variant"][v][what].get<double>();
  };
  EXPECT_EQ(report["metrics"]["evaluate.centre_error_px"]["per_variant"]["weighted"]["n"].get<int>(), 372);
  // The depth-weighted template: 1.66 px mean, 4.46 px worst, never lost.
  EXPECT_NEAR(stat("centre_error_px", "weighted", "mean"), 1.662, 0.0005);
  EXPECT_NEAR(stat("centre_error_px", "weighted", "max"), 4.4555, 0.0005);
  EXPECT_EQ(stat("lost", "weighted", "mean"), 0.0);
  // Without weights it drifts: 11.2 px mean, lost on 129 of the 372 frames.
  EXPECT_NEAR(stat("centre_error_px", "unweighted", "mean"), 11.189, 0.0005);
  EXPECT_NEAR(stat("lost", "unweighted", "mean"), 129.0 / 372.0, 1e-9);
  // CSRT is better on the box centre (1.23 px), worse on the pose position (2.65 mm vs 0.35).
  EXPECT_NEAR(stat("centre_error_px", "csrt", "mean"), 1.231, 0.0005);
  EXPECT_NEAR(stat("position_error_mm", "csrt", "mean"), 2.647, 0.0005);
  EXPECT_NEAR(stat("position_error_mm", "weighted", "mean"), 0.352, 0.0005);
  EXPECT_NEAR(stat("orientation_error_deg", "weighted", "mean"), 2.822, 0.0005);
  // The pose method alone on the true track (Eq. 6-8): 0.30 mm, 2.71°.
  EXPECT_NEAR(stat("position_error_mm", "pose_on_truth", "mean"), 0.298, 0.0005);
  EXPECT_NEAR(stat("orientation_error_deg", "pose_on_truth", "mean"), 2.713, 0.0005);
  // The surface axis (axis: surface) is not better: 2.965° on the same frames.
  EXPECT_NEAR(stat("orientation_error_deg", "pose_on_truth_surface_axis", "mean"), 2.965, 0.0005);
  EXPECT_NEAR(stat("position_error_mm", "pose_on_truth_surface_axis", "mean"), 0.298, 0.0005);
}

// Paper B end to end at the source's default spatial variation (docs/learning.md,
// Acceptance 3): every learner against the true underlying trajectory (x y z). Measured:
// rmse_aligned 10.62 mm for the paper's HMM pipeline, 9.49 mm for the DTW mean, 9.68 mm
// GMR, 9.43 mm ProMP: the pipeline is the worst of the four and misses 1 cm.
TEST(Experiments, PbdAtTheSourcesDefaultVariation) {
  const auto report = run_ab("pbd_default_variation");
  ASSERT_FALSE(report.is_null());
  const auto& v = report["final_metrics"]["evaluate.rmse_aligned"]["values"];
  const std::map<std::string, double> mm = {{"hmm_keypoints", 10.62}, {"dtw_mean", 9.49}, {"gmr", 9.68}, {"promp", 9.43}};
  for (const auto& [variant, want] : mm) EXPECT_NEAR(1000 * v[variant].get<double>(), want, 0.006) << variant;
  EXPECT_GT(1000 * v["hmm_keypoints"].get<double>(), 10.0);   // the 1 cm bound is missed
  const auto& tn = report["final_metrics"]["evaluate.rmse_time_normalised"]["values"];
  EXPECT_NEAR(1000 * tn["hmm_keypoints"].get<double>(), 13.06, 0.006);   // best of the four on this measure
  EXPECT_NEAR(1000 * tn["dtw_mean"].get<double>(), 15.78, 0.006);
}

// docs/head_pose.md, "A/B run": configs/head_pose_ab.yaml (the paper's setup: camera 57.5 cm
// above the robot root, 26° down, two parametric people about 2 m away), 90 frames, 180 true
// heads, the committed models/heads.forest. THE place to update when models/heads.forest is
// retrained (with kOwnCells in tools/head_pose_experiments/test_fig8_release.cpp). Measured
// 2026-12-22, 11:40, with session 4's forest; deterministic (two runs gave identical reports:
// spread 0), so the tolerances are the rounding of the table. The original estimator finds no
// head (the people are beyond its training views); both normalised variants find all 180;
// the skeleton variant is worse in yaw (3.92° vs 3.20°) and angle, better in pitch.
TEST(Experiments, HeadPoseAbTableWithTheCommittedForest) {
  const auto report = run_ab_config(fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "head_pose_ab.yaml");
  ASSERT_FALSE(report.is_null());
  EXPECT_TRUE(report["input_hashes"]["identical"].get<bool>());
  const auto n_of = [&](const std::string& metric, const std::string& v) {
    return report["metrics"]["evaluate." + metric]["per_variant"][v]["n"].get<int>();
  };
  // detection: the share of the frame's 2 true heads found; 90 frames -> 180 heads.
  EXPECT_EQ(n_of("detection", "original"), 90);
  EXPECT_NEAR(180 * mean_of(report, "evaluate.detection", "original"), 0.0, 1e-9);
  EXPECT_EQ(n_of("yaw_error_deg", "original"), 0);   // no head, no angle error
  for (const std::string v : {"original", "normalised", "normalised_skeleton"})
    EXPECT_NEAR(mean_of(report, "evaluate.false_positives", v), 0.0, 1e-9) << v;
  struct Row {
    std::string variant;
    double yaw, pitch, angle, nose_mm, position_mm;
  };
  for (const Row& r : {Row{"normalised", 3.20, 1.92, 4.07, 10.4, 9.1}, Row{"normalised_skeleton", 3.92, 1.79, 4.66, 10.7, 8.4}}) {
    EXPECT_NEAR(180 * mean_of(report, "evaluate.detection", r.variant), 180.0, 1e-9) << r.variant;
    EXPECT_EQ(n_of("yaw_error_deg", r.variant), 90) << r.variant;
    EXPECT_NEAR(mean_of(report, "evaluate.yaw_error_deg", r.variant), r.yaw, 0.005) << r.variant;
    EXPECT_NEAR(mean_of(report, "evaluate.pitch_error_deg", r.variant), r.pitch, 0.005) << r.variant;
    EXPECT_NEAR(mean_of(report, "evaluate.angle_error_deg", r.variant), r.angle, 0.005) << r.variant;
    EXPECT_NEAR(mean_of(report, "evaluate.nose_error_mm", r.variant), r.nose_mm, 0.05) << r.variant;
    EXPECT_NEAR(mean_of(report, "evaluate.position_error_mm", r.variant), r.position_mm, 0.05) << r.variant;
    // Detection paired by frame against the original: every one of the 90 differences is +1.
    const auto& w = report["metrics"]["evaluate.detection"]["paired"][r.variant]["wilcoxon"];
    EXPECT_EQ(w["n"].get<int>(), 90) << r.variant;
    EXPECT_NEAR(w["p"].get<double>(), 2.435e-21, 0.0005e-21) << r.variant;
  }
}

// Paper B's learners on the demonstrations' TRUE poses (docs/learning.md, Acceptance 3): no
// rendering noise, tracking or pose estimation, only the source's variation model (its default
// 1.0), four draws of 5 demonstrations (the sweep over first_demonstration: 0-4, 5-9, 10-14,
// 15-19), against the variation-free task. Measured 2026-12-22 (deterministic: the learners and
// the seeded source; the docs' run and this test's give the same values; spread 0, ±0.006 mm
// the rounding of the table): the paper's pipeline is worse than the DTW mean on every draw;
// the ProMP mean is the best of the four on every draw. About 18 s CPU (the source renders every
// frame; nothing reads them).
TEST(Experiments, PbdOnTheTruePosesFourDraws) {
  const auto report = run_ab("pbd_true_poses");
  ASSERT_FALSE(report.is_null());
  ASSERT_EQ(report["format"].get<std::string>(), "perspecta.ab_sweep_report");
  // rmse_aligned [mm] per draw (first demonstration) and learner.
  const std::map<std::string, std::map<std::string, double>> mm = {
      {"first_demonstration=0", {{"hmm_keypoints", 9.67}, {"dtw_mean", 9.47}, {"gmr", 9.95}, {"promp", 9.44}}},
      {"first_demonstration=5", {{"hmm_keypoints", 8.42}, {"dtw_mean", 7.90}, {"gmr", 8.08}, {"promp", 7.85}}},
      {"first_demonstration=10", {{"hmm_keypoints", 7.06}, {"dtw_mean", 5.40}, {"gmr", 5.63}, {"promp", 5.26}}},
      {"first_demonstration=15", {{"hmm_keypoints", 12.91}, {"dtw_mean", 12.50}, {"gmr", 12.47}, {"promp", 12.42}}},
  };
  std::map<std::string, bool> seen;
  for (const auto& value : report["values"]) {
    const std::string name = value["name"].get<std::string>();
    ASSERT_TRUE(mm.count(name)) << name;
    seen[name] = true;
    EXPECT_TRUE(value["inputs_identical"].get<bool>()) << name;
    const auto& v = value["final_metrics"]["evaluate.rmse_aligned"];
    for (const auto& [learner, want] : mm.at(name)) EXPECT_NEAR(1000 * v[learner].get<double>(), want, 0.006) << name << " " << learner;
    EXPECT_GT(v["hmm_keypoints"].get<double>(), v["dtw_mean"].get<double>()) << name;   // the pipeline is worse
  }
  EXPECT_EQ(seen.size(), mm.size());
}

// Paper B end to end at half the source's variation, configs/pbd_learning.yaml's setting
// (docs/learning.md, Acceptance 3, the rows at 0.5). Measured 2026-12-22 (deterministic, ±0.006
// mm the rounding): rmse_aligned 5.86 mm for the paper's pipeline (the 1 cm bound met), 5.02 mm
// for the DTW mean, 5.24 GMR, 4.88 ProMP: the pipeline is again the worst of the four on the
// DTW-aligned error, the best after linear time normalisation (6.60 against 15.04-15.11 mm).
TEST(Experiments, PbdAtHalfTheSourcesVariation) {
  const auto report = run_ab("pbd_half_variation");
  ASSERT_FALSE(report.is_null());
  struct Row {
    std::string learner;
    double aligned, dtw, time_normalised;
  };
  for (const Row& r : {Row{"hmm_keypoints", 5.86, 5.44, 6.60}, Row{"dtw_mean", 5.02, 4.91, 15.11},
                       Row{"gmr", 5.24, 5.08, 15.09}, Row{"promp", 4.88, 4.78, 15.04}}) {
    const auto value = [&](const std::string& metric) {
      return 1000 * report["final_metrics"]["evaluate." + metric]["values"][r.learner].get<double>();
    };
    EXPECT_NEAR(value("rmse_aligned"), r.aligned, 0.006) << r.learner;
    EXPECT_NEAR(value("dtw_distance"), r.dtw, 0.006) << r.learner;
    EXPECT_NEAR(value("rmse_time_normalised"), r.time_normalised, 0.006) << r.learner;
  }
}
