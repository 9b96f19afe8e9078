#include "perspecta/eval/head_pose_eval.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "perspecta/errors.hpp"

namespace perspecta::eval {

std::vector<HeadPoseError> compare_head_poses(const HeadPoses& est, const HeadPoses& truth, double radius_m) {
  std::vector<std::tuple<double, int, int>> pairs;   // distance, truth, estimate
  for (int t = 0; t < int(truth.heads.size()); ++t)
    for (int e = 0; e < int(est.heads.size()); ++e) {
      const Eigen::Vector3d ct = truth.T_R_K * truth.heads[t].centre_K, ce = est.T_R_K * est.heads[e].centre_K;
      const double d = (ct - ce).norm();
      if (d <= radius_m && std::isfinite(d)) pairs.emplace_back(d, t, e);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<HeadPoseError> out(truth.heads.size());
  for (int t = 0; t < int(out.size()); ++t) out[t].truth_index = t;
  std::vector<bool> used(est.heads.size(), false);
  for (const auto& [d, t, e] : pairs) {
    if (out[t].detected() || used[e]) continue;
    used[e] = true;
    HeadPoseError& r = out[t];
    r.estimate_index = e;
    const HeadPose &ht = truth.heads[t], &he = est.heads[e];
    r.position_mm = 1000.0 * d;
    r.nose_mm = 1000.0 * ((truth.T_R_K * ht.nose_K()) - (est.T_R_K * he.nose_K())).norm();
    const Eigen::Matrix3d Rt = truth.T_R_K.linear() * ht.T_K_H.linear();
    const Eigen::Matrix3d Re = est.T_R_K.linear() * he.T_K_H.linear();
    const Eigen::Vector3d at = ypr_from_rotation(Rt), ae = ypr_from_rotation(Re);
    r.yaw_signed_deg = rad2deg(angle_difference(ae[0], at[0]));
    r.yaw_deg = std::abs(r.yaw_signed_deg);
    r.pitch_deg = std::abs(rad2deg(angle_difference(ae[1], at[1])));
    r.roll_deg = std::abs(rad2deg(angle_difference(ae[2], at[2])));
    r.angle_deg = rad2deg(Eigen::AngleAxisd(Rt.transpose() * Re).angle());
  }
  return out;
}

double focal_horizontal_error_deg(const HeadPose& estimate, const Eigen::Isometry3d& est_T_R_K, const HeadPose& truth,
                                  const Eigen::Isometry3d& truth_T_R_K, const Objects& objects,
                                  const std::string& prefix) {
  // The focal point looked at: the labelled object nearest the true gaze direction (the x
  // axis of the true H_j in R, from the true nose tip).
  const Eigen::Isometry3d T_R_Ht = truth_T_R_K * truth.T_K_H;
  const Eigen::Vector3d gaze = T_R_Ht.linear().col(0);
  const Object* focal = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const Object& o : objects.objects) {
    if (o.label.rfind(prefix, 0) != 0) continue;
    const Eigen::Vector3d d = o.position_R - T_R_Ht.translation();
    if (d.norm() <= 0) continue;
    const double angle = std::acos(std::clamp(gaze.dot(d.normalized()), -1.0, 1.0));
    if (angle < best) best = angle, focal = &o;
  }
  if (!focal) return std::numeric_limits<double>::quiet_NaN();
  // Eq. 14: o^H = (T_R_H)^-1 o^R in the estimated head frame; Eq. 13: azimuth atan2(o_y, o_x).
  const Eigen::Vector3d o_H = (est_T_R_K * estimate.T_K_H).inverse() * focal->position_R;
  return std::abs(rad2deg(std::atan2(o_H.y(), o_H.x())));
}

Metrics head_pose_metrics(const std::vector<HeadPoseError>& errors, const HeadPoses& est, const HeadPoses& truth,
                          bool per_head) {
  Metrics m;
  m.index = truth.index;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int detected = 0;
  double pos = 0, nose = 0, yaw = 0, pitch = 0, roll = 0, yaw_s = 0, ang = 0;
  for (const HeadPoseError& e : errors) {
    if (!e.detected()) continue;
    ++detected;
    pos += e.position_mm, nose += e.nose_mm, yaw += e.yaw_deg, pitch += e.pitch_deg, roll += e.roll_deg;
    yaw_s += e.yaw_signed_deg, ang += e.angle_deg;
  }
  const auto mean = [&](double s) { return detected > 0 ? s / detected : nan; };
  m.set("detection", errors.empty() ? nan : double(detected) / double(errors.size()));
  m.set("false_positives", double(est.heads.size()) - detected);
  m.set("position_error_mm", mean(pos));
  m.set("nose_error_mm", mean(nose));
  m.set("yaw_error_deg", mean(yaw));
  m.set("pitch_error_deg", mean(pitch));
  m.set("roll_error_deg", mean(roll));
  m.set("yaw_signed_error_deg", mean(yaw_s));
  m.set("angle_error_deg", mean(ang));
  if (per_head)
    for (const HeadPoseError& e : errors) {
      const std::string p = "head" + std::to_string(truth.heads[std::size_t(e.truth_index)].id) + ".";
      m.set(p + "detected", e.detected() ? 1.0 : 0.0);
      m.set(p + "position_error_mm", e.detected() ? e.position_mm : nan);
      m.set(p + "yaw_error_deg", e.detected() ? e.yaw_deg : nan);
      m.set(p + "yaw_signed_error_deg", e.detected() ? e.yaw_signed_deg : nan);
      m.set(p + "pitch_error_deg", e.detected() ? e.pitch_deg : nan);
      m.set(p + "angle_error_deg", e.detected() ? e.angle_deg : nan);
    }
  return m;
}

void HeadPoseEvaluator::configure(Spec& s) {
  s.describe(
      "Head poses against ground truth per frame: detection (share of true heads found within radius_m), false "
      "positives, centre and nose-tip position errors (mm), yaw / pitch / roll errors in the robot frame and the "
      "rotation angle between head frames (deg).");
  s.input<HeadPoses>("heads", "estimated head poses");
  s.optional_input<SceneTruth>("truth", "ground truth of a synthetic scene (its heads are used)");
  s.optional_input<HeadPoses>("truth_heads", "true head poses (e.g. a dataset reader's truth); wins over truth");
  s.param(radius_m_, "radius_m", "an estimated head counts for a true one when their centres are this close", 0.25)
      .range(0.01, 5);
  s.param(per_head_, "per_head", "also emit head<id>.<metric> for every true head", false);
  s.param(focal_prefix_, "focal_prefix",
          "when set: also emit horizontal_error_deg (paper A Fig. 8), the |azimuth| (Eq. 13) in the estimated head "
          "frame of the truth object with this label prefix that the true head looks at (truth input needed)",
          "");
}

std::optional<Metrics> HeadPoseEvaluator::evaluate(Context& c) {
  auto est = c.get<HeadPoses>("heads");
  HeadPoses truth;
  if (auto th = c.get_if<HeadPoses>("truth_heads")) {
    truth = *th;
  } else if (auto st = c.get_if<SceneTruth>("truth")) {
    truth = st->heads;
  } else {
    throw RuntimeFailure("eval.head_pose: neither 'truth' nor 'truth_heads' has a message this tick");
  }
  const auto errors = compare_head_poses(*est, truth, radius_m_);
  Metrics m = head_pose_metrics(errors, *est, truth, per_head_);
  m.index = est->index;
  if (!focal_prefix_.empty()) {
    auto st = c.get_if<SceneTruth>("truth");
    if (!st)
      throw InvalidInput("eval.head_pose: focal_prefix '" + focal_prefix_ +
                         "' needs the 'truth' input (a SceneTruth with the focal points as objects)");
    double sum = 0;
    int n = 0;
    for (const HeadPoseError& e : errors) {
      if (!e.detected()) continue;
      const double h = focal_horizontal_error_deg(est->heads[std::size_t(e.estimate_index)], est->T_R_K,
                                                  truth.heads[std::size_t(e.truth_index)], truth.T_R_K, st->objects,
                                                  focal_prefix_);
      if (std::isfinite(h)) sum += h, ++n;
    }
    m.set("horizontal_error_deg", n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN());
  }
  for (const HeadPoseError& e : errors) {
    ++truths_;
    if (!e.detected()) continue;
    ++detected_;
    sum_position_ += e.position_mm, sum_yaw_ += e.yaw_deg, sum_pitch_ += e.pitch_deg, sum_angle_ += e.angle_deg;
  }
  false_positives_ += std::int64_t(est->heads.size()) - std::int64_t(std::count_if(errors.begin(), errors.end(), [](const HeadPoseError& e) { return e.detected(); }));
  return m;
}

std::optional<Metrics> HeadPoseEvaluator::final_metrics(Context& c) {
  if (truths_ == 0) return std::nullopt;
  const double n = double(std::max<std::int64_t>(1, detected_));
  char line[256];
  std::snprintf(line, sizeof line,
                "detected %lld of %lld true heads (%.1f%%), %lld false positives; mean position %.1f mm, yaw %.1f, "
                "pitch %.1f, angle %.1f deg",
                static_cast<long long>(detected_), static_cast<long long>(truths_), 100.0 * double(detected_) / double(truths_),
                static_cast<long long>(false_positives_), sum_position_ / n, sum_yaw_ / n, sum_pitch_ / n, sum_angle_ / n);
  c.log(line);
  return std::nullopt;
}

}  // namespace perspecta::eval
