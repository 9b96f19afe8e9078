#include "perspecta/occlusion/voxel_traversal_tracer.hpp"

#include <cmath>

#include "perspecta/errors.hpp"

namespace perspecta::occlusion {

void declare_trace_params(Spec& s, GridTraceOptions& o) {
  const GridTraceOptions d;
  s.param(o.leaf_m, "leaf_m", "voxel leaf size ξ in metres (Eq. 8)", d.leaf_m).range(0.001, 1.0);
  perspecta::declare_trace_params(s, o.trace);
  s.param(o.max_range_m, "max_range_m", "cloud points farther than this from the camera are ignored (0 = no bound)",
          d.max_range_m)
      .range(0.0, 1000.0);
}

void VoxelTraversalTracer::configure(Spec& s) {
  s.describe(
      "Level-1 perspective taking (paper A §IV, Algorithm 1): Amanatides-Woo traversal of a voxel grid of the "
      "cloud from each nose tip to each object; occluded at the first occupied voxel.");
  declare_trace_params(s, o_);
}

void VoxelTraversalTracer::open(Context&) { grid_ = std::make_unique<VoxelGrid>(o_.leaf_m, o_.max_range_m); }

void VoxelTraversalTracer::prepare(const PointCloud& cloud) {
  if (!grid_) grid_ = std::make_unique<VoxelGrid>(o_.leaf_m, o_.max_range_m);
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
  const double radius = std::isfinite(q.target_radius) ? o_.trace.own_radius(q.target_radius) : 0.0;
  const TargetVoxels& own = own_.get(to, radius, [&] { return TargetVoxels(*grid_, to, radius, up_, o_.trace.support_layer_m); });
  const TraceResult r = trace_line(*grid_, from, to, &own, o_.trace);
  los.visible = r.visible;
  los.end_K = identity_ ? r.end : T_cloud_K_.inverse() * r.end;
  return los;
}

}  // namespace perspecta::occlusion
