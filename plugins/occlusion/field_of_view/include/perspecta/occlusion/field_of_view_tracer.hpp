// occlusion.field_of_view: level-1 perspective taking that also requires the object to lie
// inside the person's field of view (paper A §VII names this as future work). An object
// outside the field is "occluded" (not seen) without tracing; one inside is traced by
// Algorithm 1 as in occlusion.voxel_traversal.
#pragma once

#include "perspecta/occlusion/voxel_traversal_tracer.hpp"

namespace perspecta::occlusion {

// The field of view about the gaze (x of H): horizontal extent (total, symmetric) and
// the extent above and below the gaze, in radians. The object's angular radius widens it.
struct FieldOfView {
  double horizontal = deg2rad(200.0);   // total
  double up = deg2rad(60.0);
  double down = deg2rad(75.0);

  // `o_H`: the object's centre in the head frame; `radius`: its bounding radius.
  bool contains(const Eigen::Vector3d& o_H, double radius = 0.0) const;
};

// The field of view in the units of the parameters (degrees). The parameters bind here;
// these are their defaults.
struct FieldOfViewDegrees {
  double horizontal_fov_deg = 200.0;   // total
  double vertical_up_deg = 60.0;
  double vertical_down_deg = 75.0;

  // The field these make, in radians.
  FieldOfView field() const;
};

// What occlusion.field_of_view runs with: the grid tracer's options and the field.
struct FieldOfViewTracerOptions {
  GridTraceOptions grid;
  FieldOfViewDegrees fov;
};

class FieldOfViewTracer : public VoxelTraversalTracer {
 public:
  LineOfSight trace(const SightQuery& q) const override;
  const FieldOfView& field() const { return fov_; }
  // What the parameters bound: what the tracer runs with.
  FieldOfViewTracerOptions options() const;

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  FieldOfViewDegrees fov_deg_;   // bound in configure (defaults: the struct's)
  FieldOfView fov_;
};

}  // namespace perspecta::occlusion
