// occlusion.voxel_traversal: level-1 perspective taking by Algorithm 1 (paper A §IV).
#pragma once

#include <deque>
#include <memory>
#include <mutex>

#include "perspecta/occlusion/voxel_grid.hpp"
#include "perspecta/occlusion/voxel_traversal.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"

namespace perspecta::occlusion {

// Declares the parameters every tracer of this area shares (leaf size, δ, head clearance,
// target radius handling, range bound), bound to `p`, `leaf_m` and `max_range_m`.
void declare_trace_params(Spec& s, TraceParams& p, double& leaf_m, double& max_range_m);

// The cloud's frame as the tracer sees it: queries arrive in K; clouds in K or R.
// Returns T_cloud_K (identity for "K", T_R_K for "R"); throws InvalidInput otherwise.
Eigen::Isometry3d cloud_from_K(const PointCloud& cloud, const std::string& who);
// Throws InvalidInput when a query's ends or radius are not finite.
void check_query(const SightQuery& q, const std::string& who);
// The robot's vertical (z of R) in the cloud's frame: supports of objects lie below them.
Eigen::Vector3d cloud_up(const PointCloud& cloud);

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
