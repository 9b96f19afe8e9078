// occlusion.surface_march: level-1 perspective taking against the observed surface of Ω
// (issue 12) instead of a voxel grid: see surface_march.hpp for the decision and
// docs/perspective_taking.md (Level 1) for the measurements that chose it.
#pragma once

#include <memory>

#include "perspecta/occlusion/range_image.hpp"
#include "perspecta/occlusion/surface_march.hpp"
#include "perspecta/roles/occlusion_trace_params.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"

namespace perspecta::occlusion {

// The part of a line of sight a surface tracer judges: after the person's own zone
// (head clearance; a vertical cylinder of `body_radius_m` about the head centre, up to
// 5 cm above the nose, holding the head and torso); a crossing inside the target's own
// zone (max(δ, radius + margin) about its centre) is its surface, reached. Distances from
// each end, so that a far end does not cost the near end its precision.
struct JudgedPart {
  double begin_m = 0;   // from the nose tip
  double end_m = 0;     // the target's own zone about its centre
  bool through_own_head = false;   // the line leaves the nose tip backwards, into the skull
  bool empty(double length) const { return !(begin_m + end_m < length); }
};
JudgedPart judged_part(const SightQuery& q, const Eigen::Vector3d& up_K, const TraceParams& params,
                       double body_radius_m, double head_back_angle_rad);

class SurfaceMarchTracer : public OcclusionTracer {
 public:
  void prepare(const PointCloud& cloud) override;
  LineOfSight trace(const SightQuery& q) const override;

  const RangeImage* image() const { return image_.get(); }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  TraceParams params_;
  SurfaceMarchParams march_;
  double pixel_mrad_ = 3.0, half_fov_h_deg_ = 40, half_fov_v_deg_ = 32;
  double body_radius_m_ = 0.25, head_back_angle_deg_ = 120;
  std::unique_ptr<RangeImage> image_;
  Eigen::Vector3d up_K_ = Eigen::Vector3d::UnitZ();
};

}  // namespace perspecta::occlusion
