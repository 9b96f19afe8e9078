// occlusion.voxel_traversal: level-1 perspective taking by Algorithm 1 (paper A §IV).
#pragma once

#include <deque>
#include <memory>
#include <mutex>

#include "perspecta/occlusion/voxel_grid.hpp"
#include "perspecta/occlusion/voxel_traversal.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"

namespace perspecta::occlusion {

// The role's shared parameters (declare_trace_params in the SDK) plus the grid's: leaf
// size ξ and the range bound, bound to `leaf_m` and `max_range_m`.
void declare_trace_params(Spec& s, TraceParams& p, double& leaf_m, double& max_range_m);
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
  const TraceParams& trace_params() const { return params_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

  TraceParams params_;
  double leaf_m_ = 0.02;
  double max_range_m_ = 0.0;
  std::unique_ptr<VoxelGrid> grid_;
  Eigen::Isometry3d T_cloud_K_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();   // the robot's vertical in the cloud's frame
  bool identity_ = true;
  TargetVoxelCache own_;
};

}  // namespace perspecta::occlusion
