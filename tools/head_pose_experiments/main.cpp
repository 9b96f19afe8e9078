// perspecta-head-pose-experiments: paper A §VI-A (Fig. 5), §VI-C (Fig. 8) in simulation,
// tabulated from the run folder of `perspecta ab configs/experiments/fig8_distance_*.yaml`
// through core/ab (the ab-experiments sections of docs/head_pose.md, plots into
// docs/images/head_pose_ab_*.png); and the real Biwi frames seen from a virtual robot
// camera, tabulated from `perspecta ab configs/experiments/biwi_robot_camera.yaml` (the
// experiments section). It computes no estimate itself.
//
//   perspecta ab configs/experiments/fig8_distance_release.yaml --out DIR
//   perspecta-head-pose-experiments --from-ab DIR --docs docs
//   perspecta ab configs/experiments/biwi_robot_camera.yaml --out DIR2
//   perspecta-head-pose-experiments --biwi-from-ab DIR2 --docs docs     # the Biwi frames
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "perspecta/ab/descriptive.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/ab/unit_comparison.hpp"
#include "perspecta/errors.hpp"
#include "plot.hpp"

using namespace perspecta;
namespace plot = perspecta::head_pose::plot;
namespace fs = std::filesystem;

namespace {

// Per (method, frame) record of the scene experiment.
struct Record {
  int subject = 0, focal = 0;
  bool detected = false;
  double yaw_err = NAN, pitch_err = NAN, position_mm = NAN, horizontal_err = NAN;
};

// Fig. 8: a - b of the horizontal error over independent units (core/ab): the frames of one
// subject looking at one focal point where both methods detected the head are one unit;
// subjects are the clusters. a and b: the same frames in the same order.
ab::UnitComparison fig8_test(const std::vector<Record>& a, const std::vector<Record>& b) {
  if (a.size() != b.size())
    throw InvalidInput("Fig. 8 test: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " frames");
  std::vector<ab::PairedObservation> obs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].subject != b[i].subject || a[i].focal != b[i].focal)
      throw InvalidInput("Fig. 8 test: frame " + std::to_string(i) + " is of another subject or focal point");
    if (!a[i].detected || !b[i].detected) continue;
    const std::string subject = "subject " + std::to_string(a[i].subject);
    obs.push_back({subject, subject + " / focal " + std::to_string(a[i].focal), a[i].horizontal_err,
                   b[i].horizontal_err});
  }
  return ab::compare_units(obs);
}

// One estimator of an ab run (a variant): its rows' name and the heads node's latency.
struct Method {
  std::string name, forest_name, variant;   // variant: original, normalised, normalised_skeleton
  double total_ms = 0;
  int calls = 0;
};

std::string fmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// Mean and standard deviation of the finite values (core/ab); NaN when undefined.
double mean(const std::vector<double>& v) { return ab::describe(v).mean; }
double stddev(const std::vector<double>& v) { return ab::describe(v).std_dev; }

std::string pfmt(double p) {
  if (!std::isfinite(p)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", p);
  return b;
}


// prefix: of the plot files ("head_pose_" for the simulation here, "head_pose_ab_" for an ab run);
// scene_text: where the frames come from.
std::string report_scene(const std::vector<Method*>& methods, std::map<std::string, std::vector<Record>>& records,
                         double distance, const std::string& scene_text, const fs::path& images,
                         const std::string& prefix) {
  std::ostringstream md;
  const std::string tag = "_" + fmt(distance) + "m";
  // ---- Fig. 5 table ----
  md << "### Fig. 5 in simulation, subjects at " << fmt(distance) << " m: 6 subjects x 5 horizontal head angles\n\n"
     << scene_text << " with the subjects at " << fmt(distance) << " m: six MakeHuman subjects in front of the robot, the camera 57.5 cm above the robot root and pitched "
        "26° down; each subject looks at five focal points (horizontal head angles about ±33°, ±20°, 0°), two "
        "frames each (60 frames). Detection: a head within 25 cm of the true centre. Errors over detected heads; "
        "yaw and pitch of the head frame in the robot frame R.\n\n"
     << "| forest | method | detected | mean yaw error (°) | mean pitch error (°) | mean centre error (mm) |"
        " yaw error at ±33° | at ±20° | at 0° | ms / frame |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (Method* m : methods) {
    const auto& rs = records[m->name];
    std::vector<double> yaw, pitch, pos, y33, y20, y0;
    int det = 0;
    for (const Record& r : rs) {
      det += r.detected;
      yaw.push_back(r.yaw_err);
      pitch.push_back(r.pitch_err);
      pos.push_back(r.position_mm);
      (r.focal == 2 ? y0 : (r.focal == 1 || r.focal == 3) ? y20 : y33).push_back(r.yaw_err);
    }
    md << "| " << m->forest_name << " | " << m->variant << " | " << det << "/" << rs.size() << " | " << fmt(mean(yaw))
       << " | " << fmt(mean(pitch)) << " | " << fmt(mean(pos), 0) << " | " << fmt(mean(y33)) << " | " << fmt(mean(y20))
       << " | " << fmt(mean(y0)) << " | " << fmt(m->total_ms / std::max(1, m->calls), 0) << " |\n";
  }
  md << "\nDetections per subject (of 10 frames):\n\n| forest | method | s1 | s2 | s3 | s4 | s5 | s6 |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (Method* m : methods) {
    int d[6] = {0, 0, 0, 0, 0, 0};
    for (const Record& r : records[m->name])
      if (r.detected && r.subject < 6) ++d[r.subject];
    md << "| " << m->forest_name << " | " << m->variant;
    for (int k : d) md << " | " << k;
    md << " |\n";
  }

  // ---- Fig. 5 plot: detection per focal point (an ab run records the errors, not the
  // estimated angles: no scatter of estimated against true angle) ----
  const plot::Colour orig{60, 60, 220}, norm{60, 170, 60}, skel{200, 120, 40};
  std::set<std::string> forests;
  for (Method* m : methods) forests.insert(m->forest_name);
  for (const std::string& fname : forests) {
    std::vector<plot::Series> det_bars;
    for (Method* m : methods) {
      if (m->forest_name != fname) continue;
      const plot::Colour c = m->variant == "original" ? orig : m->variant == "normalised" ? norm : skel;
      double det[5] = {0, 0, 0, 0, 0}, cnt[5] = {0, 0, 0, 0, 0};
      for (const Record& r : records[m->name]) {
        cnt[r.focal] += 1;
        det[r.focal] += r.detected;
      }
      plot::Series b{m->variant, c, {}, {}, {}};
      for (int f = 0; f < 5; ++f) b.y.push_back(cnt[f] > 0 ? 100.0 * det[f] / cnt[f] : NAN);
      det_bars.push_back(b);
    }
    plot::Axes b;
    b.title = "Fig. 5: heads detected per focal point (" + fname + " forest, " + fmt(distance) + " m)";
    b.x_label = "focal point (horizontal head angle)";
    b.y_label = "detected (%)";
    b.y_min = 0, b.y_max = 130, b.y_step = 20;
    plot::bar_plot(images / (prefix + "fig5_detection_" + fname + tag + ".png"), b,
                   {"far left", "left", "centre", "right", "far right"}, det_bars);
  }

  // ---- Fig. 8: horizontal error at the focal points, original vs normalised, paired test ----
  md << "\n### Fig. 8 in simulation, subjects at " << fmt(distance) << " m: horizontal error of spatial perspective taking\n\n"
     << "Horizontal error = |azimuth| (Eq. 13, atan2(o_y, o_x)) of the focal point in the estimated head frame "
        "H_j (Eq. 14); the subject looks at it, so the true azimuth is 0. Means over the 6 subjects x 2 frames "
        "(detected heads); the tests below.\n\n"
     << "| forest | method | far left | left | centre | right | far right | all |\n|---|---|---|---|---|---|---|---|\n";
  for (Method* m : methods) {
    std::vector<double> per[5], all;
    for (const Record& r : records[m->name]) {
      per[r.focal].push_back(r.horizontal_err);
      all.push_back(r.horizontal_err);
    }
    md << "| " << m->forest_name << " | " << m->variant;
    for (auto& v : per) md << " | " << fmt(mean(v));
    md << " | " << fmt(mean(all)) << " |\n";
  }
  md << "\nPaired over independent units: the frames of one subject looking at one focal point are averaged into "
        "one unit (subject x focal point, both methods detected the head in the frame); n = units. The Wilcoxon "
        "signed-rank and t tests treat units as independent; the permutation test flips the signs of all units of "
        "a subject together (subjects are the independent draws, so its p cannot go below 2 / 2^subjects); the "
        "95 % interval of the mean difference and of d_z (mean / sd of the per-subject differences) come from a "
        "bootstrap over subjects (10 000 resamples, seed 1). All from core/ab.\n\n"
     << "| forest | comparison | frames | units (n) | subjects | mean difference (°) [95 % CI] | d_z [95 % CI] | "
        "Wilcoxon p | paired t p | permutation p (floor) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& fname : forests) {
    const Method *o = nullptr, *n = nullptr, *s = nullptr;
    for (Method* m : methods)
      if (m->forest_name == fname) (m->variant == "original" ? o : m->variant == "normalised" ? n : s) = m;
    std::vector<plot::Series> bars;
    std::string p_text;
    for (const Method* other : {n, s}) {
      if (!o || !other) continue;
      const ab::UnitComparison t = fig8_test(records[o->name], records[other->name]);
      md << "| " << fname << " | original vs " << other->variant << " | " << t.observations << " | " << t.units << " | "
         << t.clusters << " | " << fmt(t.ci.estimate) << " [" << fmt(t.ci.ci_low) << ", " << fmt(t.ci.ci_high)
         << "] | " << fmt(t.ci.effect) << " [" << fmt(t.ci.effect_low) << ", " << fmt(t.ci.effect_high) << "] | "
         << pfmt(t.wilcoxon.p) << " | " << pfmt(t.t_test.p) << " | " << pfmt(t.permutation.p) << " ("
         << pfmt(t.permutation.p_floor) << ") |\n";
      if (other == n && t.units > 1) p_text = ", n = " + std::to_string(t.units) + " units, permutation p = " + pfmt(t.permutation.p);
    }
    for (const Method* m : {o, n, s}) {
      if (!m) continue;
      const plot::Colour c = m->variant == "original" ? orig : m->variant == "normalised" ? norm : skel;
      plot::Series b{m->variant, c, {}, {}, {}};
      for (int f = 0; f < 5; ++f) {
        std::vector<double> v;
        for (const Record& r : records[m->name])
          if (r.focal == f) v.push_back(r.horizontal_err);
        b.y.push_back(mean(v));
        b.y_err.push_back(stddev(v));
      }
      bars.push_back(b);
    }
    plot::Axes a;
    a.title = "Fig. 8: horizontal error (" + fname + " forest, " + fmt(distance) + " m" + p_text + ")";
    a.x_label = "focal point";
    a.y_label = "horizontal error (deg), mean +- sd";
    a.y_min = 0, a.y_max = 60, a.y_step = 10;
    plot::bar_plot(images / (prefix + "fig8_" + fname + tag + ".png"), a, {"far left", "left", "centre", "right", "far right"},
                   bars);
  }
  return md.str();
}

// Detection and yaw error against the subjects' distance, per method.
std::string distance_summary(const std::vector<Method*>& methods,
                             std::map<double, std::map<std::string, std::vector<Record>>>& by_distance,
                             const fs::path& images, const std::string& prefix) {
  std::ostringstream md;
  md << "### Against the subjects' distance\n\nThe same 60 frames with the subjects at each distance from the "
        "robot root (the camera is mounted straight above the robot root, so this is also the horizontal camera-to-head distance). Cells: detected / 60, mean yaw error "
        "(°), mean horizontal error of Fig. 8 (°).\n\n| forest | method |";
  for (const auto& [d, _] : by_distance) md << " " << fmt(d) << " m |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < by_distance.size(); ++i) md << "---|";
  md << "\n";
  std::set<std::string> forests;
  for (Method* m : methods) forests.insert(m->forest_name);
  const plot::Colour colours[3] = {{60, 60, 220}, {60, 170, 60}, {200, 120, 40}};
  std::map<std::string, std::vector<plot::Series>> det_plot, yaw_plot;
  for (Method* m : methods) {
    md << "| " << m->forest_name << " | " << m->variant << " |";
    const int ci = m->variant == "original" ? 0 : m->variant == "normalised" ? 1 : 2;
    plot::Series det{m->variant, colours[ci], {}, {}, {}}, yaw{m->variant, colours[ci], {}, {}, {}};
    for (auto& [d, recs] : by_distance) {
      const auto& rs = recs[m->name];
      std::vector<double> ye, he;
      int n = 0;
      for (const Record& r : rs) n += r.detected, ye.push_back(r.yaw_err), he.push_back(r.horizontal_err);
      md << " " << n << " / " << fmt(mean(ye)) << " / " << fmt(mean(he)) << " |";
      det.x.push_back(d);
      det.y.push_back(rs.empty() ? NAN : 100.0 * n / double(rs.size()));
      yaw.x.push_back(d);
      yaw.y.push_back(mean(ye));
    }
    md << "\n";
    det_plot[m->forest_name].push_back(det);
    yaw_plot[m->forest_name].push_back(yaw);
  }
  for (const std::string& f : forests) {
    plot::Axes a;
    a.title = "Heads detected against distance (" + f + " forest)";
    a.x_label = "subject distance from the robot root (m)";
    a.y_label = "detected (%)";
    a.x_min = 1.0, a.x_max = 2.6, a.x_step = 0.2, a.y_min = 0, a.y_max = 110, a.y_step = 20;
    a.legend_bottom = true;
    plot::line_plot(images / (prefix + "distance_detection_" + f + ".png"), a, det_plot[f]);
    a.title = "Mean yaw error against distance (" + f + " forest)";
    a.y_label = "mean yaw error (deg)";
    a.y_max = 40, a.y_step = 5;
    a.legend_bottom = false;
    plot::line_plot(images / (prefix + "distance_yaw_" + f + ".png"), a, yaw_plot[f]);
  }
  return md.str();
}

// Acceptance 4: the real Biwi frames moved into the paper's robot camera, tabulated from a
// `perspecta ab configs/experiments/biwi_robot_camera.yaml --out DIR` run: variants
// <forest>_<method>/distance_m=<d> (forest release / own, method original / normalised; the
// sweep over the distance crossed with them), folders <forest>_<method>_distance_m=<d>; frame k of
// each is Biwi frame kBiwiFrames[k]; eval.detection, eval.position_error_mm and
// eval.angle_error_deg per frame.
const char* const kBiwiFrames[] = {"00100", "00200", "00300"};

std::string biwi_from_ab(const fs::path& dir) {
  const fs::path vdir = dir / "variants";
  if (!fs::is_directory(vdir))
    throw InvalidInput("--biwi-from-ab " + dir.string() + ": no " + vdir.string() +
                       " (expected the folder of `perspecta ab configs/experiments/biwi_robot_camera.yaml --out DIR`)");
  struct Key {
    std::string forest;
    double distance;
    std::string method;
  };
  std::vector<std::pair<std::string, std::string>> dirs;
  std::map<std::string, Key> keys;
  for (const auto& entry : fs::directory_iterator(vdir)) {
    if (!entry.is_directory()) continue;
    const std::string v = entry.path().filename().string();
    // <forest>_<method>_distance_m=<d>: the folder of variant <forest>_<method>/distance_m=<d>
    // (the config's sweep over view.distance_m, crossed with the four estimators).
    const std::string tag = "_distance_m=";
    const auto at = v.find(tag);
    double d = NAN;
    if (at != std::string::npos) {
      try {
        std::size_t used = 0;
        d = std::stod(v.substr(at + tag.size()), &used);
        if (used != v.size() - at - tag.size()) d = NAN;
      } catch (const std::exception&) {
        d = NAN;
      }
    }
    const std::string estimator = at == std::string::npos ? "" : v.substr(0, at);
    const auto u = estimator.find('_');
    const std::string forest = u == std::string::npos ? "" : estimator.substr(0, u);
    const std::string method = u == std::string::npos ? "" : estimator.substr(u + 1);
    if (!std::isfinite(d) || (forest != "release" && forest != "own") || (method != "original" && method != "normalised"))
      throw InvalidInput("--biwi-from-ab " + dir.string() + ": variant folder '" + v +
                         "' is not named <release|own>_<original|normalised>_distance_m=<distance> (the variants of "
                         "configs/experiments/biwi_robot_camera.yaml, <forest>_<method>/distance_m=<d>)");
    dirs.emplace_back(v, entry.path().string());
    keys[v] = Key{forest, d, method};
  }
  if (dirs.empty())
    throw InvalidInput("--biwi-from-ab " + dir.string() + ": no variant run folder in " + vdir.string());
  const ab::RunMetrics rm = ab::load_run_directories(dirs);
  // (forest order, frame, distance) -> method -> cell
  std::map<std::tuple<int, int, double>, std::map<std::string, std::string>> rows;
  for (const auto& [v, key] : keys) {
    const ab::VariantData& vd = rm.variant(v);
    const auto series = [&](const std::string& metric) -> const ab::FrameSeries& {
      const auto it = vd.metrics.find("eval." + metric);
      if (it == vd.metrics.end())
        throw InvalidInput("--biwi-from-ab " + dir.string() + ": variant " + v + " has no eval." + metric + " metric");
      return it->second;
    };
    const ab::FrameSeries &det = series("detection"), &pos = series("position_error_mm"), &ang = series("angle_error_deg");
    for (const auto& [k, detected] : det) {
      if (k < 0 || k >= std::int64_t(std::size(kBiwiFrames)))
        throw InvalidInput("--biwi-from-ab " + dir.string() + ": variant " + v + " has frame " + std::to_string(k) +
                           "; the config plays the " + std::to_string(std::size(kBiwiFrames)) + " released Biwi frames");
      const auto at = [k = k](const ab::FrameSeries& s) {
        const auto it = s.find(k);
        return it == s.end() ? NAN : it->second;
      };
      rows[{key.forest == "release" ? 0 : 1, int(k), key.distance}][key.method] =
          detected >= 1.0 ? fmt(at(pos), 0) + " / " + fmt(at(ang)) : "not detected";
    }
  }
  std::ostringstream md;
  md << "### Real data: the Biwi frames seen by a virtual robot camera\n\n"
     << "Each Biwi frame's cloud is moved into a camera 57.5 cm higher than Biwi's, pitched 26° down, with the "
        "head 1.5, 2.0 or 2.5 m ahead horizontally, and splatted into a 640x480 depth image (fx = fy = 575.816) "
        "by `sensor.reproject`. Original: the forest on that image (depth cut raised to 3.5 m); normalised: "
        "head_pose.normalise (robot_frame, head_tops anchors) around the same forest. Errors against the Biwi "
        "ground truth moved into the same camera.\n\n"
     << "| forest | frame | distance (m) | original: centre error (mm) / angle error (°) | normalised: centre error (mm)"
        " / angle error (°) |\n|---|---|---|---|---|\n";
  for (const auto& [key, cells] : rows) {
    const auto& [forest, frame, distance] = key;
    md << "| " << (forest == 0 ? "release" : "own") << " | " << kBiwiFrames[frame] << " | " << fmt(distance);
    for (const char* m : {"original", "normalised"}) {
      const auto it = cells.find(m);
      md << " | " << (it == cells.end() ? "–" : it->second);
    }
    md << " |\n";
  }
  return md.str();
}

// The subjects' distance of a sweep value: the scene file's name ends in _<d>m.yaml
// (configs/experiments/scenes/fig8_focal_points_<d>m.yaml).
double distance_of(const ab::SweepRun& run, const fs::path& dir) {
  const std::string v = run.value;
  const auto m = v.rfind("m.yaml");
  const auto u = v.rfind('_', m);
  double d = NAN;
  if (m != std::string::npos && u != std::string::npos && m + 6 == v.size()) {
    try {
      std::size_t used = 0;
      d = std::stod(v.substr(u + 1, m - u - 1), &used);
      if (used != m - u - 1) d = NAN;
    } catch (const std::exception&) {
      d = NAN;
    }
  }
  if (!std::isfinite(d) || d <= 0)
    throw InvalidInput("--from-ab " + dir.string() + ": sweep value '" + run.name +
                       "' is not a scene named ..._<distance>m.yaml (expected the sweep of "
                       "configs/experiments/fig8_distance_*.yaml)");
  return d;
}

// Records of a `perspecta ab configs/experiments/fig8_distance_release.yaml` run (a sweep over
// the camera's scene, DIR/sweep.json): per distance and variant (original, normalised,
// normalised_skeleton) the evaluator's per-frame detection, yaw / pitch / centre and Fig. 8
// horizontal errors; frame k is subject k / 10 looking at focal point (k % 10) / 2. ms / frame:
// the heads node's latency.
std::map<double, std::map<std::string, std::vector<Record>>> records_from_ab(const fs::path& dir,
                                                                              const std::string& forest_name,
                                                                              std::vector<Method>& methods) {
  if (!ab::has_sweep_index(dir.string()))
    throw InvalidInput("--from-ab " + dir.string() + ": no " + ab::kSweepFile +
                       " (expected the folder of `perspecta ab configs/experiments/fig8_distance_*.yaml --out DIR`, "
                       "a sweep over the camera's scene with variants/original, normalised, normalised_skeleton)");
  const ab::SweepIndex index = ab::read_sweep_index(dir.string());
  std::map<double, std::map<std::string, std::vector<Record>>> out;
  std::map<std::string, std::pair<double, int>> latency;   // variant -> (ms, calls)
  std::vector<std::string> variants;
  for (const ab::SweepRun& run : index.runs) {
    const double d = distance_of(run, dir);
    const fs::path vdir = dir / run.folder / "variants";
    std::vector<std::pair<std::string, std::string>> dirs;
    for (const char* v : {"original", "normalised", "normalised_skeleton"})
      if (fs::is_directory(vdir / v)) dirs.emplace_back(v, (vdir / v).string());
    if (dirs.empty())
      throw InvalidInput("--from-ab " + dir.string() + ": no " + (vdir / "original").string() +
                         ", normalised or normalised_skeleton run folder");
    if (variants.empty())
      for (const auto& [v, _] : dirs) variants.push_back(v);
    const ab::RunMetrics rm = ab::load_run_directories(dirs);
    for (const auto& [variant, _] : dirs) {
      const ab::VariantData& vd = rm.variant(variant);
      const auto series = [&](const std::string& metric) -> const ab::FrameSeries& {
        static const ab::FrameSeries none;
        const auto it = vd.metrics.find("eval." + metric);
        return it == vd.metrics.end() ? none : it->second;
      };
      const auto at = [](const ab::FrameSeries& s, std::int64_t k) {
        const auto it = s.find(k);
        return it == s.end() ? NAN : it->second;
      };
      const ab::FrameSeries& det = series("detection");
      if (det.empty())
        throw InvalidInput("--from-ab " + dir.string() + ": " + run.name + ", variant " + variant +
                           ": no eval.detection metric");
      std::vector<Record>& rs = out[d][forest_name + " " + variant];
      for (const auto& [k, detected] : det) {
        Record r;
        r.subject = int(k / 10);
        r.focal = int(k % 10) / 2;
        r.detected = detected >= 1.0;
        if (r.detected) {
          r.yaw_err = at(series("yaw_error_deg"), k);
          r.pitch_err = at(series("pitch_error_deg"), k);
          r.position_mm = at(series("position_error_mm"), k);
          r.horizontal_err = at(series("horizontal_error_deg"), k);
        }
        rs.push_back(r);
      }
      if (const auto it = vd.latency.find("heads"); it != vd.latency.end()) {
        const ab::LatencySummary l = ab::summarize_latency(it->second);
        latency[variant].first += 1000.0 * l.mean_s * double(l.count);
        latency[variant].second += int(l.count);
      }
    }
  }
  for (const std::string& v : variants)
    methods.push_back(Method{forest_name + " " + v, forest_name, v, latency[v].first, latency[v].second});
  return out;
}

void replace_section(const fs::path& doc, const std::string& content, const std::string& marker = "experiments") {
  const std::string begin = "<!-- " + marker + ":begin -->", end = "<!-- " + marker + ":end -->";
  std::string text;
  if (fs::exists(doc)) {
    std::ifstream in(doc);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto b = text.find(begin), e = text.find(end);
  const std::string block = begin + "\n" + content + end;
  if (b != std::string::npos && e != std::string::npos && e > b)
    text = text.substr(0, b) + block + text.substr(e + end.size());
  else
    text += "\n## Experiments\n\n" + block + "\n";
  std::ofstream out(doc);
  out << text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Paper A head-pose experiments: tabulates the Fig. 5 / Fig. 8 distance sweep of a `perspecta ab` "
               "run (--from-ab) and the Biwi frames seen by a virtual robot camera (--biwi-from-ab)"};
  std::string docs = "docs";
  std::vector<double> main_distances = {1.0, 1.6};
  app.add_option("--main-distances", main_distances, "with --from-ab: distances with detailed Fig. 5 / Fig. 8 tables and plots");
  app.add_option("--docs", docs, "docs folder: head_pose.md and images/ are written there");
  std::string biwi_ab;
  app.add_option("--biwi-from-ab", biwi_ab,
                 "tabulate a `perspecta ab configs/experiments/biwi_robot_camera.yaml` folder (the Biwi frames from a "
                 "virtual robot camera; writes the experiments section of head_pose.md)");
  std::string from_ab, ab_forest = "release";
  app.add_option("--forest-name", ab_forest,
                 "with --from-ab: the forest of that run (release: fig8_distance_release.yaml, own: "
                 "fig8_distance_own.yaml); names the rows, the plots and the section of head_pose.md")
      ->check(CLI::IsMember({"release", "own"}));
  app.add_option("--from-ab", from_ab,
                 "tabulate a `perspecta ab configs/experiments/fig8_distance_release.yaml` folder instead of running "
                 "the estimators (writes the ab-experiments section of head_pose.md and head_pose_ab_*.png)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!from_ab.empty()) {
      std::vector<Method> methods;
      auto by_distance = records_from_ab(from_ab, ab_forest, methods);
      std::vector<Method*> ptrs;
      for (Method& m : methods) ptrs.push_back(&m);
      std::ostringstream md;
      md << "Generated by `perspecta-head-pose-experiments --from-ab DIR" << (ab_forest == "own" ? " --forest-name own" : "")
         << "` from `perspecta ab configs/experiments/fig8_distance_" << ab_forest << ".yaml --out DIR` ("
         << (ab_forest == "own" ? "models/heads.forest" : "release trees") << "; the config's seed 1). "
            "ms / frame: the heads node's mean latency in the ab run on the shared machine (not a speed figure).\n\n";
      const std::string scene_text =
          "Scenes `configs/experiments/scenes/fig8_focal_points_<d>m.yaml` (synthetic world, Kinect-like noise, "
          "skeleton head joint 2 cm per coordinate)";
      for (auto& [d, recs] : by_distance)
        if (std::find(main_distances.begin(), main_distances.end(), d) != main_distances.end())
          md << report_scene(ptrs, recs, d, scene_text, fs::path(docs) / "images", "head_pose_ab_") << "\n";
      md << distance_summary(ptrs, by_distance, fs::path(docs) / "images", "head_pose_ab_") << "\n";
      md << "Plots of this run (an ab run records the errors, not the estimated angles: no Fig. 5 scatter):\n\n";
      for (const auto& [d, _] : by_distance)
        if (std::find(main_distances.begin(), main_distances.end(), d) != main_distances.end())
          md << "![Fig. 8 horizontal error, " << ab_forest << ", " << fmt(d) << " m](images/head_pose_ab_fig8_"
             << ab_forest << "_" << fmt(d) << "m.png)\n![detections, " << ab_forest << ", " << fmt(d)
             << " m](images/head_pose_ab_fig5_detection_" << ab_forest << "_" << fmt(d) << "m.png)\n";
      md << "![detections against distance, " << ab_forest << "](images/head_pose_ab_distance_detection_" << ab_forest
         << ".png)\n![yaw error against distance, " << ab_forest << "](images/head_pose_ab_distance_yaw_" << ab_forest
         << ".png)\n\n";
      replace_section(fs::path(docs) / "head_pose.md", md.str(),
                      ab_forest == "own" ? "ab-experiments-own" : "ab-experiments");
      std::cout << md.str();
      return 0;
    }
    if (biwi_ab.empty())
      throw InvalidInput("give --from-ab DIR (a fig8_distance_*.yaml run) or --biwi-from-ab DIR (a "
                         "biwi_robot_camera.yaml run)");
    std::ostringstream md;
    md << "Generated by `perspecta-head-pose-experiments --biwi-from-ab DIR --docs docs` from `perspecta ab "
          "configs/experiments/biwi_robot_camera.yaml --out DIR`. `release` = the DAGM 2011 trees, `own` = "
          "models/heads.forest.\n\n"
       << biwi_from_ab(biwi_ab) << "\n";
    replace_section(fs::path(docs) / "head_pose.md", md.str());
    std::cout << md.str();
  } catch (const Error& e) {
    std::cerr << "perspecta-head-pose-experiments: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
