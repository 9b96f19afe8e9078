#include "perspecta/occlusion/surface_march_tracer.hpp"

#include <cmath>
#include <limits>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"

namespace perspecta::occlusion {

JudgedPart judged_part(const SightQuery& q, const Eigen::Vector3d& up_K, const TraceParams& params,
                       double body_radius_m, double head_back_angle_rad) {
  JudgedPart j;
  const Eigen::Vector3d d = q.to_K - q.from_K;
  const double length = d.stableNorm();   // no overflow for far ends
  if (!(length > 0) || !std::isfinite(length)) {
    j.begin_m = j.end_m = std::numeric_limits<double>::infinity();   // nothing to judge
    return j;
  }
  const Eigen::Vector3d u = d / length;
  const Eigen::Vector3d gaze = q.T_K_H.linear().col(0);
  if (u.dot(gaze) < std::cos(head_back_angle_rad)) {
    j.through_own_head = true;
    return j;
  }
  const Eigen::Vector3d up = up_K.normalized();
  const auto horizontal = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(up) * up); };
  // The body zone: inside the cylinder about the head centre (0.1 m behind the nose along
  // the horizontal gaze) and not higher than 5 cm above the nose. Distances s in metres.
  double s_body = 0.0;
  if (body_radius_m > 0) {
    Eigen::Vector3d back = horizontal(gaze);
    back = back.norm() > 1e-9 ? Eigen::Vector3d(back.normalized()) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d p0 = horizontal(0.1 * back), hu = horizontal(u);   // nose - centre, direction
    // |p0 + s hu|^2 = R^2: the larger root is where the line leaves the cylinder.
    const double a = hu.squaredNorm(), b = 2 * p0.dot(hu), c = p0.squaredNorm() - body_radius_m * body_radius_m;
    double s_exit = std::numeric_limits<double>::infinity();
    if (a > 0) s_exit = (-b + std::sqrt(std::max(0.0, b * b - 4 * a * c))) / (2 * a);
    const double rise = u.dot(up);
    if (rise > 0) s_exit = std::min(s_exit, 0.05 / rise);
    s_body = s_exit;
  }
  j.begin_m = std::max(params.head_clearance_m, s_body);
  j.end_m = std::max(params.delta_m, params.own_radius(q.target_radius));
  return j;
}

void SurfaceMarchTracer::configure(Spec& s) {
  s.describe(
      "Level-1 perspective taking against the observed surface (issue 12): the line of sight is marched through "
      "the range image of the cloud seen from the camera and is blocked where it passes from in front of the "
      "measured surface to behind it where that surface is continuous (a depth jump is an edge, not a wall), or "
      "where it passes through the depths a pixel's measured points span. "
      "Lines through unobserved space (camera shadows, holes, outside the view) are assumed free and flagged "
      "unknown.");
  SurfaceMarchTracerOptions& o = o_;
  const SurfaceMarchTracerOptions d;
  declare_trace_params(s, o.trace);
  s.param(o.pixel_mrad, "pixel_mrad", "angular size of a range-image pixel (milliradians; Kinect pixels: 1.9)",
          d.pixel_mrad)
      .range(0.1, 50.0);
  s.param(o.half_fov_h_deg, "half_fov_h_deg", "half horizontal field of view of the range image (degrees)",
          d.half_fov_h_deg)
      .range(1.0, 85.0);
  s.param(o.half_fov_v_deg, "half_fov_v_deg", "half vertical field of view of the range image (degrees)",
          d.half_fov_v_deg)
      .range(1.0, 85.0);
  s.param(o.march.tau_const_m, "tau_const_m", "noise band τ(D) = tau_const_m + tau_quad_per_m D² (metres)",
          d.march.tau_const_m)
      .range(0.0, 1.0);
  s.param(o.march.tau_quad_per_m, "tau_quad_per_m", "quadratic growth of the noise band (per metre)",
          d.march.tau_quad_per_m)
      .range(0.0, 1.0);
  s.param(o.march.jump_const_m, "jump_const_m",
          "neighbouring depths differing by more than J(D) = jump_const_m + jump_quad_per_m D² are an edge",
          d.march.jump_const_m)
      .range(0.0, 10.0);
  s.param(o.march.jump_quad_per_m, "jump_quad_per_m", "quadratic growth of the edge threshold (per metre)",
          d.march.jump_quad_per_m)
      .range(0.0, 10.0);
  s.param(o.march.unknown_min_m, "unknown_min_m",
          "a line with more unobserved length than this is flagged unknown (metres)", d.march.unknown_min_m)
      .range(0.0, 100.0);
  s.param(o.march.smooth_radius_px, "smooth_radius_px",
          "a sample's depth is the mean over the (2r+1)² pixels about it within J(D) of its own (0: the pixel)",
          d.march.smooth_radius_px)
      .range(0, 8);
  s.param(o.march.thickness_m, "thickness_m",
          "solid-thickness prior: this far behind a continuous measured surface is solid (0: unobserved, as beyond)",
          d.march.thickness_m)
      .range(0.0, 1.0);
  s.param(o.body_radius_m, "body_radius_m",
          "the person's own head and torso: a vertical cylinder of this radius about the head centre is not judged",
          d.body_radius_m)
      .range(0.0, 2.0);
  s.param(o.head_back_angle_deg, "head_back_angle_deg",
          "lines leaving the nose tip more than this far from the gaze pass through the person's own head (180: "
          "never)",
          d.head_back_angle_deg)
      .range(90.0, 180.0);
}

RangeImageParams SurfaceMarchTracerOptions::range_image() const {
  RangeImageParams p;
  p.pixel_rad = pixel_mrad * 1e-3;
  p.half_fov_h_rad = deg2rad(half_fov_h_deg);
  p.half_fov_v_rad = deg2rad(half_fov_v_deg);
  p.band_const_m = march.tau_const_m;   // a pixel's measured span: the noise band τ(D)
  p.band_quad_per_m = march.tau_quad_per_m;
  return p;
}

void SurfaceMarchTracer::open(Context&) { image_ = std::make_unique<RangeImage>(o_.range_image()); }

void SurfaceMarchTracer::prepare(const PointCloud& cloud) {
  if (!image_) image_ = std::make_unique<RangeImage>();
  const Eigen::Isometry3d T_K_cloud = cloud_from_K(cloud, "occlusion.surface_march").inverse();
  image_->build(cloud.points.data(), cloud.points.size(), T_K_cloud);
  up_K_ = cloud.T_R_K.linear().transpose() * Eigen::Vector3d::UnitZ();
}

LineOfSight SurfaceMarchTracer::trace(const SightQuery& q) const {
  if (!image_) throw RuntimeFailure("occlusion.surface_march: trace() before prepare()");
  check_query(q, "occlusion.surface_march");
  LineOfSight los;
  los.from_K = q.from_K;
  los.to_K = q.to_K;
  const JudgedPart part = judged_part(q, up_K_, o_.trace, o_.body_radius_m, deg2rad(o_.head_back_angle_deg));
  if (part.through_own_head) {
    los.visible = false;
    los.end_K = q.from_K;
    return los;
  }
  const Eigen::Vector3d d = q.to_K - q.from_K;
  const double length = d.stableNorm();
  if (part.empty(length)) {   // all of it is the person's or the target's own zone
    los.visible = true;
    los.end_K = q.to_K;
    return los;
  }
  const Eigen::Vector3d u = d / length;
  const MarchResult r = march_line(*image_, q.from_K + part.begin_m * u, q.to_K, o_.march, part.end_m);
  los.visible = r.visible;
  los.unknown = r.unknown;
  los.end_K = r.end;
  return los;
}

}  // namespace perspecta::occlusion
