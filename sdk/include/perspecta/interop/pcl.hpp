// Optional PCL interop for plugins that use the Point Cloud Library (include only there:
// the SDK itself does not depend on PCL).
//
//   auto in = perspecta::interop::to_pcl(cloud);               // pcl::PointCloud<pcl::PointXYZ>::Ptr
//   pcl::VoxelGrid<pcl::PointXYZ> grid;  grid.setInputCloud(in);  ...  grid.filter(out);
//   perspecta::PointCloud thinned = perspecta::interop::from_pcl(out, cloud);
//
// Unlike interop/opencv.hpp these are copies, not views: a pcl::PointCloud owns its points in
// an aligned std::vector of 16-byte points (x, y, z and padding), while a perspecta::PointCloud
// holds packed 12-byte Eigen::Vector3f, so no pcl::PointCloud can share the SDK's memory. Each
// direction is one pass over the points; the shape (organised width x height, NaN points) is kept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "perspecta/errors.hpp"
#include "perspecta/messages/point_cloud.hpp"

namespace perspecta::interop {

namespace detail {
template <class P, class = void>
struct has_rgb : std::false_type {};
template <class P>
struct has_rgb<P, std::void_t<decltype(std::declval<P&>().r), decltype(std::declval<P&>().g),
                              decltype(std::declval<P&>().b)>> : std::true_type {};
}  // namespace detail

// The cloud in PCL's layout (any PCL point type with x, y, z; colour types such as
// pcl::PointXYZRGB also get the cloud's BGR colours, which it must have). An organised cloud
// stays organised (width x height); is_dense is true when every point is finite;
// header.frame_id is the cloud's frame and header.seq its index. Throws InvalidInput when
// an organised cloud's width x height is not its number of points.
template <class PointT = pcl::PointXYZ>
typename pcl::PointCloud<PointT>::Ptr to_pcl(const PointCloud& cloud) {
  const std::size_t n = cloud.points.size();
  if (cloud.organized() && std::size_t(cloud.width) * std::size_t(cloud.height) != n)
    throw InvalidInput("interop::to_pcl: an organised cloud of " + std::to_string(cloud.width) + " x " +
                       std::to_string(cloud.height) + " has " + std::to_string(n) + " points");
  if constexpr (detail::has_rgb<PointT>::value) {
    if (!cloud.has_colors())
      throw InvalidInput("interop::to_pcl: a cloud of colour points needs one colour per point; this cloud has " +
                         std::to_string(cloud.colors.size()) + " colours for " + std::to_string(n) + " points");
  }
  typename pcl::PointCloud<PointT>::Ptr out(new pcl::PointCloud<PointT>);   // its own aligned operator new
  out->resize(n);
  bool dense = true;
  for (std::size_t k = 0; k < n; ++k) {
    PointT& p = (*out)[k];
    p.x = cloud.points[k].x();
    p.y = cloud.points[k].y();
    p.z = cloud.points[k].z();
    dense = dense && cloud.points[k].allFinite();
    if constexpr (detail::has_rgb<PointT>::value) {
      p.b = cloud.colors[k][0];
      p.g = cloud.colors[k][1];
      p.r = cloud.colors[k][2];
    }
  }
  out->width = cloud.organized() ? std::uint32_t(cloud.width) : std::uint32_t(n);
  out->height = cloud.organized() ? std::uint32_t(cloud.height) : 1u;
  out->is_dense = dense;
  out->header.frame_id = cloud.frame;
  out->header.seq = std::uint32_t(cloud.index);
  return out;
}

// A PCL cloud as a perspecta::PointCloud: points (and colours, for colour point types) from
// `in`, its width x height when organised (height > 1); the frame, index and T_R_K from
// `like`, the cloud it was made from.
template <class PointT>
PointCloud from_pcl(const pcl::PointCloud<PointT>& in, const PointCloud& like) {
  PointCloud out;
  out.index = like.index;
  out.frame = like.frame;
  out.T_R_K = like.T_R_K;
  out.points.reserve(in.size());
  for (const PointT& p : in.points) out.points.emplace_back(p.x, p.y, p.z);
  if constexpr (detail::has_rgb<PointT>::value) {
    out.colors.reserve(in.size());
    for (const PointT& p : in.points) out.colors.push_back({p.b, p.g, p.r});
  }
  const bool organised = in.height > 1 && std::size_t(in.width) * in.height == in.size();
  out.width = organised ? int(in.width) : int(in.size());
  out.height = organised ? int(in.height) : 1;
  return out;
}

}  // namespace perspecta::interop
