// The table top in the robot frame R: the densest nearly horizontal plane in a height band,
// and its outline (convex hull of its largest connected part). With the extrinsics known
// (calibration.floor_extrinsics gives R's vertical), a horizontal plane is a peak of the
// points' height histogram, refined by least squares; this replaces RANSAC (0.7 s per
// 640x480 frame with PCL, see docs/benchmarks.md) by two passes over the points.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace perspecta::objects {

struct TablePlaneOptions {
  double z_min_m = -0.6, z_max_m = 0.4;   // table heights searched, in R
  double plane_distance_m = 0.015;        // inlier distance of the table plane
  double max_tilt_deg = 10.0;             // the fitted plane's normal within this of R's vertical
  int min_points = 2000;                  // fewest inliers in the table's connected part
  double cell_m = 0.02;                   // grid of the outline (connected part, hull)
  double min_width_m = 0.2;               // narrowest extent of the outline (a wall's slice is a thin strip)
};

struct TablePlane {
  bool found = false;
  Eigen::Vector3d coeff = Eigen::Vector3d::Zero();   // z = a x + b y + c in R
  std::size_t points = 0;                            // inliers in the connected part
  std::vector<Eigen::Vector2d> hull;                 // counter-clockwise outline in R's xy
  // |hull[k + 1] - hull[k]| per edge, set by find_table_plane (inside() computes them when
  // this is not the hull's size): inside() runs for every point over the table.
  std::vector<double> edge_length;

  double height_at(const Eigen::Vector2d& xy) const { return coeff.x() * xy.x() + coeff.y() * xy.y() + coeff.z(); }
  double table_z() const { return coeff.z(); }
  // Within the hull, or outside it by at most `margin` (m) across each edge.
  bool inside(const Eigen::Vector2d& xy, double margin = 0) const;
};

// Finds the table among points in R (non-finite points must be removed before).
TablePlane find_table_plane(const std::vector<Eigen::Vector3f>& points_R, const TablePlaneOptions& options);

// The narrowest width of a convex polygon (the least, over its edges, of the farthest
// vertex's distance from the edge's line).
double hull_width(const std::vector<Eigen::Vector2d>& hull);

// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

}  // namespace perspecta::objects
