// What every occlusion tracer shares (role: occlusion_tracer.hpp): the rules Algorithm 1
// leaves implicit (reaching the target, the person's own head, the object's own surface),
// their parameters, and the checks of a query. Plugins declare them with
// declare_trace_params so every tracer exposes the same names and meanings.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"
#include "perspecta/spec.hpp"

namespace perspecta {

struct TraceParams {
  // δ: the target counts as reached once the trace is within δ of it.
  double delta_m = 0.03;
  // The trace starts at the nose tip, whose own face is in the cloud: surface within this
  // distance of the start is the person's head, not an occluder.
  double head_clearance_m = 0.08;
  // The target object's own surface counts as reaching it: the surface inside its
  // bounding sphere (radius + target_margin_m), as each tracer's own-surface rule decides.
  bool use_target_radius = true;
  double target_margin_m = 0.02;
  // Objects stand on tables: the lowest layer inside the bounding sphere (this thick) is
  // the support. It may belong to the object but connects it to nothing.
  double support_layer_m = 0.03;

  // The radius of the target's own zone for an object of bounding radius `target_radius`.
  double own_radius(double target_radius) const { return use_target_radius ? target_radius + target_margin_m : 0.0; }
};

// Declares delta_m, head_clearance_m, use_target_radius, target_margin_m and
// support_layer_m, bound to `p`.
void declare_trace_params(Spec& s, TraceParams& p);

// The cloud's frame as a tracer sees it: queries arrive in K; clouds in K or R.
// Returns T_cloud_K (identity for "K", T_R_K for "R"); throws InvalidInput otherwise.
Eigen::Isometry3d cloud_from_K(const PointCloud& cloud, const std::string& who);
// Throws InvalidInput when a query's ends, radius or head pose are not finite.
void check_query(const SightQuery& q, const std::string& who);
// The robot's vertical (z of R) in the cloud's frame: supports of objects lie below them.
Eigen::Vector3d cloud_up(const PointCloud& cloud);

}  // namespace perspecta
