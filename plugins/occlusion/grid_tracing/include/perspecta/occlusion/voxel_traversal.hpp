// Line-of-sight tracing through a voxel grid: paper A, Algorithm 1 (Amanatides & Woo).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "perspecta/occlusion/voxel_grid.hpp"

namespace perspecta::occlusion {

// What Algorithm 1 leaves implicit, made explicit.
struct TraceParams {
  // δ: the target counts as reached once the current voxel's centre is within δ of it
  // (the target's own voxel always counts).
  double delta_m = 0.03;
  // The trace starts at the nose tip, whose own face voxels are occupied: occupied voxels
  // whose centre lies within this distance of the start are the person's head, not an
  // occluder.
  double head_clearance_m = 0.08;
  // The target object's own voxels count as reaching it (they are its visible surface).
  // They are the occupied voxels inside its bounding sphere (radius + target_margin_m)
  // connected to those nearest its centre (see TargetVoxels).
  bool use_target_radius = true;
  double target_margin_m = 0.02;
  // Objects stand on tables: the lowest layer of occupied voxels inside the bounding
  // sphere (this thick, at least two leaves) is the support. It may belong to the object
  // but does not connect it to its neighbours (a box standing 5 cm behind a bottle shares
  // the table with it, not the bottle's surface).
  double support_layer_m = 0.03;

  double own_radius(double target_radius) const { return use_target_radius ? target_radius + target_margin_m : 0.0; }
};

// The voxels of the target object itself: occupied voxels within `radius` of the centre,
// 26-connected (through occupied voxels inside the sphere, not through the support layer)
// to the occupied voxels nearest the centre. A neighbouring occluder inside the bounding
// sphere but separated from the object by free voxels is not part of it; one touching the
// object above the support is (a known limit of an occupancy-only grid). `up` is the
// vertical in the grid's frame (zero: no support layer).
class TargetVoxels {
 public:
  using Occupied = std::function<bool(const VoxelKey&)>;

  TargetVoxels() = default;
  TargetVoxels(const VoxelGrid& grid, const Eigen::Vector3d& centre, double radius,
               const Eigen::Vector3d& up = Eigen::Vector3d::Zero(), double support_layer_m = 0.03);
  // The same for any occupancy (e.g. an octree) with keys floor(p / leaf).
  TargetVoxels(const Occupied& occupied, double leaf, const Eigen::Vector3d& centre, double radius,
               const Eigen::Vector3d& up = Eigen::Vector3d::Zero(), double support_layer_m = 0.03);

  bool contains(const VoxelKey& k) const;
  std::size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }

 private:
  // From the occupied voxels of the sphere's bounding box.
  void compute(const std::vector<VoxelKey>& occupied, double leaf, const Eigen::Vector3d& centre, double radius,
               const Eigen::Vector3d& up, double support_layer_m);
  std::vector<std::int64_t> keys_;   // sorted packed keys
};

struct TraceResult {
  bool visible = true;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();   // centre of the voxel where the trace stopped
  std::int32_t steps = 0;                          // voxels visited
};

// Traces from `from` to `to` (metres, the grid's frame). Visible once a voxel within δ of
// the target, the target's own voxel or one of `own` (may be null) is entered; occluded
// at the first other occupied voxel that is not part of the head (clearance). Voxels
// outside the grid's bounds are free. Non-finite input is reported as occluded with zero
// steps (callers validate their inputs first).
TraceResult trace_line(const VoxelGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const TargetVoxels* own, const TraceParams& params);
// Convenience: computes the target's own voxels from its radius first (`up`: see
// TargetVoxels).
TraceResult trace_line(const VoxelGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       double target_radius, const TraceParams& params,
                       const Eigen::Vector3d& up = Eigen::Vector3d::Zero());

}  // namespace perspecta::occlusion
