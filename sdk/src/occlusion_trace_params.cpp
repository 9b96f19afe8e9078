#include "perspecta/roles/occlusion_trace_params.hpp"

#include <cmath>

#include "perspecta/errors.hpp"

namespace perspecta {

void declare_trace_params(Spec& s, TraceParams& p) {
  const TraceParams d;   // the one default of each: TraceParams'
  s.param(p.delta_m, "delta_m", "δ: the target is reached once the trace is within δ of it (Algorithm 1)", d.delta_m)
      .range(0.0, 10.0);
  s.param(p.head_clearance_m, "head_clearance_m",
          "surface within this distance of the nose tip is the person's own head, not an occluder", d.head_clearance_m)
      .range(0.0, 1.0);
  s.param(p.use_target_radius, "use_target_radius",
          "the object's own surface (inside its radius + target_margin_m; voxel tracers: connected to the voxels "
          "nearest its centre) counts as reaching it",
          d.use_target_radius);
  s.param(p.target_margin_m, "target_margin_m",
          "added to the object's radius: covers voxelisation and the depth noise of its surface", d.target_margin_m)
      .range(0.0, 1.0);
  s.param(p.support_layer_m, "support_layer_m",
          "the lowest layer of the object's bounding sphere (the table) joins the object but connects nothing", d.support_layer_m)
      .range(0.0, 1.0);
}

Eigen::Isometry3d cloud_from_K(const PointCloud& cloud, const std::string& who) {
  if (cloud.frame == "K") return Eigen::Isometry3d::Identity();
  if (cloud.frame == "R") return cloud.T_R_K;
  throw InvalidInput(who + ": the cloud is in frame '" + cloud.frame +
                     "'; expected 'K' (camera body) or 'R' (robot root)");
}

void check_query(const SightQuery& q, const std::string& who) {
  if (!q.from_K.allFinite() || !q.to_K.allFinite() || !std::isfinite(q.target_radius))
    throw InvalidInput(who + ": a line of sight with a non-finite end (a head or object position, or an object "
                             "radius, is NaN or infinite)");
}

Eigen::Vector3d cloud_up(const PointCloud& cloud) {
  if (cloud.frame == "R") return Eigen::Vector3d::UnitZ();
  return cloud.T_R_K.linear().transpose() * Eigen::Vector3d::UnitZ();
}

}  // namespace perspecta
