// Connected components of points on a voxel grid: points in 26-adjacent voxels of size
// `leaf_m` belong to one cluster. Deviation from PCL's Euclidean clustering (a k-d tree
// radius search per point, most of objects.tabletop's 0.7 s): two points within leaf_m
// always join, points farther than 2 sqrt(3) leaf_m apart never join directly. With
// `point_gap`, neighbouring voxels join only when two of their points are within leaf_m
// (PCL's rule between voxels; within one voxel points always join): objects standing a
// gap of more than leaf_m apart stay apart.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace perspecta::objects {

// Indices into `points` per cluster of at least `min_points` points, in order of each
// cluster's first point. Non-finite points are ignored.
std::vector<std::vector<int>> voxel_clusters(const std::vector<Eigen::Vector3f>& points, double leaf_m,
                                             int min_points, bool point_gap = false);

}  // namespace perspecta::objects
