// Runs the trackers over the synthetic demonstrations and writes docs/tracking.md and
// docs/images/tracking_*.png (acceptance 1 of the tracking issue).
//
//   tracking_experiment --docs docs [--seed 1] [--demos 5]
//
// Every tracker and the pose estimator run as their nodes (through the test harness,
// with the parameters of configs/experiments/tracking_demos.yaml's variants), each started
// from the demonstrator's selection on the first frame of every demonstration.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perspecta/ab/descriptive.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/eval/tracking_metrics.hpp"
#include "perspecta/pose/rgbd_object_pose.hpp"
#include "perspecta/pose/rgbd_object_pose_node.hpp"
#include "perspecta/sensors/synthetic_demo_source.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/tracking/template_tracker_node.hpp"
#ifdef TRACKING_EXPERIMENT_OPENCV
#include "perspecta/tracking/opencv_tracker.hpp"
#endif
#include "plot.hpp"

using namespace perspecta;
namespace fs = std::filesystem;
using tracking_experiment::Panel;
using tracking_experiment::Series;

namespace {

void write_png(const fs::path& file, const cv::Mat& img) {
  if (!cv::imwrite(file.string(), img, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw InvalidInput("cannot write " + file.string());
}

struct TrackerSpec {
  std::string name, label;
  cv::Scalar colour;
  std::function<std::unique_ptr<Node>()> make;
  std::map<std::string, ParamValue> params;
};

struct FrameRecord {
  double centre = NAN, point = NAN, pos_mm = NAN, ori_deg = NAN;
  bool valid = false;
  Rect box;
};

struct Series6 {   // estimated and true pose per frame of one demonstration
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p, rpy, p_true, rpy_true;
};

// Mean, median and maximum of the finite values: core/ab's describe (one implementation of
// the statistics; the median interpolates between the middle two of an even count).
double mean_of(const std::vector<double>& v) { return ab::describe(v).mean; }
double median_of(const std::vector<double>& v) { return ab::describe(v).median; }
double max_of(const std::vector<double>& v) { return ab::describe(v).max; }
std::string num(double v, int prec = 1) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << v;
  return s.str();
}

cv::Mat to_mat(const ColorImage& img) {
  return cv::Mat(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.data.data())).clone();
}

// Ticks of the ab run's recording (frames of its demonstrations).
long ab_frames(const std::string& dir) {
  const ab::RunMetrics rm = ab::load_run_directories({{"weighted", (fs::path(dir) / "variants" / "weighted").string()}});
  std::size_t n = 0;
  for (const auto& [metric, series] : rm.variant("weighted").metrics) n = std::max(n, series.size());
  return long(n);
}

// The table of a `perspecta ab configs/experiments/tracking_demos.yaml --out DIR` run,
// through core/ab: per variant the per-frame metrics of its `evaluate` node.
// Frames of the tracking test's ab run (tests/integration/test_experiments.cpp).
constexpr std::int64_t kTestFrames = 372;

std::string ab_section(const fs::path& dir) {
  static const char* kVariants[] = {"weighted", "unweighted", "csrt", "kcf", "pose_on_truth",
                                    "pose_on_truth_surface_axis", "theta=1.5", "theta=3.0", "theta=4.0"};
  std::vector<std::pair<std::string, std::string>> dirs;
  for (const char* v : kVariants)
    if (fs::is_directory(dir / "variants" / v)) dirs.emplace_back(v, (dir / "variants" / v).string());
  if (dirs.empty()) throw InvalidInput("--ab " + dir.string() + ": no variants/<name> run folders of tracking_demos.yaml");
  const ab::RunMetrics rm = ab::load_run_directories(dirs);
  const auto values = [&](const std::string& variant, const std::string& metric,
                          std::int64_t frames = std::numeric_limits<std::int64_t>::max()) {
    std::vector<double> v;
    const auto& m = rm.variant(variant).metrics;
    if (const auto it = m.find("evaluate." + metric); it != m.end())
      for (const auto& [frame, x] : it->second)
        if (frame < frames) v.push_back(x);
    return v;
  };
  std::ostringstream md;
  md << "| variant | frames | centre error mean / median / max [px] | frames within 10 px | marker point error "
        "[px] | position error mean / median [mm] | orientation error mean / median [deg] |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& [v, _] : dirs) {
    const ab::Descriptive c = ab::describe(values(v, "centre_error_px")), l = ab::describe(values(v, "lost")),
                          p = ab::describe(values(v, "point_error_px")), pos = ab::describe(values(v, "position_error_mm")),
                          ori = ab::describe(values(v, "orientation_error_deg"));
    md << "| `" << v << "` | " << c.n << " | " << num(c.mean, 2) << " / " << num(c.median, 2) << " / " << num(c.max, 1)
       << " | " << num(100.0 * (1.0 - l.mean), 1) << "% | " << num(p.mean, 2) << " | " << num(pos.mean, 2) << " / "
       << num(pos.median, 2) << " | " << num(ori.mean, 2) << " / " << num(ori.median, 2) << " |\n";
  }
  const auto mean = [&](const std::string& v, const std::string& metric) {
    return rm.has_variant(v) ? ab::describe(values(v, metric)).mean : NAN;
  };
  const double w = mean("weighted", "centre_error_px"), u = mean("unweighted", "centre_error_px"),
               cs = mean("csrt", "centre_error_px");
  md << "\nIn this draw the weighted tracker's mean centre error is " << num(w, 2) << " px";
  if (std::isfinite(cs))
    md << (cs < w ? "; CSRT's is lower (" : "; CSRT's is higher (") << num(cs, 2) << " px), its pose position error "
       << (mean("csrt", "position_error_mm") > mean("weighted", "position_error_mm") ? "higher (" : "lower (")
       << num(mean("csrt", "position_error_mm"), 2) << " against " << num(mean("weighted", "position_error_mm"), 2)
       << " mm: it carries the click point with its box instead of following the marker)";
  if (std::isfinite(u))
    md << "; the unweighted tracker drifts by " << num(u, 1) << " px on average (lost on "
       << num(100.0 * mean("unweighted", "lost"), 1) << "% of the frames)";
  // Every column on which KCF is worse than the weighted tracker (issue 15: worse is said).
  if (rm.has_variant("kcf")) {
    std::vector<std::string> worse;
    const auto cmp = [&](const std::string& metric, const std::string& what, const std::string& unit, int prec) {
      const double k = mean("kcf", metric), wt = mean("weighted", metric);
      if (k > wt) worse.push_back(what + " " + num(k, prec) + unit + " against " + num(wt, prec) + unit);
    };
    cmp("centre_error_px", "mean centre error", " px", 2);
    cmp("lost", "share of frames lost", "", 3);
    cmp("position_error_mm", "position error", " mm", 2);
    cmp("orientation_error_deg", "orientation error", "°", 2);
    if (!worse.empty()) {
      md << "; **KCF is worse than the weighted tracker** on ";
      for (std::size_t i = 0; i < worse.size(); ++i)
        md << (i ? (i + 1 == worse.size() ? " and " : ", ") : "") << worse[i];
    }
  }
  md << ".\n\nThe test (`Experiments.TrackingOnTheDemonstrations`) keeps within a minute of CPU by running the first "
     << kTestFrames << " frames of the same recording (`--frames " << kTestFrames
     << "`; the trackers are causal, so these frames are the same as in the full run) and asserts their figures:\n\n"
        "| variant (first " << kTestFrames << " frames) | centre error mean / max [px] | frames lost | position error "
        "mean [mm] | orientation error mean [deg] |\n|---|---|---|---|---|\n";
  for (const char* v : {"weighted", "unweighted", "csrt", "pose_on_truth", "pose_on_truth_surface_axis"}) {
    if (!rm.has_variant(v)) continue;
    const ab::Descriptive c = ab::describe(values(v, "centre_error_px", kTestFrames));
    double lost = 0;
    for (double x : values(v, "lost", kTestFrames)) lost += x;
    md << "| `" << v << "` | " << num(c.mean, 3) << " / " << num(c.max, 3) << " | " << num(lost, 0) << " | "
       << num(ab::describe(values(v, "position_error_mm", kTestFrames)).mean, 3) << " | "
       << num(ab::describe(values(v, "orientation_error_deg", kTestFrames)).mean, 3) << " |\n";
  }
  // Worst centre error per demonstration: eval.tracking's `demonstration` metric (the true
  // track's sequence number) groups each variant's frames.
  md << "\nWorst centre error per demonstration [px] (the same run; frames grouped by `eval.tracking`'s "
        "`demonstration` metric, the maximum of each group through core/ab's describe):\n\n";
  std::vector<int> demos;
  {
    const auto& m = rm.variant(dirs.front().first).metrics;
    const auto it = m.find("evaluate.demonstration");
    if (it == m.end())
      throw InvalidInput("--ab " + dir.string() + ": variants/" + dirs.front().first +
                         " has no evaluate.demonstration metric (an eval.tracking from before it emitted the "
                         "demonstration index: run perspecta ab configs/experiments/tracking_demos.yaml again)");
    for (const auto& [frame, d] : it->second)
      if (std::find(demos.begin(), demos.end(), int(d)) == demos.end()) demos.push_back(int(d));
    std::sort(demos.begin(), demos.end());
  }
  md << "| variant |";
  for (int d : demos) md << " demo " << d + 1 << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < demos.size(); ++i) md << "---|";
  md << "\n";
  std::map<std::string, std::map<int, double>> worst;   // variant -> demonstration -> max centre error
  for (const char* v : {"weighted", "unweighted", "csrt", "kcf"}) {
    if (!rm.has_variant(v)) continue;
    const auto& m = rm.variant(v).metrics;
    const auto demo_of = m.find("evaluate.demonstration");
    const auto centre = m.find("evaluate.centre_error_px");
    if (demo_of == m.end() || centre == m.end())
      throw InvalidInput("--ab " + dir.string() + ": variants/" + v + " lacks evaluate.demonstration or evaluate.centre_error_px");
    std::map<int, std::vector<double>> by_demo;
    for (const auto& [frame, x] : centre->second)
      if (const auto d = demo_of->second.find(frame); d != demo_of->second.end()) by_demo[int(d->second)].push_back(x);
    md << "| `" << v << "` |";
    for (int d : demos) {
      worst[v][d] = ab::describe(by_demo[d]).max;
      md << " " << num(worst[v][d], 1) << " |";
    }
    md << "\n";
  }
  // Where CSRT's worst error is below the weighted tracker's, say so (issue 15: worse is said).
  if (worst.count("csrt") && worst.count("weighted")) {
    std::vector<std::string> lower;
    for (int d : demos)
      if (worst["csrt"][d] < worst["weighted"][d])
        lower.push_back(std::to_string(d + 1) + " (" + num(worst["weighted"][d], 1) + " px against CSRT's " +
                        num(worst["csrt"][d], 1) + ")");
    if (!lower.empty()) {
      md << "\nThe weighted tracker's worst centre error is **above CSRT's** on demonstration" << (lower.size() > 1 ? "s " : " ");
      for (std::size_t i = 0; i < lower.size(); ++i) md << (i ? (i + 1 == lower.size() ? " and " : ", ") : "") << lower[i];
      md << "; it never exceeds " << num(ab::describe([&] {
                                               std::vector<double> x;
                                               for (const auto& [d, e] : worst["weighted"]) x.push_back(e);
                                               return x;
                                             }()).max, 1)
         << " px.\n";
    }
  }
  md << "\nOver all frames: the θ sweep (search region 1.5, 3, 4 template sizes) gives the very same track as θ = 2: on every "
        "frame the best match of the larger regions lies inside the smallest one.";
  const double ps = mean("pose_on_truth_surface_axis", "orientation_error_deg"), pi = mean("pose_on_truth", "orientation_error_deg");
  if (std::isfinite(ps) && std::isfinite(pi) && ps > pi)
    md << " The pose method alone with the surface axis is again worse in orientation (" << num(ps, 2) << "° against "
       << num(pi, 2) << "°).";
  md << "\n";
  return md.str();
}

// The pose method alone (pose_on_truth, pose_on_truth_surface_axis) of the ab run: position
// and orientation errors, through core/ab.
struct PoseOnTruth {
  ab::Descriptive pos_image, ori_image, pos_surface, ori_surface;
};
PoseOnTruth pose_on_truth_from_ab(const fs::path& dir) {
  for (const char* v : {"pose_on_truth", "pose_on_truth_surface_axis"})
    if (!fs::is_directory(dir / "variants" / v))
      throw InvalidInput("--ab " + dir.string() + ": no variants/" + v + " (a run of configs/experiments/tracking_demos.yaml)");
  const ab::RunMetrics rm =
      ab::load_run_directories({{"pose_on_truth", (dir / "variants" / "pose_on_truth").string()},
                                {"pose_on_truth_surface_axis", (dir / "variants" / "pose_on_truth_surface_axis").string()}});
  const auto d = [&](const std::string& v, const std::string& metric) {
    std::vector<double> x;
    const auto& m = rm.variant(v).metrics;
    if (const auto it = m.find("evaluate." + metric); it != m.end())
      for (const auto& [f, y] : it->second) x.push_back(y);
    return ab::describe(x);
  };
  return {d("pose_on_truth", "position_error_mm"), d("pose_on_truth", "orientation_error_deg"),
          d("pose_on_truth_surface_axis", "position_error_mm"), d("pose_on_truth_surface_axis", "orientation_error_deg")};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tracking experiment: trackers on the synthetic demonstrations -> docs/tracking.md and plots"};
  std::string docs = "docs";
  std::uint64_t seed = 1;
  int demos = 5;
  app.add_option("--docs", docs, "docs folder to write tracking.md and images/tracking_*.png into");
  app.add_option("--seed", seed, "scene and demonstration seed");
  app.add_option("--demos", demos, "number of demonstrations")->check(CLI::Range(1, 20));
  std::string ab_dir;
  app.add_option("--ab", ab_dir,
                 "a `perspecta ab configs/experiments/tracking_demos.yaml --out DIR` folder: its table goes into the "
                 "docs (the figures the tests assert)");
  bool tables_only = false;
  app.add_flag("--tables-only", tables_only,
               "with --ab: print the run folder's tables (the Result section) to stdout and stop, without the tool's "
               "own loop, plots or docs (what tools/tracking_experiment/test_tracking_table.cpp asserts)");
  CLI11_PARSE(app, argc, argv);
  if (tables_only && ab_dir.empty()) {
    std::cerr << "tracking_experiment: --tables-only needs --ab DIR (the run folder whose tables to print)\n";
    return 2;
  }
  const fs::path docs_dir(docs), images = fs::path(docs) / "images";
  std::string ab_table;
  try {
    if (!ab_dir.empty()) ab_table = ab_section(ab_dir);
  } catch (const Error& e) {
    std::cerr << "tracking_experiment: " << e.what() << "\n";
    return 2;
  }
  if (tables_only) {
    std::cout << ab_table;
    return 0;
  }
  fs::create_directories(images);

  std::vector<TrackerSpec> specs = {
      {"weighted", "tracker.weighted_template", {40, 160, 40},
       [] { return std::make_unique<tracking::WeightedTemplateTrackerNode>(); }, {}},
      {"unweighted", "tracker.template", {40, 40, 220},
       [] { return std::make_unique<tracking::UnweightedTemplateTrackerNode>(); }, {}},
  };
#ifdef TRACKING_EXPERIMENT_OPENCV
  specs.push_back({"csrt", "tracker.opencv (CSRT)", {200, 120, 30},
                   [] { return std::make_unique<tracking::OpenCvTrackerNode>(); }, {{"algorithm", std::string("csrt")}}});
  specs.push_back({"kcf", "tracker.opencv (KCF)", {180, 60, 180},
                   [] { return std::make_unique<tracking::OpenCvTrackerNode>(); }, {{"algorithm", std::string("kcf")}}});
#endif
  const std::size_t T = specs.size();

  // The source and one harness per tracker and per tracker's pose node.
  perspecta::testing::Harness source(std::make_unique<sensors::SyntheticDemoSource>(), "camera");
  source.param("demonstrations", demos).param("cloud_stride", 16).seed(seed);
  source.open();
  std::vector<std::unique_ptr<perspecta::testing::Harness>> trackers, poses;
  for (const auto& s : specs) {
    trackers.push_back(std::make_unique<perspecta::testing::Harness>(s.make(), s.name));
    for (const auto& [k, v] : s.params) trackers.back()->param(k, v);
    trackers.back()->open();
    poses.push_back(std::make_unique<perspecta::testing::Harness>(std::make_unique<pose::RgbdObjectPoseNode>(), "pose"));
    poses.back()->open();
  }
  pose::RgbdObjectPoseEstimator truth_image, truth_surface([] {
    pose::RgbdPoseOptions o;
    o.axis = pose::PoseAxis::surface;
    return o;
  }());

  // records[t][demo][frame]
  std::vector<std::vector<std::vector<FrameRecord>>> records(T, std::vector<std::vector<FrameRecord>>(std::size_t(demos)));
  std::vector<double> truth_pos_image, truth_ori_image, truth_pos_surface, truth_ori_surface;
  Series6 pose_series;   // weighted tracker, demonstration 0
  // Example figure material (demonstration 0).
  cv::Mat example_frame;
  std::vector<Rect> example_boxes(T);
  Rect example_truth;
  std::vector<cv::Mat> strip_templates, strip_masks;
  std::vector<int> strip_frames;
  int template_w = 0, template_h = 0;

  std::cerr << "tracking_experiment: " << demos << " demonstrations, " << T << " trackers\n";
  while (source.tick()) {
    auto frame = source.output<RgbdFrame>("frame");
    auto truth = source.output<ObjectTrack>("truth_track");
    auto truth_pose = source.output<ObjectPose>("truth_pose");
    auto selection = source.output_message("selection");
    const int demo = frame->sequence;
    const std::size_t k = records[0][std::size_t(demo)].size();
    for (std::size_t t = 0; t < T; ++t) {
      trackers[t]->push("frame", frame);
      if (selection) trackers[t]->push("init", selection);
      trackers[t]->tick();
      auto track = trackers[t]->output<ObjectTrack>("track");
      poses[t]->push("frame", frame).push("track", track);
      poses[t]->tick();
      auto pose = poses[t]->output<ObjectPose>("pose");
      const auto e = eval::tracking_errors(*track, *truth, pose.get(), truth_pose.get(), 10.0);
      FrameRecord r;
      r.centre = e.centre_error_px;
      r.point = e.point_error_px;
      r.pos_mm = e.position_error_mm;
      r.ori_deg = e.orientation_error_deg;
      r.valid = track->valid;
      r.box = track->box;
      records[t][std::size_t(demo)].push_back(r);
      if (t == 0 && demo == 0) {
        pose_series.t.push_back(frame->stamp);
        pose_series.p.push_back(pose->valid ? Eigen::Vector3d(pose->T_K_O.translation()) : Eigen::Vector3d::Constant(NAN));
        pose_series.rpy.push_back(pose->valid ? pose->rpy : Eigen::Vector3d::Constant(NAN));
        pose_series.p_true.push_back(truth_pose->T_K_O.translation());
        pose_series.rpy_true.push_back(truth_pose->rpy);
        // Templates and weights along the demonstration (paper Fig. 4b, c).
        if (k % 30 == 15) {
          auto* node = dynamic_cast<tracking::TemplateTrackerNode*>(&trackers[t]->node());
          const auto* tr = node ? node->tracker() : nullptr;
          if (tr) {
            const auto& T0 = tr->template_image();
            template_w = T0.width();
            template_h = T0.height();
            cv::Mat tm(T0.height(), T0.width(), CV_8UC1), wm(T0.height(), T0.width(), CV_8UC1);
            for (int y = 0; y < T0.height(); ++y)
              for (int x = 0; x < T0.width(); ++x) {
                tm.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(T0.at(x, y) + 128.0f);
                wm.at<std::uint8_t>(y, x) = tr->weights()[std::size_t(y) * T0.width() + x] ? 255 : 0;
              }
            strip_templates.push_back(tm);
            strip_masks.push_back(wm);
            strip_frames.push_back(int(k));
          }
        }
      }
    }
    // The pose estimate from the true track: Eq. 6-8 on their own.
    if (truth->valid) {
      for (int mode = 0; mode < 2; ++mode) {
        auto& est = mode == 0 ? truth_image : truth_surface;
        const auto r = est.estimate(frame->depth, frame->intrinsics, truth->box, truth->point);
        if (!r.valid) continue;
        (mode == 0 ? truth_pos_image : truth_pos_surface)
            .push_back(1000 * (r.T_K_O.translation() - truth_pose->T_K_O.translation()).norm());
        (mode == 0 ? truth_ori_image : truth_ori_surface)
            .push_back(eval::rotation_error_deg(r.T_K_O.linear(), truth_pose->T_K_O.linear()));
      }
    }
    if (demo == 0 && k == 125) {
      example_frame = to_mat(frame->rgb);
      for (std::size_t t = 0; t < T; ++t) example_boxes[t] = records[t][0].back().box;
      example_truth = truth->box;
    }
    if (k == 0) std::cerr << "  demonstration " << demo << "\n";
  }

  // ---- figures ----
  std::vector<Panel> panels;
  for (int d = 0; d < demos; ++d) {
    Panel p;
    p.title = "Demonstration " + std::to_string(d + 1) + ": box centre error per frame";
    p.xlabel = "frame (30 fps)";
    p.ylabel = "centre error [px]";
    p.xmin = 0;
    p.xmax = double(records[0][std::size_t(d)].size());
    p.ymin = 0;
    p.ymax = 60;
    p.hlines = {10};
    for (std::size_t t = 0; t < T; ++t) {
      Series s;
      s.label = specs[t].label;
      s.colour = specs[t].colour;
      for (std::size_t i = 0; i < records[t][std::size_t(d)].size(); ++i) {
        s.x.push_back(double(i));
        s.y.push_back(records[t][std::size_t(d)][i].centre);
      }
      p.series.push_back(s);
    }
    panels.push_back(p);
  }
  write_png(images / "tracking_centre_error.png", tracking_experiment::stack_panels(panels, 1100, 300));

  {   // Pose of demonstration 0 (paper Fig. 5): position and roll-pitch-yaw, estimated vs true.
    Panel pos, ori;
    pos.title = "Demonstration 1: object position in the camera frame K (weighted tracker + pose.rgbd_object)";
    pos.xlabel = "time [s]";
    pos.ylabel = "position [m]";
    ori.title = "Demonstration 1: object orientation (roll, pitch, yaw of T_K_O)";
    ori.xlabel = "time [s]";
    ori.ylabel = "angle [deg]";
    const cv::Scalar axis_colour[3] = {{40, 40, 220}, {40, 160, 40}, {220, 90, 30}};
    const char* pnames[3] = {"x", "y", "z"};
    const char* anames[3] = {"roll", "pitch", "yaw"};
    double pmin = 1e9, pmax = -1e9, amin = 1e9, amax = -1e9;
    for (int a = 0; a < 3; ++a) {
      Series e, t, ea, ta;
      e.label = std::string(pnames[a]) + " estimated";
      t.label = std::string(pnames[a]) + " true";
      ea.label = std::string(anames[a]) + " estimated";
      ta.label = std::string(anames[a]) + " true";
      e.colour = ea.colour = axis_colour[a];
      t.colour = ta.colour = axis_colour[a] * 0.5;
      t.thickness = ta.thickness = 1;
      t.dashed = ta.dashed = true;
      for (std::size_t i = 0; i < pose_series.t.size(); ++i) {
        e.x.push_back(pose_series.t[i]);
        t.x.push_back(pose_series.t[i]);
        e.y.push_back(pose_series.p[i][a]);
        t.y.push_back(pose_series.p_true[i][a]);
        ea.x.push_back(pose_series.t[i]);
        ta.x.push_back(pose_series.t[i]);
        ea.y.push_back(rad2deg(pose_series.rpy[i][a]));
        ta.y.push_back(rad2deg(pose_series.rpy_true[i][a]));
        pmin = std::min(pmin, pose_series.p_true[i][a]);
        pmax = std::max(pmax, pose_series.p_true[i][a]);
        amin = std::min(amin, rad2deg(pose_series.rpy_true[i][a]));
        amax = std::max(amax, rad2deg(pose_series.rpy_true[i][a]));
      }
      pos.series.push_back(e);
      pos.series.push_back(t);
      ori.series.push_back(ea);
      ori.series.push_back(ta);
    }
    pos.xmin = ori.xmin = 0;
    pos.xmax = ori.xmax = pose_series.t.back();
    pos.ymin = std::floor(pmin * 10 - 1) / 10;
    pos.ymax = std::ceil(pmax * 10 + 1) / 10 + 0.2;
    ori.ymin = std::floor(amin / 10 - 1) * 10;
    ori.ymax = std::ceil(amax / 10 + 1) * 10 + 40;
    write_png(images / "tracking_pose.png", tracking_experiment::stack_panels({pos, ori}, 1100, 380));
  }

  if (!example_frame.empty()) {   // A late frame of demonstration 1 with every tracker's box, and T^k, W^k.
    cv::Mat f = example_frame.clone();
    auto draw = [&](const Rect& b, const cv::Scalar& c, int th) {
      cv::rectangle(f, cv::Rect2d(b.x, b.y, b.width, b.height), c, th, cv::LINE_AA);
    };
    draw(example_truth, {255, 255, 255}, 3);
    draw(example_truth, {0, 0, 0}, 1);
    for (std::size_t t = 0; t < T; ++t) draw(example_boxes[t], specs[t].colour, 2);
    f = f(cv::Rect(0, 0, f.cols, 300)).clone();   // the table's far half, where the object moves
    const int strip_h = template_h > 0 ? 2 * (template_h + 8) + 40 : 0;
    cv::Mat fig(f.rows + 40 + 22 * int(T + 1) + strip_h, f.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    f.copyTo(fig(cv::Rect(0, 0, f.cols, f.rows)));
    const auto font = cv::FONT_HERSHEY_SIMPLEX;
    int y = f.rows + 24;
    cv::putText(fig, "Demonstration 1, frame 125 (upper 300 rows): boxes of every tracker", {8, y}, font, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
    y += 22;
    cv::rectangle(fig, cv::Rect(10, y - 12, 26, 12), {0, 0, 0}, 2);
    cv::putText(fig, "ground truth (front face)", {44, y}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    for (std::size_t t = 0; t < T; ++t) {
      y += 22;
      cv::rectangle(fig, cv::Rect(10, y - 12, 26, 12), specs[t].colour, 2);
      cv::putText(fig, specs[t].label, {44, y}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    }
    if (!strip_templates.empty()) {
      y += 30;
      cv::putText(fig, "tracker.weighted_template: templates T^k and weights W^k at frames",
                  {8, y}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
      int x = 8;
      y += 8;
      for (std::size_t i = 0; i < strip_templates.size() && x + template_w < fig.cols; ++i) {
        cv::Mat tc, wc;
        cv::cvtColor(strip_templates[i], tc, cv::COLOR_GRAY2BGR);
        cv::cvtColor(strip_masks[i], wc, cv::COLOR_GRAY2BGR);
        tc.copyTo(fig(cv::Rect(x, y, template_w, template_h)));
        wc.copyTo(fig(cv::Rect(x, y + template_h + 4, template_w, template_h)));
        cv::putText(fig, std::to_string(strip_frames[i]), {x, y + 2 * template_h + 22}, font, 0.45, {0, 0, 0}, 1,
                    cv::LINE_AA);
        x += template_w + 6;
      }
    }
    write_png(images / "tracking_example.png", fig);
  }

  // Where a baseline is better, say so beside the table (weighted = specs[0]).
  std::string comparison;
  {
    const auto stat = [&](std::size_t t, auto pick, bool take_max) {
      std::vector<double> v;
      for (const auto& d : records[t])
        for (const auto& r : d) v.push_back(pick(r));
      return take_max ? max_of(v) : mean_of(v);
    };
    const auto centre = [](const FrameRecord& r) { return r.centre; };
    const auto pos = [](const FrameRecord& r) { return r.pos_mm; };
    const auto ori = [](const FrameRecord& r) { return r.ori_deg; };
    std::ostringstream c;
    for (std::size_t t = 1; t < T; ++t) {
      if (specs[t].name == "unweighted") continue;
      std::vector<std::string> better;
      if (stat(t, centre, false) < stat(0, centre, false))
        better.push_back("mean centre error " + num(stat(t, centre, false)) + " px against " + num(stat(0, centre, false)));
      if (stat(t, centre, true) < stat(0, centre, true))
        better.push_back("max centre error " + num(stat(t, centre, true)) + " px against " + num(stat(0, centre, true)));
      if (stat(t, pos, false) < stat(0, pos, false))
        better.push_back("position error " + num(stat(t, pos, false)) + " mm against " + num(stat(0, pos, false)));
      if (stat(t, ori, false) < stat(0, ori, false))
        better.push_back("orientation error " + num(stat(t, ori, false)) + "° against " + num(stat(0, ori, false)));
      if (better.empty()) continue;
      c << "**`" << specs[t].label << "` is better than the weighted tracker** on ";
      for (std::size_t i = 0; i < better.size(); ++i) c << (i ? (i + 1 == better.size() ? " and " : ", ") : "") << better[i];
      c << ". ";
    }
    comparison = c.str();
    if (comparison.empty()) comparison = "Neither is better than the weighted tracker on any column of the table.";
  }

  // ---- docs/tracking.md ----
  std::ofstream md(docs_dir / "tracking.md");
  if (!md) throw InvalidInput("cannot write " + (docs_dir / "tracking.md").string());
  md << "# Tracking a manipulated object from RGB-D (paper B §III–IV)\n\n"
     << "Generated by `tools/tracking_experiment` (`build/bin/tracking_experiment --docs docs --seed " << seed
     << " --demos " << demos << (ab_dir.empty() ? "" : " --ab <folder of perspecta ab configs/experiments/tracking_demos.yaml>")
     << "`); do not edit by hand.\n\n"
     << "The task of paper B §VI: a demonstrator moves an object with a dark circular marker in front of a "
        "Kinect, 5 times; the robot tracks it (§III) and estimates its 6-D pose (§IV). Here the demonstrations "
        "are synthetic (`sensor.synthetic_demo`): a textured 12x8x4 cm box standing on a cluttered table "
        "(wood, magazines, printed sheets, coasters, 16 textured boxes, posters on the wall), picked, carried "
        "along an arc that comes 12 cm closer to the camera while the box turns (roll up to 30°, yaw ±25°, tilt "
        "up to 20°) and put down 40 cm away; each demonstration has its own duration (5.3–6.8 s), rests, time "
        "warp, a few cm of spatial variation and hand tremor; 640x480 at 30 fps with Kinect-like depth noise "
        "(axial σ(z) = 1.2 mm + 1.9 mm/m² (z − 0.4)², 1/8 px disparity quantisation, shadows, dropouts) and "
        "colour noise. Each tracker starts from the demonstrator's selection on the first frame (the true box "
        "enlarged by 15% per side, so that it holds background as in the paper's Fig. 1b, and a click within "
        "±1 px of the marker).\n\n";
  if (!ab_table.empty())
    md << "## Result (through `perspecta ab`)\n\n"
          "`perspecta ab configs/experiments/tracking_demos.yaml` runs the trackers and `pose.rgbd_object` as nodes of "
          "one graph, on one recording of the source replayed into every variant (table from its run folder, through "
          "core/ab; " << ab_frames(ab_dir) << " frames of 5 demonstrations; centre error: distance between the tracked "
          "and the true box centre; lost: centre error above 10 px or the tracker reports failure; position and "
          "orientation errors of `pose.rgbd_object` run on each variant's track, against the true T_K_O). "
          "`pose_on_truth*` run the pose method alone on the true track (their centre and point columns are the "
          "weighted tracker's). Every cell of the first table and of the worst error per demonstration is "
          "asserted by `TrackingTable.FullRunThroughPerspectaAb` (tools/tracking_experiment/test_tracking_table.cpp; all "
       << ab_frames(ab_dir) << " frames, every variant), the second table by `Experiments.TrackingOnTheDemonstrations` "
          "(tests/integration/test_experiments.cpp; its first " << kTestFrames << " frames). Deterministic: two runs gave identical tables (spread 0).\n\n"
       << ab_table << "\n";
  const std::string plot_text =
      "![Per-frame box centre error of every tracker on each demonstration; the dashed line is the 10 px "
      "threshold](images/tracking_centre_error.png)\n\n"
      "The depth-weighted dynamic template keeps the object on every demonstration; the same tracker without "
      "weights drifts as the paper describes (§III): the loose selection holds table and clutter, each new "
      "template inherits the background of the last match, and once the object is lifted over the cluttered "
      "table the background pixels pull the match off the object. CSRT and KCF do not replace their model "
      "wholesale each frame. ";
  if (!ab_table.empty()) {
    // The tables are the graph's (above); the tool's loop only draws (another draw of the
    // source: the tool seeds it directly, the runtime from the run's seed and the node's name).
    md << "### Plots from the tool's own loop (not a graph)\n\n"
          "`tracking_experiment` also runs the four trackers itself (the same nodes through the test harness, seed "
       << seed
       << ") for the plots below, which need the trackers' boxes, templates and weights. It is another draw of the "
          "source than the graph's (the tool seeds the source directly, the runtime from the run's seed and the "
          "node's name): how far the unweighted template drifts depends on when the background takes it over, so "
          "the size of its drift differs between draws, the drift itself does not. The trackers' speed is a "
          "benchmark's (bench/tracking, docs/benchmarks/tracking.md, \"On the demonstrations of docs/tracking.md\": "
          "these frames with their 106x60 px selection).\n\n"
       << plot_text << "\n\n";
  } else {
    md << "## Result\n\n"
       << "Over all " << demos << " demonstrations (centre error: distance between the tracked and the true box "
          "centre; lost: centre error above 10 px or the tracker reports failure; position and orientation "
          "errors of `pose.rgbd_object` run on each tracker's output, against the true T_K_O; the tool's own "
          "loop, not asserted: the asserted tables are those of `--ab`):\n\n"
       << "| tracker | frames | mean centre error [px] | max centre error [px] | frames within 10 px | "
          "marker point error [px] | position error mean / median [mm] | orientation error mean / median [deg] "
          "|\n|---|---|---|---|---|---|---|---|\n";
    for (std::size_t t = 0; t < T; ++t) {
      std::vector<double> c, p, pos, ori;
      int within = 0, n = 0;
      for (const auto& d : records[t])
        for (const auto& r : d) {
          c.push_back(r.centre);
          p.push_back(r.point);
          pos.push_back(r.pos_mm);
          ori.push_back(r.ori_deg);
          ++n;
          within += (r.centre <= 10.0 && r.valid);
        }
      md << "| `" << specs[t].label << "` | " << n << " | " << num(mean_of(c)) << " | " << num(max_of(c)) << " | "
         << num(100.0 * within / n, 1) << "% | " << num(mean_of(p)) << " | " << num(mean_of(pos)) << " / "
         << num(median_of(pos)) << " | " << num(mean_of(ori)) << " / " << num(median_of(ori)) << " |\n";
    }
    md << "\nWorst centre error per demonstration [px]:\n\n| tracker |";
    for (int d = 0; d < demos; ++d) md << " demo " << d + 1 << " |";
    md << "\n|---|";
    for (int d = 0; d < demos; ++d) md << "---|";
    md << "\n";
    for (std::size_t t = 0; t < T; ++t) {
      md << "| `" << specs[t].label << "` |";
      for (int d = 0; d < demos; ++d) {
        std::vector<double> c;
        for (const auto& r : records[t][std::size_t(d)]) c.push_back(r.centre);
        md << " " << num(max_of(c)) << " |";
      }
      md << "\n";
    }
    md << "\n" << plot_text << comparison << "\n\n";
  }
  md << "![A late frame of demonstration 1 with every tracker's box; below, the weighted tracker's templates and "
        "depth weight masks along the demonstration (paper Fig. 4b, c)](images/tracking_example.png)\n\n";
  {
    // From the graph when its run folder is given, else from the tool's loop.
    PoseOnTruth pt;
    if (!ab_dir.empty()) {
      pt = pose_on_truth_from_ab(ab_dir);
    } else {
      pt = {ab::describe(truth_pos_image), ab::describe(truth_ori_image), ab::describe(truth_pos_surface),
            ab::describe(truth_ori_surface)};
    }
    md << "## Pose (Eq. 6–8)\n\n"
       << "`pose.rgbd_object` on the true track (the pose method alone, all frames of all demonstrations; "
       << (ab_dir.empty() ? std::string("the tool's loop")
                          : std::string("the graph's `pose_on_truth` and `pose_on_truth_surface_axis` variants, asserted "
                                        "in part by `Experiments.TrackingOnTheDemonstrations`"))
       << "):\n\n"
       << "| principal axis | position error mean / median [mm] | orientation error mean / median [deg] |\n"
          "|---|---|---|\n"
       << "| image (paper, Eq. 8; default) | " << num(pt.pos_image.mean, 2) << " / " << num(pt.pos_image.median, 2)
       << " | " << num(pt.ori_image.mean, 2) << " / " << num(pt.ori_image.median, 2) << " |\n"
       << "| surface (`axis: surface`) | " << num(pt.pos_surface.mean, 2) << " / " << num(pt.pos_surface.median, 2)
       << " | " << num(pt.ori_surface.mean, 2) << " / " << num(pt.ori_surface.median, 2) << " |\n\n"
       << (pt.ori_surface.mean > pt.ori_image.mean || pt.ori_surface.median > pt.ori_image.median
               ? "The surface axis, meant to correct the foreshortened image axis, is **not better**: its orientation "
                 "error is " + num(pt.ori_surface.mean, 2) + "° / " + num(pt.ori_surface.median, 2) +
                     "° (mean / median) against the image axis's " + num(pt.ori_image.mean, 2) + "° / " +
                     num(pt.ori_image.median, 2) + "°.\n\n"
               : std::string());
  }
  md
     << "![Position and roll-pitch-yaw of the object in demonstration 1, estimated from the weighted tracker's "
        "track (solid) and true (dashed), as in the paper's Fig. 5](images/tracking_pose.png)\n\n";
  md << "## How it is implemented\n\n"
     << "- `tracker.weighted_template` and `tracker.template` are one class "
        "(`perspecta::tracking::DynamicTemplateTracker`, `plugins/trackers/weighted_template`) with a "
        "`use_depth_weights` switch. Per frame: the region R is θ (default 2) times the template, centred on the "
        "last position; the (weighted) NCC of Eq. 4 (Eq. 1 when W = 1) is computed for every placement; the best "
        "match (Eq. 2) becomes the new template T^k; the dark marker is followed near its predicted position "
        "(centroid of the dark blob) and z is the median depth there; W^k is renewed from D^k over the new "
        "template: W = 1 where z − Δ ≤ D ≤ z + ∇ (Eq. 5; Δ = ∇ = 5 cm by default).\n"
     << "- NCC: the project's own weighted NCC (`perspecta::tracking::WeightedNcc`), not `cv::matchTemplate`. "
        "OpenCV 4.6's masked `TM_CCOEFF_NORMED` computes the same weighted Pearson correlation (the unit test "
        "`WeightedNcc.EqualsBruteForceAndMaskedOpenCvWithWeights` checks agreement to 1e-4) but returns NaN "
        "wherever the template or a window is flat (and 1.0 for a flat unmasked template), allocates its "
        "output on every call and cannot skip zero-weight pixels. Ours sums the numerator only over the "
        "weighted pixels (runs of W), 32 placements at a time in registers (AVX2+FMA when the CPU has it, SSE "
        "otherwise), takes the window sums from row prefix sums in double precision (exact for integer grey "
        "levels), defines r = 0 for flat windows, and allocates nothing after `initialise` "
        "(`DynamicTemplateTracker.UpdateDoesNotAllocate` and the benchmark count allocations with a "
        "replaced global `operator new`).\n"
     << "- Eq. 4 as printed multiplies two separately normalised sums whose numerators are zero by "
        "construction; it is implemented as the weighted Pearson correlation it intends (the weighted form of "
        "Eq. 1).\n"
     << "- Deviations from the paper, each a parameter: the peak is refined to sub-pixel precision by a "
        "parabola and the template resampled there (`subpixel`, default on: integer dynamic templates drift by "
        "a ±0.5 px random walk per frame); a best match below `min_score` (0.5) reports the object lost and "
        "keeps the previous template; a renewed mask with fewer than `min_mask_fraction` (10%) ones keeps the "
        "previous mask; without depth (empty or all-invalid image) W = 1.\n"
     << "- `pose.rgbd_object` (`plugins/pose/rgbd_object`): Eq. 6 at the tracked marker; Eq. 7 and Eq. 8 "
        "averaged over ζ ∈ {2, 5, 8, 14, 20} on Gaussian-filtered depth (σ = 2 px). Deviations: the weight mask "
        "is the connected part of the depth band holding the marker, within the box plus 25%; the Gaussian is "
        "normalised over the mask's pixels (no pull from holes or from the background across the border); a ζ "
        "whose end points leave the mask is skipped; Eq. 8 steps along (cos α, sin α) rather than (1, tan α); "
        "o_x is made orthogonal to o_z before o_y = o_z × o_x. Under foreshortening the mask's image axis is not "
        "the projection of the object's axis: `axis: surface` measures it on the back-projected surface "
        "instead (table above). o_z points from the surface to the camera, o_x to increasing u; T_K_O is in "
        "the camera body frame K (x forward, y left, z up) with roll, pitch, yaw of Eq. 10.\n"
     << "- `tracker.opencv`: OpenCV contrib's CSRT or KCF (`algorithm`), colour only; the click point is "
        "carried with the box.\n"
     << "- Ground truth for learners: `perspecta::sensors::underlying_trajectory()` "
        "(`plugins/sensors/synthetic_demo/include/perspecta/sensors/demo_trajectory.hpp`, parameter-free: the "
        "variation-free task, 181 samples at 30 fps, T_K_O per sample; columns x y z roll pitch yaw as "
        "`TrajectoryLearner` builds them from `ObjectPose`), and per frame the source's `truth_pose` output.\n\n"
     << "## Reproduce\n\n"
     << "```\ncmake --build build --target tracking_experiment perspecta\n"
        "perspecta ab configs/experiments/tracking_demos.yaml --out runs/tracking   # the Result and Pose tables\n"
        "build/bin/tracking_experiment --docs docs --ab runs/tracking               # this page (and its own loop)\n"
        "```\n\n"
     << "Template size in these demonstrations: " << template_w << "x" << template_h
     << " px (the selection); the trackers' speed: docs/benchmarks/tracking.md.\n\n"
     << "Limitations: the synthetic object is a rigid box without a hand (a real hand holding the object lies in "
        "the same depth band and enters the weights); the camera is static; the pose truth is exact while the "
        "paper had none.\n";
  md.close();
  std::cerr << "wrote " << (docs_dir / "tracking.md").string() << " and " << images.string() << "/tracking_*.png\n";
  return 0;
}
