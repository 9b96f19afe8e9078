// occlusion.octomap: the level-1 tracer of paper A §IV with liboctomap's OcTree and
// castRay in place of the voxel grid and Algorithm 1. A peer of occlusion.voxel_traversal
// for A/B runs and cross-checks: same voxel keys (floor(p / ξ)), same head clearance and
// target reach (TraceParams).
#pragma once

#include <memory>

#include "perspecta/occlusion/voxel_traversal.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"

namespace perspecta::occlusion {

// An OcTree of the cloud's occupied leaves (octomap headers stay in the .cpp).
class OctomapOccupancy {
 public:
  explicit OctomapOccupancy(double leaf_m, double max_range_m = 0.0);
  ~OctomapOccupancy();
  OctomapOccupancy(OctomapOccupancy&&) noexcept;
  OctomapOccupancy& operator=(OctomapOccupancy&&) noexcept;

  // Rebuilds the tree: every leaf holding a finite point becomes occupied.
  void build(const std::vector<Eigen::Vector3f>& points);
  std::size_t occupied_count() const;
  double leaf() const { return leaf_; }

  // octomap castRay with unknown cells as free: true and the hit voxel's centre when an
  // occupied leaf lies within `max_range` (<= 0: unbounded) of `origin`.
  bool cast_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range,
                Eigen::Vector3d& end) const;
  // True when the leaf with key floor(p / ξ) is occupied.
  bool occupied(const VoxelKey& k) const;
  // The target's own voxels (voxel_traversal.hpp) found in the tree.
  TargetVoxels target_voxels(const Eigen::Vector3d& centre, double radius,
                             const Eigen::Vector3d& up = Eigen::Vector3d::Zero(), double support_layer_m = 0.03) const;
  // The same decision as trace_line (voxel_traversal.hpp) made with castRay: restarts past
  // head voxels; visible when the hit is the target's voxel, within δ of it, past it, or
  // one of `own` (may be null).
  TraceResult trace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const TargetVoxels* own,
                    const TraceParams& params) const;
  TraceResult trace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double target_radius,
                    const TraceParams& params, const Eigen::Vector3d& up = Eigen::Vector3d::Zero()) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double leaf_, max_range_;
};

class OctomapTracer : public OcclusionTracer {
 public:
  void prepare(const PointCloud& cloud) override;
  LineOfSight trace(const SightQuery& q) const override;
  // What the parameters bound: what the tracer runs with.
  const GridTraceOptions& options() const { return o_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  GridTraceOptions o_;   // bound in configure (defaults: the struct's)
  std::unique_ptr<OctomapOccupancy> tree_;
  Eigen::Isometry3d T_cloud_K_ = Eigen::Isometry3d::Identity();
  TargetVoxelCache own_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();
};

}  // namespace perspecta::occlusion
