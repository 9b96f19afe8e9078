// Why the estimated heads cost P on generated scenes (issue 11): per head on DEVELOPMENT seeds
// of the scene generator (2001-2050; the evaluation seeds 1-50 of
// test_markerless_generated_scenes.cpp are never looked at here), the head's true pose
// relative to the camera, how well it was estimated, and which entries of P it made wrong.
// The objects are the true ones in both runs compared (`perspecta ab` on the same frames):
//   true_objects  the estimated heads (head_pose.normalise, models/heads.forest);
//   truth         the true heads: what the tracer and the judge alone get wrong.
// An entry is "lost to the head" when it is right with the true head and wrong with the
// estimated one (missed heads: every entry of the head counts as wrong).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "../../../core/cli_runner.hpp"
#include "generated_runs.hpp"
#include "perspecta/eval/matching.hpp"
#include "perspecta/geometry.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFirstSeed = 2001, kScenes = 50, kFrames = 2;
constexpr double kThetaDeg = 7.5;   // spatial.left_right's theta_deg in configs/perspective_taking.yaml

Eigen::Vector3d vec3(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }
Eigen::Matrix3d rot(const json& ypr_deg) {
  const Eigen::Vector3d a = vec3(ypr_deg) * (perspecta::kPi / 180);
  return perspecta::rotation_from_ypr(a[0], a[1], a[2]);
}

// One true head in one frame.
struct HeadRow {
  int seed = 0, frame = 0, id = 0;
  double rel_yaw_deg = 0;    // true gaze against the direction to the camera, horizontally (0 = facing it)
  // True yaw from facing the robot along R's -x: the yaw the head has in head_pose.normalise's
  // virtual view (P's axes are R's, Eq. 1), which the forest was trained on up to +-65 deg
  // (models/README.md, --view-yaw 65).
  double view_yaw_deg = 0;
  double pitch_deg = 0;      // true pitch in R (Eq. 10, down > 0)
  double distance_m = 0;     // horizontal, camera to nose tip
  bool found = false;
  double yaw_err_deg = 0, pitch_err_deg = 0, angle_err_deg = 0, nose_err_m = 0;   // estimated - true
  int entries = 0;
  int wrong_p_est = 0, wrong_s_est = 0, wrong_l_est = 0;   // with the estimated head
  int wrong_p_true = 0;                                    // with the true head
  int lost_p = 0, lost_s = 0, lost_l = 0;                  // right with the true head, wrong with the estimate
  int lost_l_near = 0;   // of lost_l: true azimuth within 3 deg of the central band's edge (theta)
};

struct Entry {
  bool present = false, s = false, l = false;
};

// P entries of the true head `tid` (by true object id), judged against the truth.
std::map<int, Entry> judge(const json& P, int row, const json& truth, int tid) {
  std::map<int, Entry> out;
  const auto& vis = truth["visibility"];
  const auto& sides = truth["sides"];
  const auto tv = perspecta::eval::index_by_id(vis["head_ids"].get<std::vector<int>>());
  const auto ov = perspecta::eval::index_by_id(vis["object_ids"].get<std::vector<int>>());
  const auto ts = perspecta::eval::index_by_id(sides["head_ids"].get<std::vector<int>>());
  const auto os = perspecta::eval::index_by_id(sides["object_ids"].get<std::vector<int>>());
  const auto po = perspecta::eval::index_by_id(P["object_ids"].get<std::vector<int>>());
  for (const auto& [oid, k] : ov) {
    Entry e;
    if (row >= 0 && po.count(oid)) {
      const auto& p = P["P"][std::size_t(row)][std::size_t(po.at(oid))];
      e.present = true;
      e.s = p["visible"].get<bool>() == vis["traces"][std::size_t(tv.at(tid))][std::size_t(k)]["visible"].get<bool>();
      e.l = p["side"].get<std::string>() == sides["sides"][std::size_t(ts.at(tid))][std::size_t(os.at(oid))]["side"].get<std::string>();
    }
    out[oid] = e;
  }
  return out;
}

double true_azimuth_deg(const json& truth, int tid, int oid) {
  const auto& sides = truth["sides"];
  const auto ts = perspecta::eval::index_by_id(sides["head_ids"].get<std::vector<int>>());
  const auto os = perspecta::eval::index_by_id(sides["object_ids"].get<std::vector<int>>());
  const auto& e = sides["sides"][std::size_t(ts.at(tid))][std::size_t(os.at(oid))];
  return e.contains("azimuth_deg") ? e["azimuth_deg"].get<double>() : std::nan("");
}

std::vector<HeadRow> analyse_frame(int seed, int frame, const perspecta_test::FrameRecords& est,
                                   const perspecta_test::FrameRecords& tru) {
  const json& truth = est.truth;
  Eigen::Isometry3d T_R_K = Eigen::Isometry3d::Identity();
  T_R_K.linear() = rot(truth["T_R_K"]["ypr_deg"]);
  T_R_K.translation() = vec3(truth["T_R_K"]["t"]);
  const Eigen::Vector3d camera_R = T_R_K.translation();
  const auto& th = truth["heads"]["heads"];
  const auto& eh = est.heads["heads"];
  // The estimated heads P was built from (by id), paired with the true heads by nose tip as eval.perception does.
  const auto p_heads = est.perception["head_ids"].get<std::vector<int>>();
  std::vector<Eigen::Vector3d> en, tn;
  std::vector<const json*> ep;
  for (int id : p_heads)
    for (const auto& h : eh)
      if (h["id"].get<int>() == id) ep.push_back(&h), en.push_back(vec3(h["nose_K"]));
  for (const auto& h : th) tn.push_back(vec3(h["nose_K"]));
  const std::vector<int> hm = perspecta::eval::nearest_pairs(en, tn, 0.25);
  std::vector<HeadRow> rows;
  for (std::size_t t = 0; t < th.size(); ++t) {
    HeadRow r;
    r.seed = seed, r.frame = frame, r.id = th[t]["id"].get<int>();
    const Eigen::Matrix3d Rt = T_R_K.linear() * rot(th[t]["ypr_deg_K"]);
    const Eigen::Vector3d nose_R = T_R_K * tn[t];
    const Eigen::Vector3d g = Rt.col(0), to_cam = camera_R - nose_R;
    r.rel_yaw_deg = perspecta::rad2deg(
        perspecta::angle_difference(std::atan2(g.y(), g.x()), std::atan2(to_cam.y(), to_cam.x())));
    const Eigen::Vector3d ypr_t = perspecta::ypr_from_rotation(Rt);
    r.view_yaw_deg = perspecta::rad2deg(perspecta::angle_difference(ypr_t[0], perspecta::kPi));
    r.pitch_deg = perspecta::rad2deg(ypr_t[1]);
    r.distance_m = to_cam.head<2>().norm();
    int row = -1;
    for (std::size_t j = 0; j < hm.size(); ++j)
      if (hm[j] == int(t)) row = int(j);
    if (row >= 0) {
      r.found = true;
      const Eigen::Matrix3d Re = T_R_K.linear() * rot((*ep[std::size_t(row)])["ypr_deg_K"]);
      const Eigen::Vector3d ypr_e = perspecta::ypr_from_rotation(Re);
      r.yaw_err_deg = perspecta::rad2deg(perspecta::angle_difference(ypr_e[0], ypr_t[0]));
      r.pitch_err_deg = perspecta::rad2deg(ypr_e[1] - ypr_t[1]);
      r.angle_err_deg = perspecta::rad2deg(Eigen::AngleAxisd(Rt.transpose() * Re).angle());
      r.nose_err_m = (en[std::size_t(row)] - tn[t]).norm();
    }
    // The same true head in the truth variant: its row is its id's.
    const auto tp = perspecta::eval::index_by_id(tru.perception["head_ids"].get<std::vector<int>>());
    const auto with_est = judge(est.perception, row, truth, r.id);
    const auto with_true = judge(tru.perception, tp.count(r.id) ? tp.at(r.id) : -1, tru.truth, r.id);
    for (const auto& [oid, e] : with_est) {
      const Entry& u = with_true.at(oid);
      const bool pe = e.present && e.s && e.l, pu = u.present && u.s && u.l;
      ++r.entries;
      r.wrong_p_est += !pe, r.wrong_s_est += !(e.present && e.s), r.wrong_l_est += !(e.present && e.l);
      r.wrong_p_true += !pu;
      r.lost_p += pu && !pe;
      r.lost_s += u.present && u.s && !(e.present && e.s);
      const bool lost_l = u.present && u.l && !(e.present && e.l);
      r.lost_l += lost_l;
      if (lost_l) {
        const double az = std::abs(true_azimuth_deg(truth, r.id, oid));
        r.lost_l_near += std::isfinite(az) && std::abs(az - kThetaDeg) < 3.0;
      }
    }
    rows.push_back(r);
  }
  return rows;
}

// Sums over the heads of a class.
void print_band(const char* name, const std::vector<HeadRow>& rows, const std::function<bool(const HeadRow&)>& in) {
  int heads = 0, found = 0, entries = 0, lost_p = 0, lost_s = 0, lost_l = 0, near = 0, wrong_true = 0;
  double yaw = 0, pitch = 0, nose = 0;
  for (const auto& r : rows) {
    if (!in(r)) continue;
    ++heads, found += r.found, entries += r.entries, lost_p += r.lost_p, lost_s += r.lost_s, lost_l += r.lost_l;
    near += r.lost_l_near, wrong_true += r.wrong_p_true;
    if (r.found) yaw += std::abs(r.yaw_err_deg), pitch += std::abs(r.pitch_err_deg), nose += r.nose_err_m;
  }
  const double f = std::max(1, found);
  std::printf("| %s | %d | %d | %.1f | %.1f | %.0f | %d | %d | %d | %d | %d (%d within 3 deg of theta) |\n", name, heads,
              found, yaw / f, pitch / f, 1000 * nose / f, entries, wrong_true, lost_p, lost_s, lost_l, near);
}

struct Totals {
  int entries = 0, p_right = 0, lost_p = 0, gross = 0;
};
Totals totals(const std::vector<HeadRow>& rows) {
  Totals t;
  for (const auto& r : rows) {
    t.entries += r.entries, t.p_right += r.entries - r.wrong_p_est, t.lost_p += r.lost_p;
    t.gross += r.found && r.angle_err_deg >= 45;
  }
  return t;
}

void print_table(const std::vector<HeadRow>& rows) {
  const Totals t = totals(rows);
  std::printf("P with the estimated heads and the true objects: %d/%d = %.3f; P lost to the head %d; heads with an "
              "angle error >= 45 deg: %d\n",
              t.p_right, t.entries, double(t.p_right) / std::max(1, t.entries), t.lost_p, t.gross);
  std::printf("| heads | n | found | mean abs yaw error (deg) | mean abs pitch error (deg) | nose tip error (mm) | "
              "entries | P wrong with the true head | P lost to the head | S lost | L lost |\n");
  print_band("all", rows, [](const HeadRow&) { return true; });
  print_band("|yaw to camera| < 20", rows, [](const HeadRow& r) { return std::abs(r.rel_yaw_deg) < 20; });
  print_band("20-40", rows, [](const HeadRow& r) { return std::abs(r.rel_yaw_deg) >= 20 && std::abs(r.rel_yaw_deg) < 40; });
  print_band("40-65", rows, [](const HeadRow& r) { return std::abs(r.rel_yaw_deg) >= 40 && std::abs(r.rel_yaw_deg) < 65; });
  print_band(">= 65 (beyond the training views)", rows, [](const HeadRow& r) { return std::abs(r.rel_yaw_deg) >= 65; });
  print_band("|yaw from facing R's -x| < 40", rows, [](const HeadRow& r) { return std::abs(r.view_yaw_deg) < 40; });
  print_band("40-65", rows, [](const HeadRow& r) { return std::abs(r.view_yaw_deg) >= 40 && std::abs(r.view_yaw_deg) < 65; });
  print_band("65-80 (beyond the training views)", rows, [](const HeadRow& r) { return std::abs(r.view_yaw_deg) >= 65 && std::abs(r.view_yaw_deg) < 80; });
  print_band(">= 80", rows, [](const HeadRow& r) { return std::abs(r.view_yaw_deg) >= 80; });
  print_band("pitch < 20 (down)", rows, [](const HeadRow& r) { return r.pitch_deg < 20; });
  print_band("pitch 20-30", rows, [](const HeadRow& r) { return r.pitch_deg >= 20 && r.pitch_deg < 30; });
  print_band("pitch >= 30 (beyond the training views)", rows, [](const HeadRow& r) { return r.pitch_deg >= 30; });
  print_band("yaw error < 3", rows, [](const HeadRow& r) { return r.found && std::abs(r.yaw_err_deg) < 3; });
  print_band("yaw error 3-6", rows, [](const HeadRow& r) { return r.found && std::abs(r.yaw_err_deg) >= 3 && std::abs(r.yaw_err_deg) < 6; });
  print_band("yaw error 6-10", rows, [](const HeadRow& r) { return r.found && std::abs(r.yaw_err_deg) >= 6 && std::abs(r.yaw_err_deg) < 10; });
  print_band("yaw error >= 10", rows, [](const HeadRow& r) { return r.found && std::abs(r.yaw_err_deg) >= 10; });
  print_band("angle error >= 45 (gross)", rows, [](const HeadRow& r) { return r.found && r.angle_err_deg >= 45; });
  print_band("missed", rows, [](const HeadRow& r) { return !r.found; });
}

}  // namespace

TEST(HeadFailures, PerHeadOnDevelopmentSeeds) {
  const auto dir = perspecta_test::temp_dir("head-failures");
  // The candidate fix, on the same frames: P turned to the camera's line of sight (head_pose.normalise `axis`).
  const std::vector<perspecta_test::ParamVariant> extra = {
      {"true_objects_line_of_sight", "true_objects", "heads", "axis", "line_of_sight"}};
  std::vector<HeadRow> rows, rows_los;
  for (int seed = kFirstSeed; seed < kFirstSeed + kScenes; ++seed) {
    const auto g = perspecta_test::run_generated_scene(
        std::uint64_t(seed), kFrames, {"true_objects", "truth", "true_objects_line_of_sight"}, dir, extra);
    ASSERT_TRUE(g.ok) << "seed " << seed << ":\n" << g.log;
    const auto& est = g.variants.at("true_objects");
    const auto& tru = g.variants.at("truth");
    const auto& los = g.variants.at("true_objects_line_of_sight");
    for (const auto* v : {&est, &tru, &los})
      ASSERT_EQ(v->frames.size(), std::size_t(kFrames)) << "seed " << seed << ": records of the json sink";
    for (std::size_t f = 0; f < est.frames.size(); ++f) {
      for (const auto& r : analyse_frame(seed, int(f), est.frames[f], tru.frames[f])) rows.push_back(r);
      for (const auto& r : analyse_frame(seed, int(f), los.frames[f], tru.frames[f])) rows_los.push_back(r);
    }
  }
  fs::remove_all(dir);
  std::printf("seed frame id | rel_yaw view_yaw pitch dist | found yaw_err pitch_err angle_err nose_mm | entries "
              "wrong_P(est) wrong_P(true) lost_P lost_S lost_L | line_of_sight: yaw_err angle_err lost_P\n");
  ASSERT_EQ(rows.size(), rows_los.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const HeadRow& r = rows[i];
    std::printf("%d %d %d | %6.1f %6.1f %5.1f %4.2f | %d %6.1f %6.1f %5.1f %4.0f | %d %d %d %d %d %d | %6.1f %5.1f %d\n",
                r.seed, r.frame, r.id, r.rel_yaw_deg, r.view_yaw_deg, r.pitch_deg, r.distance_m, r.found,
                r.yaw_err_deg, r.pitch_err_deg, r.angle_err_deg, 1000 * r.nose_err_m, r.entries, r.wrong_p_est,
                r.wrong_p_true, r.lost_p, r.lost_s, r.lost_l, rows_los[i].yaw_err_deg, rows_los[i].angle_err_deg,
                rows_los[i].lost_p);
  }
  std::printf("\nhead_pose.normalise axis robot_x (the config's):\n");
  print_table(rows);
  std::printf("\naxis line_of_sight:\n");
  print_table(rows_los);
  // Measured (deterministic; session 6, the demo's tracer occlusion.surface_march,
  // models/heads.forest of session 4; 7.4 min wall on the loaded 2-core machine): robot_x P
  // 1038/1314 = 0.790, 259 entries lost to the head, 23 head-frames with an angle error >= 45 deg
  // (all turned 71-100 deg from R's -x); line_of_sight P 1153/1314 = 0.877, 141 lost, no gross
  // error. (Session 5, with occlusion.voxel_traversal: 938 and 251; 1049 and 137: the surface
  // march gets more entries right with the true head, so more can be lost to the estimate.)
  const Totals a = totals(rows), b = totals(rows_los);
  EXPECT_EQ(a.entries, 1314);
  EXPECT_GE(a.p_right, 1038);
  EXPECT_LE(a.lost_p, 259);
  EXPECT_GE(b.p_right, 1153);
  EXPECT_LE(b.lost_p, 141);
  EXPECT_LE(b.gross, 0);
}
