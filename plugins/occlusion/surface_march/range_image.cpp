#include "perspecta/occlusion/range_image.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "perspecta/errors.hpp"

namespace perspecta::occlusion {

RangeImage::RangeImage(const RangeImageParams& p) : p_(p) {
  if (!(p.pixel_rad >= 1e-4 && p.pixel_rad <= 0.05))
    throw InvalidInput("range image: pixel_rad must be 1e-4 to 0.05 rad, got " + std::to_string(p.pixel_rad));
  if (!(p.half_fov_h_rad > 0.01 && p.half_fov_h_rad < 1.5 && p.half_fov_v_rad > 0.01 && p.half_fov_v_rad < 1.5))
    throw InvalidInput("range image: half fields of view must be 0.01 to 1.5 rad");
  if (!(p.near_m > 0 && p.near_m < 10))
    throw InvalidInput("range image: near_m must be > 0 and < 10 m, got " + std::to_string(p.near_m));
  if (!(p.band_const_m >= 0 && p.band_const_m <= 1 && p.band_quad_per_m >= 0 && p.band_quad_per_m <= 1))
    throw InvalidInput("range image: band_const_m and band_quad_per_m must be 0 to 1, got " +
                       std::to_string(p.band_const_m) + " and " + std::to_string(p.band_quad_per_m));
  f_ = 1.0 / p.pixel_rad;
  width_ = 2 * int(std::ceil(f_ * std::tan(p.half_fov_h_rad)));
  height_ = 2 * int(std::ceil(f_ * std::tan(p.half_fov_v_rad)));
  cx_ = width_ / 2.0;
  cy_ = height_ / 2.0;
  px_.assign(std::size_t(width_) * std::size_t(height_), Pixel{kNone, 0.0f});
  tiles_w_ = (width_ + kTile - 1) / kTile;
  tiles_h_ = (height_ + kTile - 1) / kTile;
  tiles_.assign(std::size_t(tiles_w_) * std::size_t(tiles_h_), Tile{0.0f, 0.0f});
}

void RangeImage::build(const Eigen::Vector3f* points, std::size_t count, const Eigen::Isometry3d& T_K_cloud) {
  std::fill(px_.begin(), px_.end(), Pixel{kNone, 0.0f});
  filled_ = 0;
  const float bc = float(p_.band_const_m), bq = float(p_.band_quad_per_m);
  const bool identity = T_K_cloud.matrix().isIdentity(0.0);
  const Eigen::Matrix3f R = T_K_cloud.linear().cast<float>();
  const Eigen::Vector3f t = T_K_cloud.translation().cast<float>();
  const float f = float(f_), cx = float(cx_), cy = float(cy_), near = float(p_.near_m);
  const float w = float(width_), h = float(height_);
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3f p = identity ? points[i] : Eigen::Vector3f(R * points[i] + t);
    if (!(p.x() > near && p.x() <= std::numeric_limits<float>::max())) continue;   // NaN fails too
    const float inv = 1.0f / p.x();
    // Pixel (u, v) covers [u, u + 1) x [v, v + 1): u = cx - f y / x (y left), v = cy - f z / x.
    // A non-finite y or z gives a non-finite u or v, which fails the bounds.
    const float u = cx - f * p.y() * inv, v = cy - f * p.z() * inv;
    if (!(u >= 0.0f && u < w && v >= 0.0f && v < h)) continue;
    const std::size_t at = std::size_t(v) * std::size_t(width_) + std::size_t(u);
    float &d = px_[at].depth, &b = px_[at].back;
    const float x = p.x();
    if (d == kNone) {
      ++filled_;
      d = b = x;
    } else if (x < d) {
      // A nearer point: the span keeps what lies within its band.
      const float band = bc + bq * x * x;
      b = b - x <= band ? b : d - x <= band ? d : x;
      d = x;
    } else if (x - d <= bc + bq * d * d) {
      b = std::max(b, x);
    }
  }
  // Single-pixel holes between two measured pixels (a cloud slightly sparser than the
  // pixels) take the farther neighbour: a hole is not a wall, and silhouettes do not grow.
  const auto fill = [&](std::size_t i, std::size_t step) {
    float& d = px_[i].depth;
    const float a = px_[i - step].depth, b = px_[i + step].depth;
    if (d == kNone && a != kNone && b != kNone) d = std::max(a, b), ++filled_;   // back stays kNone: no point
  };
  const std::size_t W = std::size_t(width_);
  for (std::size_t v = 0; v < std::size_t(height_); ++v)
    for (std::size_t u = 1; u + 1 < W; ++u) fill(v * W + u, 1);
  for (std::size_t v = 1; v + 1 < std::size_t(height_); ++v)
    for (std::size_t u = 0; u < W; ++u) fill(v * W + u, W);
  // The tiles' nearest and farthest depth; a pixel without a measurement makes the
  // nearest 0 (kNone is infinite: the farthest is then infinite too).
  std::fill(tiles_.begin(), tiles_.end(), Tile{kNone, 0.0f});
  for (int v = 0; v < height_; ++v) {
    const Pixel* row = &px_[std::size_t(v) * W];
    Tile* tiles = &tiles_[std::size_t(v >> kTileShift) * std::size_t(tiles_w_)];
    for (int u = 0; u < width_; ++u) {
      Tile& t = tiles[u >> kTileShift];
      const float d = row[u].depth;
      t.nearest = d == kNone ? 0.0f : std::min(t.nearest, d);
      t.farthest = std::max(t.farthest, d);
    }
  }
}

RangeImage::Local RangeImage::local(int u, int v, int r, float band) const {
  Local l;
  const float d0 = depth(u, v);
  if (d0 == kNone) return l;
  // The edge: a pixel without a measurement or a farther surface among the 8 neighbours
  // (the pixel is on the rim of a nearer surface, where a solid's thickness tapers).
  l.edge = u < 1 || v < 1 || u + 1 >= width_ || v + 1 >= height_;
  const int u0 = std::max(0, u - r), u1 = std::min(width_ - 1, u + r);
  const int v0 = std::max(0, v - r), v1 = std::min(height_ - 1, v + r);
  float sum = 0.0f;
  int n = 0;
  for (int vv = v0; vv <= v1; ++vv) {
    const Pixel* row = &px_[std::size_t(vv) * std::size_t(width_)];
    const bool near_v = std::abs(vv - v) <= 1;
    for (int uu = u0; uu <= u1; ++uu) {
      const float d = row[uu].depth;
      if (std::abs(d - d0) <= band) sum += d, ++n;   // kNone (infinite) is never within the band
      else if (near_v && std::abs(uu - u) <= 1 && d > d0) l.edge = true;
    }
  }
  if (r == 0 && !l.edge)
    for (int vv = v - 1; vv <= v + 1; ++vv)
      for (int uu = u - 1; uu <= u + 1; ++uu) l.edge = l.edge || depth(uu, vv) > d0 + band;
  l.depth = sum / float(n);   // n >= 1: the pixel itself
  return l;
}

}  // namespace perspecta::occlusion
