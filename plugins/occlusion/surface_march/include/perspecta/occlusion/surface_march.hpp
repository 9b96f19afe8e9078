// Level-1 line of sight against the observed surface (issue 12): the segment is marched
// pixel by pixel through the range image of Ω. It is blocked where it passes from in
// front of the measured surface to behind it (or back) at a place where that surface is
// continuous; where the measured depth jumps between the two sides (a silhouette) the
// line passes an edge, not a wall. Space behind the measured surface (the camera's
// shadows), pixels without a measurement and directions outside the image are
// unobserved: the line is assumed free there and flagged `unknown` when it runs through
// more than unknown_min_m of it.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "perspecta/occlusion/range_image.hpp"

namespace perspecta::occlusion {

struct SurfaceMarchParams {
  // The line is "on" the surface (neither in front nor behind) within τ(D) = tau_const +
  // tau_quad D² of the measured depth D: the depth noise band, 1.5-1.8 σ of the Kinect
  // model's axial noise σ(D) = 1.5 mm + 2.85 mm/m² D² over 1-3 m (chosen on the
  // development seeds 1-20, docs/perspective_taking.md).
  double tau_const_m = 0.004;
  double tau_quad_per_m = 0.004;
  // The surface is continuous between neighbouring samples when their depths differ by at
  // most J(D) = jump_const + jump_quad D² (slanted surfaces and noise stay below it).
  double jump_const_m = 0.03;
  double jump_quad_per_m = 0.015;
  // A line with more unobserved length than this is flagged unknown.
  double unknown_min_m = 0.05;
  // The measured depth of a sample is the mean over the (2r+1)² pixels about it that lie
  // within J(D) of its own (the noise averaged down; r = 0: the pixel alone).
  int smooth_radius_px = 0;
  // Solid-thickness prior: space up to thickness_m behind a measured surface that is
  // continuous over that window (no edge, no hole) is the solid the surface bounds: a line
  // passing there is blocked. 0: off (space behind the surface is unobserved, as beyond).
  double thickness_m = 0.04;
  // Skip runs of samples in front of every depth of a tile (exact: the answers are the
  // sample-by-sample ones; false gives that reference, for tests).
  bool skip_empty = true;
};

struct MarchResult {
  bool visible = true;
  bool unknown = false;
  Eigen::Vector3d end = Eigen::Vector3d::Zero();   // the crossing, or the target when visible
  std::int32_t samples = 0;
  double unobserved_m = 0;
};

// Marches the segment a -> b (frame K): from the end of the person's own zone to the
// target's centre. A crossing within `own_zone_m` of b is the target's own surface: the
// line reached it (visible); space inside that zone does not count as unobserved.
// Non-finite input: visible, nothing marched. At most one sample per pixel the segment
// crosses in the image, so far ends cost no more than near ones.
MarchResult march_line(const RangeImage& image, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const SurfaceMarchParams& params, double own_zone_m = 0.0);

}  // namespace perspecta::occlusion
