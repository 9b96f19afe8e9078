// perspecta-head-pose-experiments: paper A §VI-A (Fig. 5), §VI-C (Fig. 8) in simulation and
// the real Biwi frames seen from a virtual robot camera; writes the tables into
// docs/head_pose.md (between the experiments markers) and plots into docs/images/.
//
//   perspecta-head-pose-experiments --docs docs            # from the source tree
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "perspecta/ab/run_directory.hpp"
#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/eval/head_pose_eval.hpp"
#include "perspecta/head_pose/biwi.hpp"
#include "perspecta/head_pose/depth_splatting.hpp"
#include "perspecta/head_pose/forest_node.hpp"
#include "perspecta/head_pose/normalise_node.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"
#include "perspecta/testing/harness.hpp"
#include "plot.hpp"
#include "fig8_statistics.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;
using perspecta::testing::Harness;
namespace fs = std::filesystem;

namespace {

const char* kFocal[5] = {"far_left", "left", "centre", "right", "far_right"};

// One estimator under test: a forest node, alone or inside head_pose.normalise.
struct Method {
  std::string name, forest_name, variant;   // variant: original, normalised, normalised_skeleton
  std::unique_ptr<Harness> h;
  double total_ms = 0;
  int calls = 0;

  std::shared_ptr<const HeadPoses> run(std::shared_ptr<const RgbdFrame> f, std::shared_ptr<const HeadPositions> s) {
    h->push("frame", f);
    if (s) h->push("skeleton", s);
    const auto t0 = std::chrono::steady_clock::now();
    h->tick();
    total_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++calls;
    return h->output<HeadPoses>("heads");
  }
};

std::unique_ptr<Node> forest_node() { return std::make_unique<ForestHeadPoseNode>(); }
std::unique_ptr<Node> normalise_node() { return std::make_unique<NormaliseNode>(); }

Method make_method(const std::string& forest_name, const std::string& forest, const std::string& variant,
                   double original_max_distance_m) {
  Method m;
  m.forest_name = forest_name;
  m.variant = variant;
  m.name = forest_name + " " + variant;
  if (variant == "original") {
    m.h = std::make_unique<Harness>(forest_node(), m.name);
    m.h->param("forest", forest).param("max_distance_m", original_max_distance_m);
  } else {
    m.h = std::make_unique<Harness>(normalise_node(), m.name);
    m.h->param("inner_params", ParamValue(ParamTable{{"forest", forest}}))
        .param("mode", variant == "normalised_skeleton" ? "skeleton" : "robot_frame")
        .provide("head_pose.forest", forest_node);
  }
  m.h->open();
  return m;
}

std::string fmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n ? s / n : NAN;
}
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += (x - m) * (x - m), ++n;
  return n > 1 ? std::sqrt(s / (n - 1)) : NAN;
}

std::string pfmt(double p) {
  if (!std::isfinite(p)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.2g", p);
  return b;
}

double wrap180(double deg) {
  while (deg > 180) deg -= 360;
  while (deg <= -180) deg += 360;
  return deg;
}

// The head's horizontal angle as seen from the robot: 0 = facing the robot, positive = the
// person turned to their left (Eq. 10 yaw of H in R minus 180 degrees).
double facing_angle_deg(const Eigen::Matrix3d& R_R_H) { return wrap180(rad2deg(ypr_from_rotation(R_R_H)[0]) - 180.0); }

// The Fig. 5 / Fig. 8 scene with the subjects (and their focal points, gaze targets and the
// table) moved so that the subjects stand `distance` m in front of the robot root.
// The skeleton's head is replaced by a noisy one: a Kinect v1 skeleton's head joint is off
// by 2-5 cm (skeleton_noise_m per coordinate; 0.02 m gives a mean 3-D offset of 3.2 cm).
synthetic::Scene shifted_scene(const fs::path& file, double distance, double skeleton_noise_m) {
  synthetic::SceneLoadOptions o;
  o.makehuman_dir = data_path("makehuman");
  synthetic::Scene scene = synthetic::load_scene(file, o);
  scene.truth.skeleton_noise_m = skeleton_noise_m;
  if (scene.people.empty()) throw InvalidInput(file.string() + ": the experiment needs people in the scene");
  const double dx = distance - scene.people[0].pose.position.x();
  for (auto& p : scene.people) {
    p.pose.position.x() += dx;
    if (p.pose.gaze_target) p.pose.gaze_target->x() += dx;
    for (auto& k : p.pose.motion.keyframes) {
      if (k.position) k.position->x() += dx;
      if (k.gaze_target) k.gaze_target->x() += dx;
    }
  }
  for (auto& o : scene.objects) o.pose.position.x() += dx;
  if (scene.table) scene.table->centre.x() += dx;
  return scene;
}

void scene_experiment(const fs::path& scene_file, double distance, double skeleton_noise_m,
                      const std::vector<Method*>& methods, std::uint64_t seed,
                      std::map<std::string, std::vector<Record>>& records) {
  const synthetic::World world(shifted_scene(scene_file, distance, skeleton_noise_m));
  for (std::int64_t k = 0; k < world.scene().frames; ++k) {
    synthetic::RenderedFrame r = world.render(k, true, seed, false);
    auto frame = std::make_shared<RgbdFrame>();
    frame->index = k;
    frame->depth = std::move(r.buffers.depth);
    frame->intrinsics = r.intrinsics;
    frame->T_R_K = r.T_R_K;
    auto truth = std::make_shared<SceneTruth>(synthetic::to_scene_truth(world.truth(k, seed)));
    auto skeleton = std::make_shared<HeadPositions>(truth->skeleton);
    if (truth->heads.heads.empty()) continue;
    const HeadPose& th = truth->heads.heads[0];
    const int subject = int(frame->index / 10), focal = int(frame->index % 10) / 2;
    // The focal point this subject looks at (a truth-only object).
    const std::string label = "focal_" + std::string(kFocal[focal]) + "_s" + std::to_string(subject + 1);
    Eigen::Vector3d focal_R = Eigen::Vector3d::Constant(NAN);
    for (const Object& o : truth->objects.objects)
      if (o.label == label) focal_R = o.position_R;
    for (Method* m : methods) {
      auto est = m->run(frame, skeleton);
      const auto err = eval::compare_head_poses(*est, truth->heads, 0.25);
      Record r;
      r.subject = subject;
      r.focal = focal;
      r.true_yaw = facing_angle_deg(truth->T_R_K.linear() * th.T_K_H.linear());
      if (!err.empty() && err[0].detected()) {
        const HeadPose& eh = est->heads[std::size_t(err[0].estimate_index)];
        r.detected = true;
        r.est_yaw = facing_angle_deg(est->T_R_K.linear() * eh.T_K_H.linear());
        r.yaw_err = err[0].yaw_deg;
        r.pitch_err = err[0].pitch_deg;
        r.position_mm = err[0].position_mm;
        if (focal_R.allFinite()) {
          // Eq. 13-14: azimuth of the focal point in the estimated head frame; the subject looks at
          // it, so the true azimuth is 0 and |azimuth| is the horizontal error.
          const Eigen::Isometry3d T_R_H = est->T_R_K * eh.T_K_H;
          const Eigen::Vector3d o_H = T_R_H.inverse() * focal_R;
          r.horizontal_err = std::abs(rad2deg(std::atan2(o_H.y(), o_H.x())));
        }
      }
      records[m->name].push_back(r);
    }
    std::fprintf(stderr, "\r[experiments] %.1f m: frame %lld", distance, static_cast<long long>(k + 1));
  }
  std::fprintf(stderr, "\n");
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

  // ---- Fig. 5 plots: estimated vs true horizontal angle, and detection per angle ----
  const plot::Colour orig{60, 60, 220}, norm{60, 170, 60}, skel{200, 120, 40};
  std::set<std::string> forests;
  for (Method* m : methods) forests.insert(m->forest_name);
  for (const std::string& fname : forests) {
    std::vector<plot::Series> scatter;
    std::vector<plot::Series> det_bars;
    for (Method* m : methods) {
      if (m->forest_name != fname) continue;
      const plot::Colour c = m->variant == "original" ? orig : m->variant == "normalised" ? norm : skel;
      plot::Series s{m->variant, c, {}, {}, {}, false, true};
      double det[5] = {0, 0, 0, 0, 0}, cnt[5] = {0, 0, 0, 0, 0};
      for (const Record& r : records[m->name]) {
        cnt[r.focal] += 1;
        det[r.focal] += r.detected;
        if (r.detected && std::isfinite(r.est_yaw)) {
          // Side by side, not on top of each other: a small horizontal offset per variant.
          const double shift = m->variant == "original" ? -1.2 : m->variant == "normalised" ? 0.0 : 1.2;
          s.x.push_back(r.true_yaw + shift);
          s.y.push_back(r.est_yaw);
        }
      }
      scatter.push_back(s);
      plot::Series b{m->variant, c, {}, {}, {}};
      for (int f = 0; f < 5; ++f) b.y.push_back(cnt[f] > 0 ? 100.0 * det[f] / cnt[f] : NAN);
      det_bars.push_back(b);
    }
    plot::Axes a;
    a.title = "Fig. 5: estimated vs true horizontal head angle (" + fname + " forest, " + fmt(distance) + " m)";
    a.x_label = "true horizontal angle (deg, + = subject turned to their left)";
    a.y_label = "estimated angle (deg)";
    a.x_min = -50, a.x_max = 50, a.y_min = -60, a.y_max = 60, a.x_step = 10, a.y_step = 10;
    a.identity_line = true;
    bool any_point = false;   // an ab run records errors, not the estimated angles: no scatter then
    for (const plot::Series& sc : scatter) any_point = any_point || !sc.x.empty();
    if (any_point) plot::line_plot(images / (prefix + "fig5_" + fname + tag + ".png"), a, scatter);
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
      const Fig8Test t = fig8_test(records[o->name], records[other->name]);
      md << "| " << fname << " | original vs " << other->variant << " | " << t.frames << " | " << t.units << " | "
         << t.subjects << " | " << fmt(t.ci.estimate) << " [" << fmt(t.ci.ci_low) << ", " << fmt(t.ci.ci_high)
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

// Acceptance 4: the real Biwi frames moved into the paper's robot camera.
std::string biwi_experiment(const std::vector<std::pair<std::string, std::string>>& forests) {
  const fs::path dir = data_path("fanelli-forest") / "biwi-frames";
  if (!fs::exists(dir)) return "The Biwi frames (" + dir.string() + ") are missing: experiment skipped.\n";
  std::ostringstream md;
  md << "### Real data: the Biwi frames seen by a virtual robot camera\n\n"
     << "Each Biwi frame's cloud is moved into a camera 57.5 cm higher than Biwi's, pitched 26° down, with the "
        "head 1.5, 2.0 or 2.5 m ahead horizontally, and splatted into a 640x480 depth image (fx = fy = 575.816). "
        "Original: the forest on that image (depth cut raised to 3.5 m); normalised: head_pose.normalise "
        "(robot_frame, head_tops anchors) around the same forest. Errors against the Biwi ground truth moved "
        "into the same camera.\n\n"
     << "| forest | frame | distance (m) | original: centre error (mm) / angle error (°) | normalised: centre error (mm)"
        " / angle error (°) |\n|---|---|---|---|---|\n";
  const Intrinsics Kb = read_biwi_calibration(dir / "depth.cal");
  for (const auto& [fname, fpath] : forests) {
    Method o = make_method(fname, fpath, "original", 3.5);
    Method n = make_method(fname, fpath, "normalised", 3.5);
    for (const char* name : {"00100", "00200", "00300"}) {
      const DepthImage depth = read_biwi_depth(dir / ("frame_" + std::string(name) + "_depth.bin"));
      const HeadPose tb = head_pose_from_release(read_biwi_pose(dir / ("frame_" + std::string(name) + "_pose.bin")));
      for (double distance : {1.5, 2.0, 2.5}) {
        Eigen::Isometry3d T_Kb_R = Eigen::Isometry3d::Identity();
        T_Kb_R.translation() = Eigen::Vector3d(tb.centre_K.x() - distance, tb.centre_K.y(), 0);
        const Eigen::Isometry3d T_R_Kr = camera_mount(0.575, deg2rad(26.0));
        const Eigen::Isometry3d T_Kr_Kb = (T_Kb_R * T_R_Kr).inverse();
        auto f = std::make_shared<RgbdFrame>();
        f->intrinsics = Intrinsics{575.816, 575.816, 320, 240, 640, 480};
        f->T_R_K = T_R_Kr;
        f->depth = reproject_depth(depth, Kb, T_Kr_Kb, f->intrinsics);
        HeadPoses truth;
        truth.T_R_K = T_R_Kr;
        HeadPose t = tb;
        t.centre_K = T_Kr_Kb * tb.centre_K;
        t.T_K_H = T_Kr_Kb * tb.T_K_H;
        truth.heads.push_back(t);
        md << "| " << fname << " | " << name << " | " << fmt(distance);
        for (Method* m : {&o, &n}) {
          auto est = m->run(f, nullptr);
          const auto e = eval::compare_head_poses(*est, truth, 0.25);
          md << " | " << (e[0].detected() ? fmt(e[0].position_mm, 0) + " / " + fmt(e[0].angle_deg) : "not detected");
        }
        md << " |\n";
      }
    }
  }
  return md.str();
}

// Records of a `perspecta ab configs/experiments/fig8_distance_release.yaml` run: per variant
// (original, normalised, normalised_skeleton) and evaluator eval_<d> (d = 1m0 for 1.0 m) the
// per-frame detection, yaw / pitch / centre and Fig. 8 horizontal errors; the scene's frame k
// is subject k / 10 looking at focal point (k % 10) / 2. Latency of heads_<d> into the methods.
std::map<double, std::map<std::string, std::vector<Record>>> records_from_ab(const fs::path& dir,
                                                                              const std::string& forest_name,
                                                                              std::vector<Method>& methods) {
  std::vector<std::pair<std::string, std::string>> dirs;
  for (const char* v : {"original", "normalised", "normalised_skeleton"})
    if (fs::is_directory(dir / "variants" / v)) dirs.emplace_back(v, (dir / "variants" / v).string());
  if (dirs.empty())
    throw InvalidInput("--from-ab " + dir.string() +
                       ": no variants/original, variants/normalised or variants/normalised_skeleton run folder");
  const ab::RunMetrics rm = ab::load_run_directories(dirs);
  std::map<double, std::string> tags;   // distance -> evaluator suffix
  for (const std::string& name : rm.metric_names()) {
    if (name.rfind("eval_", 0) != 0) continue;
    const std::string t = name.substr(5, name.find('.') - 5);   // "1m0"
    std::string number = t;
    const auto m = number.find('m');
    if (m == std::string::npos || m == 0) continue;
    number[m] = '.';
    tags[std::stod(number)] = t;
  }
  if (tags.empty()) throw InvalidInput("--from-ab " + dir.string() + ": no eval_<distance>.* metrics in the runs");
  std::map<double, std::map<std::string, std::vector<Record>>> out;
  for (const auto& [variant, _] : dirs) {
    methods.push_back(Method{forest_name + " " + variant, forest_name, variant, nullptr, 0, 0});
    const ab::VariantData& vd = rm.variant(variant);
    double ms = 0;
    int calls = 0;
    for (const auto& [d, t] : tags) {
      const auto series = [&](const std::string& metric) -> const ab::FrameSeries& {
        static const ab::FrameSeries none;
        const auto it = vd.metrics.find("eval_" + t + "." + metric);
        return it == vd.metrics.end() ? none : it->second;
      };
      const auto at = [](const ab::FrameSeries& s, std::int64_t k) {
        const auto it = s.find(k);
        return it == s.end() ? NAN : it->second;
      };
      const ab::FrameSeries& det = series("detection");
      std::vector<Record>& rs = out[d][methods.back().name];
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
      if (const auto it = vd.latency.find("heads_" + t); it != vd.latency.end()) {
        const ab::LatencySummary l = ab::summarize_latency(it->second);
        ms += 1000.0 * l.mean_s * double(l.count), calls += int(l.count);
      }
    }
    methods.back().total_ms = ms, methods.back().calls = calls;
  }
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
  CLI::App app{"Paper A head-pose experiments (Fig. 5, Fig. 8, Biwi frames from a robot camera)"};
  std::string docs = "docs", scene = std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/fig8_focal_points.yaml";
  std::string own = std::string(PERSPECTA_SOURCE_DIR) + "/models/heads.forest";
  std::uint64_t seed = 1;
  double skeleton_noise = 0.02;
  std::vector<double> distances = {1.0, 1.3, 1.6, 2.0, 2.4};
  std::vector<double> main_distances = {1.0, 1.6};
  app.add_option("--distances", distances, "subject distances from the robot root (m)");
  app.add_option("--main-distances", main_distances, "distances with detailed Fig. 5 / Fig. 8 tables and plots");
  app.add_option("--docs", docs, "docs folder: head_pose.md and images/ are written there");
  app.add_option("--scene", scene, "scene file of the Fig. 5 / Fig. 8 experiment");
  app.add_option("--forest", own, "the project's forest");
  app.add_option("--seed", seed, "noise seed of the synthetic world");
  app.add_option("--skeleton-noise", skeleton_noise,
                 "std (m) per coordinate of the skeleton head joint (Kinect v1: 2-5 cm off; 0.02 = 3.2 cm mean)");
  std::vector<std::string> variants{"original", "normalised", "normalised_skeleton"};
  std::string forest_set = "both";
  bool biwi = true;
  app.add_option("--variants", variants, "methods (original, normalised, normalised_skeleton)")->delimiter(',');
  app.add_option("--forests", forest_set, "forests to run")->check(CLI::IsMember({"both", "release", "own"}));
  app.add_flag("!--no-biwi", biwi, "skip the Biwi-from-a-robot-camera experiment");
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
    std::vector<std::pair<std::string, std::string>> forests;
    const fs::path release = data_path("fanelli-forest") / "trees";
    if (fs::exists(release) && forest_set != "own") forests.emplace_back("release", release.string());
    if (forest_set != "release") forests.emplace_back("own", own);
    if (forests.empty()) throw InvalidInput("--forests release: no release trees at " + release.string());
    std::vector<Method> methods;
    for (const auto& [fname, fpath] : forests)
      for (const std::string& v : variants) {
        if (v != "original" && v != "normalised" && v != "normalised_skeleton")
          throw InvalidInput("--variants: '" + v + "', expected original, normalised or normalised_skeleton");
        methods.push_back(make_method(fname, fpath, v, 3.0));
      }
    std::vector<Method*> ptrs;
    for (Method& m : methods) ptrs.push_back(&m);
    std::ostringstream md;
    md << "Generated by `perspecta-head-pose-experiments` (tools/head_pose_experiments). Original = "
          "head_pose.forest on the camera's depth (depth cut raised from 1.3 m to 3.0 m so that the subjects are "
          "not cut); normalised = head_pose.normalise (robot_frame: head_tops anchors; normalised_skeleton: P* on the "
          "synthetic skeleton's head with " + fmt(100 * skeleton_noise, 0) + " cm Gaussian noise per coordinate, a Kinect v1 "
          "skeleton's 2-5 cm) around the same forest with its defaults. `release` = the DAGM 2011 trees, `own` = "
          "models/heads.forest.\n\n";
    std::map<double, std::map<std::string, std::vector<Record>>> by_distance;
    for (double d : distances) {
      for (Method& m : methods) m.total_ms = 0, m.calls = 0;
      scene_experiment(scene, d, skeleton_noise, ptrs, seed, by_distance[d]);
      if (std::find(main_distances.begin(), main_distances.end(), d) != main_distances.end())
        md << report_scene(ptrs, by_distance[d], d,
                           "Scene `configs/scenes/fig8_focal_points.yaml` (synthetic world, Kinect-like noise, seed " +
                               std::to_string(seed) + ") moved",
                           fs::path(docs) / "images", "head_pose_") << "\n";
    }
    md << distance_summary(ptrs, by_distance, fs::path(docs) / "images", "head_pose_") << "\n";
    if (biwi) md << biwi_experiment(forests) << "\n";
    replace_section(fs::path(docs) / "head_pose.md", md.str());
    std::cout << md.str();
  } catch (const Error& e) {
    std::cerr << "perspecta-head-pose-experiments: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
