#include "perspecta/occlusion/voxel_traversal_tracer.hpp"

#include <cmath>

#include "perspecta/errors.hpp"

namespace perspecta::occlusion {

void declare_trace_params(Spec& s, TraceParams& p, double& leaf_m, double& max_range_m) {
  s.param(leaf_m, "leaf_m", "voxel leaf size ξ in metres (Eq. 8)", 0.02).range(0.001, 1.0);
  s.param(p.delta_m, "delta_m", "δ: the target is reached once the trace is within δ of it (Algorithm 1)", 0.03)
      .range(0.0, 10.0);
  s.param(p.head_clearance_m, "head_clearance_m",
          "occupied voxels within this distance of the nose tip are the person's own head, not occluders", 0.08)
      .range(0.0, 1.0);
  s.param(p.use_target_radius, "use_target_radius",
          "the object's own voxels (occupied, inside its radius + target_margin_m, connected to those nearest its "
          "centre) count as reaching it",
          true);
  s.param(p.target_margin_m, "target_margin_m",
          "added to the object's radius: covers voxelisation and the depth noise of its surface", 0.02)
      .range(0.0, 1.0);
  s.param(p.support_layer_m, "support_layer_m",
          "the lowest layer of the object's bounding sphere (the table) joins the object but connects nothing", 0.03)
      .range(0.0, 1.0);
  s.param(max_range_m, "max_range_m", "cloud points farther than this from the camera are ignored (0 = no bound)",
          0.0)
      .range(0.0, 1000.0);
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

void VoxelTraversalTracer::configure(Spec& s) {
  s.describe(
      "Level-1 perspective taking (paper A §IV, Algorithm 1): Amanatides-Woo traversal of a voxel grid of the "
      "cloud from each nose tip to each object; occluded at the first occupied voxel.");
  declare_trace_params(s, params_, leaf_m_, max_range_m_);
}

void VoxelTraversalTracer::open(Context&) { grid_ = std::make_unique<VoxelGrid>(leaf_m_, max_range_m_); }

void VoxelTraversalTracer::prepare(const PointCloud& cloud) {
  if (!grid_) grid_ = std::make_unique<VoxelGrid>(leaf_m_, max_range_m_);
  T_cloud_K_ = cloud_from_K(cloud, "occlusion.voxel_traversal");
  identity_ = cloud.frame == "K";
  up_ = cloud_up(cloud);
  grid_->build(cloud.points);
  own_.clear();
}

LineOfSight VoxelTraversalTracer::trace(const SightQuery& q) const {
  LineOfSight los;
  los.from_K = q.from_K;
  los.to_K = q.to_K;
  if (!grid_) throw RuntimeFailure("occlusion.voxel_traversal: trace() before prepare()");
  check_query(q, "occlusion.voxel_traversal");
  const Eigen::Vector3d from = identity_ ? q.from_K : T_cloud_K_ * q.from_K;
  const Eigen::Vector3d to = identity_ ? q.to_K : T_cloud_K_ * q.to_K;
  const double radius = std::isfinite(q.target_radius) ? params_.own_radius(q.target_radius) : 0.0;
  const TargetVoxels& own = own_.get(to, radius, [&] { return TargetVoxels(*grid_, to, radius, up_, params_.support_layer_m); });
  const TraceResult r = trace_line(*grid_, from, to, &own, params_);
  los.visible = r.visible;
  los.end_K = identity_ ? r.end : T_cloud_K_.inverse() * r.end;
  return los;
}

}  // namespace perspecta::occlusion
