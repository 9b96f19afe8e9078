// occlusion.voxel_traversal: level-1 perspective taking by Algorithm 1 (paper A §IV).
#pragma once

#include <deque>
#include <memory>
#include <mutex>

#include "perspecta/occlusion/voxel_grid.hpp"
#include "perspecta/occlusion/voxel_traversal.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"

namespace perspecta::occlusion {

// What a grid tracer (occlusion.voxel_traversal, .field_of_view, .octomap) runs with: the
// role's shared rules and the grid's leaf size ξ and range bound. The parameters bind here;
// these are their defaults.
struct GridTraceOptions {
  TraceParams trace;
  double leaf_m = 0.02;        // voxel leaf size ξ (Eq. 8)
  double max_range_m = 0.0;    // cloud points farther from the camera are ignored (0: no bound)
};

// The role's shared parameters (declare_trace_params in the SDK) plus the grid's leaf_m and
// max_range_m, bound to `o`.
void declare_trace_params(Spec& s, GridTraceOptions& o);
using perspecta::check_query;
using perspecta::cloud_from_K;
using perspecta::cloud_up;
using perspecta::declare_trace_params;

// The target objects' own voxels for one prepared cloud: trace_all traces every head to
// every object, and the voxels depend on the object only. Cleared by prepare().
class TargetVoxelCache {
 public:
  template <class Compute>
  const TargetVoxels& get(const Eigen::Vector3d& centre, double radius, Compute&& compute) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
      if (e.centre == centre && e.radius == radius) return e.voxels;
    entries_.push_back({centre, radius, compute()});   // deque: references stay valid
    return entries_.back().voxels;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
  }

 private:
  struct Entry {
    Eigen::Vector3d centre;
    double radius;
    TargetVoxels voxels;
  };
  mutable std::mutex mutex_;
  mutable std::deque<Entry> entries_;
};

class VoxelTraversalTracer : public OcclusionTracer {
 public:
  void prepare(const PointCloud& cloud) override;
  LineOfSight trace(const SightQuery& q) const override;

  const VoxelGrid* grid() const { return grid_.get(); }
  // What the parameters bound: what the tracer runs with.
  const GridTraceOptions& options() const { return o_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

  GridTraceOptions o_;   // bound in configure (defaults: the struct's)
  std::unique_ptr<VoxelGrid> grid_;
  Eigen::Isometry3d T_cloud_K_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();   // the robot's vertical in the cloud's frame
  bool identity_ = true;
  TargetVoxelCache own_;
};

}  // namespace perspecta::occlusion
