// perspecta-train-forest: trains the head-pose forest on rendered heads (docs/head_pose.md).
//
//   perspecta-train-forest --config small --out /tmp/heads.forest
//   perspecta-train-forest --config normalised --out models/heads.forest   # the committed model
//   perspecta-train-forest --evaluate-scenes models/heads.forest           # on the demo and Fig. 8 scenes
#include <chrono>
#include <filesystem>
#include <memory>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "head_training_data.hpp"
#include "scene_evaluation.hpp"
#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/head_pose/biwi.hpp"
#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/head_pose/forest_io.hpp"
#include "perspecta/head_pose/forest_trainer.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {

struct Preset {
  int images, trees, depth, tests, thresholds, min_samples, positives, negatives;
  TrainingViews views = TrainingViews::camera;
  double sample_fraction = 1.0, parametric_fraction = 0.2;
  int crop = 300;
};

// "test": seconds, for tests; "small": a few minutes; "default": camera views (the
// release's setup); "normalised": the committed model, trained on the views behind
// head_pose.normalise; "full": the configuration closest to Fanelli et al. (hours on 2 cores).
const std::map<std::string, Preset> kPresets = {
    {"test", {60, 2, 10, 100, 8, 10, 40, 40}},
    {"small", {300, 5, 13, 200, 10, 15, 50, 50}},
    {"default", {1200, 10, 15, 300, 10, 20, 60, 80}},
    {"normalised", {600, 8, 15, 250, 10, 20, 60, 30, TrainingViews::normalised, 0.6, 0.35, 260}},
    {"full", {6000, 10, 15, 2000, 10, 20, 80, 80}},
};

std::string clock(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%02d:%02d", int(s) / 60, int(s) % 60);
  return b;
}

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  if (x.size() < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

// Held-out renders: the validation's (seed * 7919 + 13) and the calibration's (seed * 7919 + 29)
// are two streams the training images (seed) never share.
std::vector<ValidationImage> held_out_renders(TrainingDataOptions d, int count, std::uint64_t stream) {
  d.seed = d.seed * 7919 + stream;
  d.normalised.decoy_fraction = 0;   // every held-out view holds its head
  return render_validation_images(d, count);
}
constexpr std::uint64_t kCalibrationStream = 29;
std::uint64_t validation_stream = 13;   // --validation-stream (29 = the calibration's renders, for choosing settings)

// Step 8 of forest_estimator.hpp: least squares of the true on the estimated yaw and pitch
// relative to a frame facing the camera (facing_ypr_deg; corrected = offset + gain * estimated)
// over the renders where a head was found, with the estimator's own settings and without any
// calibration the forest may already hold.
AngleCalibration fit_calibration(const Forest& forest, EstimatorParams params, const std::vector<ValidationImage>& images,
                                 int* used, AngleEstimation* estimation) {
  auto copy = std::make_shared<Forest>(forest);
  copy->calibration = AngleCalibration{};
  params.calibrate = false;
  const ForestEstimator est(copy, params);
  *estimation = {est.params().angle_weight_floor_deg, est.params().max_angle_spread_deg,
                 est.params().angle_mode_radius_deg};
  std::vector<double> tp, ep, ty, ey;
  for (const auto& v : images) {
    const auto heads = est.estimate(v.depth, v.K);
    if (heads.empty()) continue;
    const Eigen::Vector3d t = facing_ypr_deg(v.truth), e = facing_ypr_deg(heads[0].pose);
    ty.push_back(t[0]), ey.push_back(e[0]);
    tp.push_back(t[1]), ep.push_back(e[1]);
  }
  if (tp.size() < 10)
    throw InvalidInput("calibration: the forest found a head in only " + std::to_string(tp.size()) + " of " +
                       std::to_string(images.size()) + " held-out renders (at least 10 needed)");
  const auto fit = [](const std::vector<double>& est_v, const std::vector<double>& true_v, double& offset, double& gain) {
    gain = least_squares_slope(est_v, true_v);
    double me = 0, mt = 0;
    for (std::size_t i = 0; i < est_v.size(); ++i) me += est_v[i], mt += true_v[i];
    me /= double(est_v.size()), mt /= double(est_v.size());
    offset = mt - gain * me;
  };
  AngleCalibration c;
  c.present = true;
  fit(ep, tp, c.pitch_offset_deg, c.pitch_gain);
  fit(ey, ty, c.yaw_offset_deg, c.yaw_gain);
  *used = int(tp.size());
  return c;
}

// Detection rate and errors of a forest on held-out renders and on the real Biwi frames.
void run_validation(const std::string& file, const TrainingDataOptions& d, int count, const EstimatorParams& params) {
  auto forest = std::make_shared<const Forest>(load_forest(file));
  ForestEstimator est(forest, params);
  const auto images = held_out_renders(d, count, validation_stream);   // images the forest has not seen
  int found = 0;
  double pos = 0, ang = 0, yaw = 0, pitch = 0, roll = 0;
  std::vector<double> true_yaw, est_yaw, true_pitch, est_pitch;
  std::vector<double> facing_true_yaw, facing_est_yaw, facing_true_pitch, facing_est_pitch;
  double facing_yaw = 0, facing_pitch = 0;
  for (const auto& v : images) {
    const auto heads = est.estimate(v.depth, v.K);
    if (heads.empty()) continue;
    ++found;
    const ReleasePose& e = heads[0].pose;
    pos += (e.centre_mm - v.truth.centre_mm).norm();
    ang += rad2deg(Eigen::AngleAxisd(rotation_K_H(e).transpose() * rotation_K_H(v.truth)).angle());
    yaw += std::abs(e.yaw_deg - v.truth.yaw_deg);
    pitch += std::abs(e.pitch_deg - v.truth.pitch_deg);
    roll += std::abs(e.roll_deg - v.truth.roll_deg);
    true_yaw.push_back(v.truth.yaw_deg), est_yaw.push_back(e.yaw_deg);
    true_pitch.push_back(v.truth.pitch_deg), est_pitch.push_back(e.pitch_deg);
    const Eigen::Vector3d ft = facing_ypr_deg(v.truth), fe = facing_ypr_deg(e);
    facing_true_yaw.push_back(ft[0]), facing_est_yaw.push_back(fe[0]);
    facing_true_pitch.push_back(ft[1]), facing_est_pitch.push_back(fe[1]);
    facing_yaw += std::abs(fe[0] - ft[0]), facing_pitch += std::abs(fe[1] - ft[1]);
  }
  std::fprintf(stderr, "[validate] renders: %d/%d detected; mean position %.1f mm, angle %.1f deg, |yaw| %.1f, |pitch| %.1f, |roll| %.1f\n",
               found, count, pos / std::max(1, found), ang / std::max(1, found), yaw / std::max(1, found),
               pitch / std::max(1, found), roll / std::max(1, found));
  // Centre bias: the least-squares slope of the estimated against the true angle (1 = none,
  // 0 = the estimate does not follow the truth at all).
  std::fprintf(stderr, "[validate] renders: slope of estimated on true angle: yaw %.2f, pitch %.2f\n",
               least_squares_slope(true_yaw, est_yaw), least_squares_slope(true_pitch, est_pitch));
  // The same relative to a frame facing the camera (Eq. 10 yaw and pitch; the calibration's angles).
  std::fprintf(stderr,
               "[validate] renders, facing the camera: |yaw| %.1f, |pitch| %.1f; slope yaw %.2f, pitch %.2f\n",
               facing_yaw / std::max(1, found), facing_pitch / std::max(1, found),
               least_squares_slope(facing_true_yaw, facing_est_yaw),
               least_squares_slope(facing_true_pitch, facing_est_pitch));
  const auto biwi = data_path("fanelli-forest") / "biwi-frames";
  if (!std::filesystem::exists(biwi)) return;
  const Intrinsics K = read_biwi_calibration(biwi / "depth.cal");
  for (const char* f : {"00100", "00200", "00300"}) {
    const std::string base = (biwi / ("frame_" + std::string(f))).string();
    const ReleasePose truth = read_biwi_pose(base + "_pose.bin");
    const auto heads = est.estimate(read_biwi_depth(base + "_depth.bin"), K);
    if (heads.empty()) {
      std::fprintf(stderr, "[validate] Biwi %s: no head\n", f);
      continue;
    }
    const ReleasePose& e = heads[0].pose;
    std::fprintf(stderr, "[validate] Biwi %s: %zu head(s), position %.1f mm, angle %.1f deg (votes %d)\n", f,
                 heads.size(), (e.centre_mm - truth.centre_mm).norm(),
                 rad2deg(Eigen::AngleAxisd(rotation_K_H(e).transpose() * rotation_K_H(truth)).angle()),
                 heads[0].votes);
  }
}

// The forest behind head_pose.normalise on the demo scene (parametric heads) and the Fig. 8
// scene (MakeHuman heads, skipped without the data), every band of 1-2.5 m.
void run_scene_evaluation(const std::string& forest, int frame_step, bool smooth, const ParamTable& forest_params) {
  const std::filesystem::path configs = std::filesystem::path(PERSPECTA_SOURCE_DIR) / "configs" / "scenes";
  for (const char* name : {"two_people_table", "fig8_focal_points"}) {
    if (std::string(name) == "fig8_focal_points" && !std::filesystem::exists(data_path("makehuman") / "base.obj")) {
      std::printf("%s: skipped, MakeHuman data missing (%s)\n", name, data_path("makehuman").c_str());
      continue;
    }
    SceneEvaluationOptions o;
    o.scene = configs / (std::string(name) + ".yaml");
    o.forest = forest;
    o.forest_params = forest_params;
    o.frame_step = frame_step;
    o.smooth = smooth;
    const auto t0 = std::chrono::steady_clock::now();
    const auto bands = evaluate_on_scene(o);
    std::printf("%s", bands_table(std::string(name) + (smooth ? " (smoothed)" : ""), bands).c_str());
    std::fprintf(stderr, "[evaluate-scenes] %s: %.0f s\n", name,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Train the head-pose random regression forest on rendered heads"};
  std::string preset = "small", out, makehuman = data_path("makehuman").string();
  int images = 0, trees = 0, depth = 0, tests = 0, threads = 0;
  std::uint64_t seed = 1;
  bool no_makehuman = false, quiet = false;
  int validate = 0;
  std::string evaluate;
  std::string views, evaluate_scenes;
  int frame_step = 1;
  app.add_option("--config", preset, "preset: test, small, default, normalised, full")
      ->check(CLI::IsMember({"test", "small", "default", "normalised", "full"}));
  app.add_option("--views", views, "camera or normalised (overrides the preset)")->check(CLI::IsMember({"camera", "normalised"}));
  app.add_option("--out", out, "output .forest file");
  app.add_option("--images", images, "rendered training images (overrides the preset)");
  app.add_option("--trees", trees, "trees (overrides the preset)");
  app.add_option("--depth", depth, "maximum tree depth (overrides the preset)");
  app.add_option("--tests", tests, "random tests per node (overrides the preset)");
  app.add_option("--threads", threads, "threads (0 = all cores)");
  app.add_option("--seed", seed, "random seed");
  app.add_option("--makehuman", makehuman, "MakeHuman data folder");
  app.add_flag("--no-makehuman", no_makehuman, "parametric heads only");
  app.add_flag("--quiet", quiet, "no progress line");
  app.add_option("--validate", validate, "after training, evaluate on this many held-out rendered images and the Biwi frames");
  app.add_option("--evaluate", evaluate, "only evaluate this forest (file or release folder) on --validate images");
  app.add_option("--evaluate-scenes", evaluate_scenes,
                 "only evaluate this forest behind head_pose.normalise on the demo and Fig. 8 scenes at 1-2.5 m");
  app.add_option("--frame-step", frame_step, "--evaluate-scenes: every n-th frame")->check(CLI::PositiveNumber);
  bool smooth = false, no_noise = false;
  app.add_flag("--no-noise", no_noise, "render without the Kinect-like depth noise");
  std::vector<double> view_distance, view_pitch;
  double view_yaw = 0, view_roll = -1, parametric = -1;
  int min_samples = 0, positives = 0, negatives = 0, table_objects = 0;
  double decoys = 0;
  app.add_option("--table-objects", table_objects, "normalised views: up to this many objects on the table");
  app.add_option("--decoys", decoys, "normalised views: share of views anchored on a top that is not the head");
  app.add_option("--view-yaw", view_yaw, "normalised views: heads turned up to this many degrees from facing the robot");
  app.add_option("--view-pitch", view_pitch, "normalised views: Eq. 10 pitch range (min max, degrees, down > 0)")
      ->expected(2);
  app.add_option("--view-roll", view_roll, "normalised views: roll up to this many degrees");
  app.add_option("--parametric", parametric, "share of parametric heads (overrides the preset)");
  app.add_option("--min-samples", min_samples, "fewest patches per leaf (overrides the preset)");
  app.add_option("--positives", positives, "head patches per image (overrides the preset)");
  app.add_option("--negatives", negatives, "non-head patches per image (overrides the preset)");
  app.add_option("--view-distance", view_distance, "normalised views: head distance range from R (min max, metres)")
      ->expected(2);
  app.add_flag("--smooth", smooth, "--evaluate-scenes: score head_pose.smooth's output (defaults)");
  EstimatorParams estimator;
  bool no_calibrate = false;
  int calibrate = 0;
  app.add_option("--angle-weight-floor", estimator.angle_weight_floor_deg,
                 "estimation: votes' angles weigh 1 / (leaf spread^2 + floor^2); 0 = unweighted; -1 = the forest's");
  app.add_option("--max-angle-spread", estimator.max_angle_spread_deg,
                 "estimation: leaves with a larger angle spread do not vote on the angles; 0 = all vote; -1 = the "
                 "forest's");
  app.add_option("--angle-mode-radius", estimator.angle_mode_radius_deg,
                 "estimation: angles = mode of the votes (mean shift radius, degrees); 0 = mean; -1 = the forest's");
  app.add_flag("--no-calibrate", no_calibrate, "estimation: ignore the calibration the forest file holds");
  app.add_option("--calibrate", calibrate,
                 "fit the pitch / yaw calibration on this many held-out renders (after training, or of the "
                 "--evaluate forest, written to --out) with the estimation options given");
  app.add_option("--validation-stream", validation_stream,
                 "--validate renders seed * 7919 + this (13; 29 = the calibration's renders, to choose settings on)");
  CLI11_PARSE(app, argc, argv);
  estimator.calibrate = !no_calibrate;
  ParamTable forest_params = {{"angle_weight_floor_deg", estimator.angle_weight_floor_deg},
                              {"max_angle_spread_deg", estimator.max_angle_spread_deg},
                              {"angle_mode_radius_deg", estimator.angle_mode_radius_deg},
                              {"calibrate", estimator.calibrate}};

  try {
    const Preset p = kPresets.at(preset);
    if (!evaluate_scenes.empty()) {
      run_scene_evaluation(evaluate_scenes, frame_step, smooth, forest_params);
      return 0;
    }
    if (out.empty() && evaluate.empty()) throw InvalidInput("--out is required (the .forest file to write)");
    TrainingDataOptions d;
    d.images = images > 0 ? images : p.images;
    d.views = views.empty() ? p.views : views == "normalised" ? TrainingViews::normalised : TrainingViews::camera;
    d.parametric_fraction = p.parametric_fraction;
    d.noise = !no_noise;
    if (view_distance.size() == 2) {
      if (!(view_distance[0] > 0 && view_distance[1] > view_distance[0]))
        throw InvalidInput("--view-distance: expected 0 < min < max, got " + std::to_string(view_distance[0]) + " " +
                           std::to_string(view_distance[1]));
      d.normalised.min_distance_m = view_distance[0];
      d.normalised.max_distance_m = view_distance[1];
    }
    if (view_yaw > 0) d.normalised.yaw_deg = view_yaw;
    if (table_objects < 0) throw InvalidInput("--table-objects: expected >= 0, got " + std::to_string(table_objects));
    if (!(decoys >= 0 && decoys < 1)) throw InvalidInput("--decoys: expected a share in [0, 1), got " + std::to_string(decoys));
    d.normalised.table_objects = table_objects;
    d.normalised.decoy_fraction = decoys;
    if (view_roll >= 0) d.normalised.roll_deg = view_roll;
    if (view_pitch.size() == 2) {
      if (!(view_pitch[0] < view_pitch[1]))
        throw InvalidInput("--view-pitch: expected min < max, got " + std::to_string(view_pitch[0]) + " " +
                           std::to_string(view_pitch[1]));
      d.normalised.min_pitch_deg = view_pitch[0];
      d.normalised.max_pitch_deg = view_pitch[1];
    }
    if (parametric >= 0) {
      if (parametric > 1) throw InvalidInput("--parametric: expected a share in [0, 1], got " + std::to_string(parametric));
      d.parametric_fraction = parametric;
    }
    d.seed = seed;
    d.threads = threads;
    d.samples.positives = positives > 0 ? positives : p.positives;
    d.samples.negatives = negatives > 0 ? negatives : p.negatives;
    d.samples.crop = p.crop;
    if (!no_makehuman) d.makehuman_dir = makehuman;
    TrainerParams t;
    t.trees = trees > 0 ? trees : p.trees;
    t.max_depth = depth > 0 ? depth : p.depth;
    t.tests_per_node = tests > 0 ? tests : p.tests;
    t.thresholds_per_test = p.thresholds;
    t.min_samples = min_samples > 0 ? min_samples : p.min_samples;
    t.sample_fraction = p.sample_fraction;
    t.threads = threads;
    t.seed = seed;

    // The calibration, stored in the forest file and its description (what it was fitted on).
    const auto add_calibration = [&](Forest& forest, nlohmann::json& desc) {
      int used = 0;
      forest.calibration = fit_calibration(forest, estimator, held_out_renders(d, calibrate, kCalibrationStream),
                                           &used, &forest.estimation);
      const AngleCalibration& c = forest.calibration;
      const AngleEstimation& e = forest.estimation;
      desc["calibration"] = {
          {"fitted_on", "held-out training renders (seed * 7919 + 29), no evaluation scene"},
          {"renders", calibrate},
          {"heads_found", used},
          {"pitch", {{"offset_deg", c.pitch_offset_deg}, {"gain", c.pitch_gain}}},
          {"yaw", {{"offset_deg", c.yaw_offset_deg}, {"gain", c.yaw_gain}}},
          {"estimator",
           {{"angle_weight_floor_deg", e.weight_floor_deg},
            {"max_angle_spread_deg", e.max_spread_deg},
            {"angle_mode_radius_deg", e.mode_radius_deg}}}};
      std::fprintf(stderr, "[calibrate] %d/%d renders: pitch = %.3f + %.3f * estimated, yaw = %.3f + %.3f * estimated\n",
                   used, calibrate, c.pitch_offset_deg, c.pitch_gain, c.yaw_offset_deg, c.yaw_gain);
    };
    if (!evaluate.empty()) {
      if (calibrate > 0) {
        if (out.empty()) throw InvalidInput("--calibrate with --evaluate needs --out (the calibrated .forest to write)");
        Forest forest = load_forest(evaluate);
        nlohmann::json desc = nlohmann::json::object();
        if (!forest.description.empty()) {
          desc = nlohmann::json::parse(forest.description, nullptr, false);
          if (desc.is_discarded() || !desc.is_object())
            desc = nlohmann::json{{"original_description", forest.description}};
        }
        add_calibration(forest, desc);
        forest.description = desc.dump();
        write_forest(forest, out);
        std::fprintf(stderr, "[calibrate] wrote %s\n", out.c_str());
        if (validate > 0) run_validation(out, d, validate, estimator);
        return 0;
      }
      run_validation(evaluate, d, std::max(1, validate), estimator);
      return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    TrainingData data = render_training_data(d, [&](int done, int total) {
      if (!quiet) std::fprintf(stderr, "\r[train-forest] rendering %d/%d images  %s", done, total, clock(elapsed()).c_str());
    });
    const double render_s = elapsed();
    std::size_t heads = 0;
    for (const auto& s : data.set.samples) heads += s.head;
    if (!quiet)
      std::fprintf(stderr, "\n[train-forest] %zu patches (%zu head) from %d MakeHuman + %d parametric heads\n",
                   data.set.samples.size(), heads, data.makehuman_heads, data.parametric_heads);

    const auto t1 = std::chrono::steady_clock::now();
    Forest forest = ForestTrainer(t).train(data.set, [&](const TrainingProgress& pr) {
      if (quiet) return;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      const double frac = double(pr.samples_placed) / double(std::max<std::size_t>(1, pr.samples_total));
      std::fprintf(stderr, "\r[train-forest] trees %d/%d done, %5.1f%% of patches in leaves, %s elapsed, ~%s left   ",
                   pr.trees_done, pr.trees_total, 100 * frac, clock(s).c_str(),
                   frac > 0.01 ? clock(s / frac - s).c_str() : "--:--");
    });
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();

    nlohmann::json desc = {
        {"format", "perspecta head-pose forest"},
        {"trainer", "perspecta-train-forest"},
        {"config", preset},
        {"seed", seed},
        {"images", d.images},
        {"makehuman_heads", data.makehuman_heads},
        {"parametric_heads", data.parametric_heads},
        {"patches", data.set.samples.size()},
        {"head_patches", heads},
        {"trees", t.trees},
        {"max_depth", t.max_depth},
        {"tests_per_node", t.tests_per_node},
        {"thresholds_per_test", t.thresholds_per_test},
        {"min_samples", t.min_samples},
        {"sample_fraction", t.sample_fraction},
        {"views", d.views == TrainingViews::normalised ? "normalised" : "camera"},
        {"parametric_fraction", d.parametric_fraction},
        {"crop_px", d.samples.crop},
        {"positives_per_image", d.samples.positives},
        {"negatives_per_image", d.samples.negatives},
        {"lambda", t.lambda},
        {"pose_range_deg", d.views == TrainingViews::normalised
                               ? nlohmann::json{{"yaw", d.normalised.yaw_deg},
                                                {"pitch", {d.normalised.min_pitch_deg, d.normalised.max_pitch_deg}},
                                                {"roll", d.normalised.roll_deg}}
                               : nlohmann::json{{"yaw", d.yaw_deg}, {"pitch", d.pitch_deg}, {"roll", d.roll_deg}}},
        {"distance_m", d.views == TrainingViews::normalised
                           ? nlohmann::json{d.normalised.min_distance_m, d.normalised.max_distance_m}
                           : nlohmann::json{d.min_distance_m, d.max_distance_m}},
        {"noise", d.noise},
        {"table_objects", d.normalised.table_objects},
        {"decoy_fraction", d.normalised.decoy_fraction},
        {"nose_offset_m", {data.mean_nose_G.x(), data.mean_nose_G.y(), data.mean_nose_G.z()}},
        {"render_seconds", render_s},
        {"train_seconds", train_s},
        {"patches_per_second", double(data.set.samples.size()) * t.trees / std::max(1e-9, train_s)}};
    if (calibrate > 0) add_calibration(forest, desc);
    forest.description = desc.dump();
    write_forest(forest, out);
    std::size_t leaves = 0;
    for (const Tree& tr : forest.trees) leaves += tr.leaves.size();
    std::fprintf(stderr, "\n[train-forest] wrote %s: %d trees, %zu leaves; render %.0f s, train %.0f s (%.0f patches/s)\n",
                 out.c_str(), t.trees, leaves, render_s, train_s,
                 double(data.set.samples.size()) * t.trees / std::max(1e-9, train_s));
    if (validate > 0) run_validation(out, d, validate, estimator);
  } catch (const InvalidInput& e) {
    std::cerr << "perspecta-train-forest: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "perspecta-train-forest: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
