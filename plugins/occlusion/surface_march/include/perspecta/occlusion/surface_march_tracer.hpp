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

// What the tracer runs with: the role's rules, the march's, the range image's (in the units
// of the parameters: milliradians and degrees) and the person's own zone (judged_part).
// The parameters bind here; these are their defaults.
struct SurfaceMarchTracerOptions {
  TraceParams trace;
  SurfaceMarchParams march;
  double pixel_mrad = 3.0;   // a range-image pixel (Kinect pixels: 1.9)
  double half_fov_h_deg = 40.0;
  double half_fov_v_deg = 32.0;
  double body_radius_m = 0.25;          // the head-and-torso cylinder about the head centre
  double head_back_angle_deg = 120.0;   // lines farther than this from the gaze: through the own head

  // The range image these make: pixel and field in radians, a pixel's span the march's τ(D).
  RangeImageParams range_image() const;
};

class SurfaceMarchTracer : public OcclusionTracer {
 public:
  void prepare(const PointCloud& cloud) override;
  LineOfSight trace(const SightQuery& q) const override;

  const RangeImage* image() const { return image_.get(); }
  // What the parameters bound: what the tracer runs with.
  const SurfaceMarchTracerOptions& options() const { return o_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  SurfaceMarchTracerOptions o_;   // bound in configure (defaults: the struct's)
  std::unique_ptr<RangeImage> image_;
  Eigen::Vector3d up_K_ = Eigen::Vector3d::UnitZ();
};

}  // namespace perspecta::occlusion
