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
  band_.assign(px_.size(), kNone);
  for (int l = 0; l < kLevels; ++l) {
    const int size = 1 << block_shift(l);
    blocks_w_[l] = (width_ + size - 1) / size;
    blocks_h_[l] = (height_ + size - 1) / size;
    blocks_[l].assign(std::size_t(blocks_w_[l]) * std::size_t(blocks_h_[l]), Tile{kNone, 0.0f, true});
  }
}

void RangeImage::build(const Eigen::Vector3f* points, std::size_t count, const Eigen::Isometry3d& T_K_cloud) {
  std::fill(px_.begin(), px_.end(), Pixel{kNone, 0.0f});
  std::fill(band_.begin(), band_.end(), kNone);
  std::size_t filled = 0;   // a local: the member's increments would be stores per point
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
    float &d = px_[at].depth, &b = px_[at].back, &bd = band_[at];
    const float x = p.x();
    // The span's update without branches (the point's side of the nearest is noise: a
    // branch on it mispredicts about every other point). The new nearest n = min(d, x);
    // the new back is the farthest of {back, nearest, x} within band(n) of n. This is the
    // sequential rule exactly: a first point (d = kNone, b = 0) gives n = b = x; a nearer
    // one keeps b if b - x <= band(x), else d if d - x <= band(x), else x; a farther one
    // gives max(b, x) if x - d <= band(d), else b (b - d <= band(d) holds by construction,
    // with the same float expression). band(d) is kept beside the pixel (band_, set with
    // d): the chain from one point of a pixel to the next is then a few selects, not the
    // band's products (consecutive points often share a pixel; the demo frame's level-1
    // step under load: 2.82 ms with the products here, 2.58 ms with band_).
    filled += d == kNone;
    // band(n) = min(band(x), band(d)): the band's float expression is monotonic in the
    // depth (bd is infinite while the pixel has no point).
    const float n = std::min(x, d);
    const float band = std::min(bc + bq * x * x, bd);
    const float keep_x = x - n <= band ? x : 0.0f;
    const float keep_d = d - n <= band ? d : 0.0f;   // d = kNone: inf - x > band
    const float keep_b = b - n <= band ? b : 0.0f;
    b = std::max(std::max(keep_x, keep_d), keep_b);
    d = n;
    bd = band;
  }
  // Single-pixel holes between two measured pixels (a cloud slightly sparser than the
  // pixels) take the farther neighbour: a hole is not a wall, and silhouettes do not grow.
  // (A pixel filled in a pass has measured neighbours along it, so no fill of that pass
  // depends on another: the passes are order-free, and written without branches.)
  const auto fill = [&](std::size_t i, std::size_t step) {
    float& d = px_[i].depth;
    const float a = px_[i - step].depth, b = px_[i + step].depth;
    const bool hole = d == kNone && a != kNone && b != kNone;
    d = hole ? std::max(a, b) : d;   // back stays 0: no point
    filled += hole;
  };
  const std::size_t W = std::size_t(width_);
  for (std::size_t v = 0; v < std::size_t(height_); ++v)
    for (std::size_t u = 1; u + 1 < W; ++u) fill(v * W + u, 1);
  for (std::size_t v = 1; v + 1 < std::size_t(height_); ++v)
    for (std::size_t u = 0; u < W; ++u) fill(v * W + u, W);
  filled_ = filled;
  // The blocks' bounds: the finest level from the pixels (four at a time along a row, in
  // registers), each coarser one from the 16 blocks of the next finer.
  constexpr int kFine = kLevels - 1, kFineShift = block_shift(kFine), kFineSize = 1 << kFineShift;
  std::vector<Tile>& fine = blocks_[kFine];
  std::fill(fine.begin(), fine.end(), Tile{kNone, 0.0f, false});
  const int fw = blocks_w_[kFine];
  for (int v = 0; v < height_; ++v) {
    const Pixel* row = &px_[std::size_t(v) * W];
    Tile* blocks = &fine[std::size_t(v >> kFineShift) * std::size_t(fw)];
    for (int b = 0; b < fw; ++b) {
      float nearest = kNone, farthest = 0.0f;
      bool holes = false;
      for (int u = b * kFineSize, u1 = std::min(width_, u + kFineSize); u < u1; ++u) {
        const float d = row[u].depth;
        const bool none = d == kNone;
        holes = holes || none;
        nearest = std::min(nearest, d);   // kNone is infinite: no change
        farthest = std::max(farthest, none ? 0.0f : std::max(d, row[u].back));
      }
      Tile& t = blocks[b];
      t.holes = t.holes || holes;
      t.nearest = std::min(t.nearest, nearest);
      t.farthest = std::max(t.farthest, farthest);
    }
  }
  for (int l = kFine - 1; l >= 0; --l) {
    std::vector<Tile>& coarse = blocks_[l];
    std::fill(coarse.begin(), coarse.end(), Tile{kNone, 0.0f, false});
    const int per = block_shift(l) - block_shift(l + 1);
    for (int bv = 0; bv < blocks_h_[l + 1]; ++bv)
      for (int bu = 0; bu < blocks_w_[l + 1]; ++bu) {
        const Tile& c = blocks_[l + 1][std::size_t(bv) * std::size_t(blocks_w_[l + 1]) + std::size_t(bu)];
        Tile& t = coarse[std::size_t(bv >> per) * std::size_t(blocks_w_[l]) + std::size_t(bu >> per)];
        t.holes = t.holes || c.holes;
        t.nearest = std::min(t.nearest, c.nearest);
        t.farthest = std::max(t.farthest, c.farthest);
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
