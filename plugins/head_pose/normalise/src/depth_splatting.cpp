#include "perspecta/head_pose/depth_splatting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perspecta::head_pose {

DepthSplatter::DepthSplatter(const Intrinsics& K, const SplatParams& sp)
    : depth_(K.width, K.height, std::numeric_limits<float>::infinity()),
      params_(sp),
      W_(K.width),
      H_(K.height),
      fx_(float(K.fx)),
      fy_(float(K.fy)),
      cx_(float(K.cx)),
      cy_(float(K.cy)),
      near_(float(sp.near_m)),
      max_px_(float(sp.max_splat_px)),
      footprint_(float(sp.footprint)) {}

DepthImage DepthSplatter::finish() {
  for (float& z : depth_.data)
    if (!std::isfinite(z)) z = 0.f;
  if (params_.fill_holes_px > 0) fill_small_holes(depth_, params_.fill_holes_px);
  return std::move(depth_);
}

DepthImage splat_depth(const std::vector<Eigen::Vector3f>& p, const std::vector<float>& range_src, const Intrinsics& K,
                       const SplatParams& sp) {
  DepthSplatter splatter(K, sp);
  const bool has_range = range_src.size() == p.size();
  for (std::size_t i = 0; i < p.size(); ++i) splatter.add(p[i], has_range ? range_src[i] : p[i].z());
  return splatter.finish();
}

DepthImage reproject_depth(const DepthImage& depth, const Intrinsics& K_src, const Eigen::Isometry3d& T_dst_src,
                           const Intrinsics& K_dst, SplatParams params) {
  std::vector<Eigen::Vector3f> pts;
  std::vector<float> ranges;
  const Eigen::Matrix3f R = T_dst_src.linear().cast<float>();
  const Eigen::Vector3f t = T_dst_src.translation().cast<float>();
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.at(u, v);
      if (!(d > 0.f) || !std::isfinite(d)) continue;
      const Eigen::Vector3f p = R * optical_to_body(K_src.unproject_optical(u, v, d)).cast<float>() + t;
      pts.emplace_back(-p.y(), -p.z(), p.x());
      ranges.push_back(d);
    }
  params.footprint = 1.0 / K_src.fx;
  return splat_depth(pts, ranges, K_dst, params);
}

void fill_small_holes(DepthImage& depth, int radius) {
  if (depth.empty() || radius < 1) return;
  const DepthImage src = depth;
  const int W = src.width, H = src.height;
  // Nearest valid pixel in each direction (index, or a sentinel farther than any radius):
  // left / right from running indices along each row, up / down along each column.
  constexpr int kNone = -(1 << 28);
  std::vector<int> right(std::size_t(W) * H), down(std::size_t(W) * H);
  for (int v = 0; v < H; ++v) {
    int next = 1 << 28;
    for (int u = W - 1; u >= 0; --u) {
      right[std::size_t(v) * W + u] = next;
      if (src.data[std::size_t(v) * W + u] > 0.f) next = u;
    }
  }
  std::vector<int> next_row(std::size_t(W), 1 << 28), last_row(std::size_t(W), kNone);
  for (int v = H - 1; v >= 0; --v)
    for (int u = 0; u < W; ++u) {
      down[std::size_t(v) * W + u] = next_row[std::size_t(u)];
      if (src.data[std::size_t(v) * W + u] > 0.f) next_row[std::size_t(u)] = v;
    }
  const auto agree = [](float a, float b) { return a > 0.f && b > 0.f && std::abs(a - b) < 0.05f * std::min(a, b); };
  for (int v = 0; v < H; ++v) {
    int left = kNone;
    for (int u = 0; u < W; ++u) {
      const std::size_t i = std::size_t(v) * W + u;
      if (src.data[i] > 0.f) {
        left = u;
        last_row[std::size_t(u)] = v;
        continue;
      }
      float best = 0.f;
      const int r = right[i], up = last_row[std::size_t(u)], dn = down[i];
      const float l = u - left <= radius ? src.data[std::size_t(v) * W + left] : 0.f;
      const float rr = r - u <= radius ? src.data[std::size_t(v) * W + r] : 0.f;
      if (agree(l, rr)) best = std::min(l, rr);
      const float t = v - up <= radius ? src.data[std::size_t(up) * W + u] : 0.f;
      const float b = dn - v <= radius ? src.data[std::size_t(dn) * W + u] : 0.f;
      if (agree(t, b)) best = best > 0.f ? std::min(best, std::min(t, b)) : std::min(t, b);
      if (best > 0.f) depth.data[i] = best;
    }
  }
}

}  // namespace perspecta::head_pose
