#include "perspecta/eval/tracking_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perspecta::eval {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 57.295779513082320876798;
}  // namespace

double rotation_error_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return kRadToDeg * std::acos(std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0));
}

TrackingErrors tracking_errors(const ObjectTrack& track, const ObjectTrack& truth, const ObjectPose* pose,
                               const ObjectPose* truth_pose, double lost_px) {
  TrackingErrors e;
  if (!truth.valid) {
    e.centre_error_px = e.point_error_px = e.position_error_mm = e.orientation_error_deg = kNaN;
    return e;
  }
  e.centre_error_px = (track.box.centre() - truth.box.centre()).norm();
  e.point_error_px = (track.point - truth.point).norm();
  e.lost = !track.valid || !(e.centre_error_px <= lost_px);
  e.position_error_mm = e.orientation_error_deg = kNaN;
  if (pose && truth_pose && pose->valid && truth_pose->valid) {
    e.position_error_mm = 1000.0 * (pose->T_K_O.translation() - truth_pose->T_K_O.translation()).norm();
    e.orientation_error_deg = rotation_error_deg(pose->T_K_O.linear(), truth_pose->T_K_O.linear());
  }
  return e;
}

void TrackingEvaluator::configure(Spec& s) {
  s.describe(
      "Tracking and pose errors per frame against ground truth: box centre error and marker point error (pixels), "
      "lost flag (track invalid or centre error above lost_px), and, when poses are connected, position error "
      "(mm) and orientation error (deg, the angle of R^T R_true). NaN where the truth is not visible or no "
      "valid pose exists. `demonstration`: the true track's sequence number (sensor.synthetic_demo: one per "
      "demonstration), so a table can group the frames by demonstration (the worst error per demonstration).");
  s.input<ObjectTrack>("track", "the tracker's output");
  s.input<ObjectTrack>("truth_track", "the true box and marker point");
  s.optional_input<ObjectPose>("pose", "the estimated object pose");
  s.optional_input<ObjectPose>("truth_pose", "the true object pose");
  s.param(lost_px_, "lost_px", "a centre error above this counts as lost (pixels)", 10.0).range(0, 1e4);
}

std::optional<Metrics> TrackingEvaluator::evaluate(Context& c) {
  auto track = c.get<ObjectTrack>("track");
  auto truth = c.get<ObjectTrack>("truth_track");
  auto pose = c.get_if<ObjectPose>("pose");
  auto truth_pose = c.get_if<ObjectPose>("truth_pose");
  if (track->index != truth->index)
    throw RuntimeFailure(c.node_name() + ": track of frame " + std::to_string(track->index) +
                         " compared with the truth of frame " + std::to_string(truth->index));
  const TrackingErrors e = tracking_errors(*track, *truth, pose.get(), truth_pose.get(), lost_px_);
  Metrics m;
  m.index = track->index;
  m.set("centre_error_px", e.centre_error_px);
  m.set("point_error_px", e.point_error_px);
  m.set("lost", truth->valid ? (e.lost ? 1.0 : 0.0) : kNaN);
  m.set("position_error_mm", e.position_error_mm);
  m.set("orientation_error_deg", e.orientation_error_deg);
  m.set("score", track->score);
  m.set("demonstration", double(truth->sequence));
  return m;
}

}  // namespace perspecta::eval
