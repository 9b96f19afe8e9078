#include "perspecta/occlusion/field_of_view_tracer.hpp"

#include <algorithm>
#include <cmath>

namespace perspecta::occlusion {

bool FieldOfView::contains(const Eigen::Vector3d& o_H, double radius) const {
  const double d = o_H.norm();
  if (d == 0.0) return true;
  const double margin = radius > 0 ? std::asin(std::min(1.0, radius / d)) : 0.0;
  const double azimuth = std::atan2(o_H.y(), o_H.x());                      // Eq. 13 convention
  const double elevation = std::atan2(o_H.z(), std::hypot(o_H.x(), o_H.y()));
  return std::abs(azimuth) <= horizontal / 2 + margin && elevation <= up + margin && elevation >= -down - margin;
}

void FieldOfViewTracer::configure(Spec& s) {
  VoxelTraversalTracer::configure(s);
  s.describe(
      "Level-1 perspective taking with the person's field of view (paper A §VII, future work): an object outside "
      "the field about the head's gaze is not seen; inside it, Algorithm 1 traces the line of sight as "
      "occlusion.voxel_traversal does.");
  const FieldOfViewDegrees d;
  s.param(fov_deg_.horizontal_fov_deg, "horizontal_fov_deg", "total horizontal extent of the field of view (degrees)",
          d.horizontal_fov_deg)
      .range(0.0, 360.0);
  s.param(fov_deg_.vertical_up_deg, "vertical_up_deg", "extent above the gaze (degrees)", d.vertical_up_deg)
      .range(0.0, 90.0);
  s.param(fov_deg_.vertical_down_deg, "vertical_down_deg", "extent below the gaze (degrees)", d.vertical_down_deg)
      .range(0.0, 90.0);
}

FieldOfView FieldOfViewDegrees::field() const {
  FieldOfView f;
  f.horizontal = deg2rad(horizontal_fov_deg);
  f.up = deg2rad(vertical_up_deg);
  f.down = deg2rad(vertical_down_deg);
  return f;
}

FieldOfViewTracerOptions FieldOfViewTracer::options() const {
  return FieldOfViewTracerOptions{VoxelTraversalTracer::options(), fov_deg_};
}

void FieldOfViewTracer::open(Context& c) {
  VoxelTraversalTracer::open(c);
  fov_ = fov_deg_.field();
}

LineOfSight FieldOfViewTracer::trace(const SightQuery& q) const {
  check_query(q, "occlusion.field_of_view");
  const Eigen::Vector3d o_H = q.T_K_H.inverse() * q.to_K;
  if (!fov_.contains(o_H, o_.trace.use_target_radius ? q.target_radius : 0.0)) {
    LineOfSight los;
    los.visible = false;
    los.from_K = los.end_K = q.from_K;   // nothing traced
    los.to_K = q.to_K;
    return los;
  }
  return VoxelTraversalTracer::trace(q);
}

}  // namespace perspecta::occlusion
