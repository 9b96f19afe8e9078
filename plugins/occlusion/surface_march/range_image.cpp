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
  depth_.assign(std::size_t(width_) * std::size_t(height_), kNone);
  back_.assign(depth_.size(), 0.0f);
  measured_.assign(depth_.size(), 0);
  band_.assign(depth_.size(), kNone);
  row_.assign(std::size_t(width_), kNone);
  columns_.assign(3 * std::size_t(width_), 0.0f);
  for (int l = 0; l < kLevels; ++l) {
    const int size = 1 << block_shift(l);
    blocks_w_[l] = (width_ + size - 1) / size;
    blocks_h_[l] = (height_ + size - 1) / size;
    blocks_[l].assign(std::size_t(blocks_w_[l]) * std::size_t(blocks_h_[l]), Tile{kNone, 0.0f, true});
    limits_[l].assign(blocks_[l].size(), Limits{0.0, 0.0});
  }
}

void RangeImage::build(const Eigen::Vector3f* points, std::size_t count, const Eigen::Isometry3d& T_K_cloud) {
  std::fill(depth_.begin(), depth_.end(), kNone);
  std::fill(back_.begin(), back_.end(), 0.0f);
  std::fill(band_.begin(), band_.end(), kNone);
  const float bc = float(p_.band_const_m), bq = float(p_.band_quad_per_m);
  const bool identity = T_K_cloud.matrix().isIdentity(0.0);
  const Eigen::Matrix3f R = T_K_cloud.linear().cast<float>();
  const Eigen::Vector3f t = T_K_cloud.translation().cast<float>();
  const float f = float(f_), cx = float(cx_), cy = float(cy_), near = float(p_.near_m);
  const float w = float(width_), h = float(height_);
  const int W = width_;
  float* const depth = depth_.data();
  float* const back = back_.data();
  float* const bands = band_.data();
  // The points in chunks: first each point's pixel (or -1: not represented) and depth, over
  // coordinates laid out one array each so that four points are projected at once; then
  // the spans' updates in the points' order (consecutive points often share a pixel).
  constexpr std::size_t kChunk = 256;
  float xs[kChunk], ys[kChunk], zs[kChunk];
  int index[kChunk];
  for (std::size_t c0 = 0; c0 < count; c0 += kChunk) {
    const std::size_t m = std::min(kChunk, count - c0);
    const Eigen::Vector3f* q = points + c0;
    if (identity) {
      for (std::size_t i = 0; i < m; ++i) xs[i] = q[i].x(), ys[i] = q[i].y(), zs[i] = q[i].z();
    } else {
      for (std::size_t i = 0; i < m; ++i) {
        const Eigen::Vector3f p = R * q[i] + t;
        xs[i] = p.x(), ys[i] = p.y(), zs[i] = p.z();
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      const float x = xs[i];
      const float inv = 1.0f / x;
      // Pixel (u, v) covers [u, u + 1) x [v, v + 1): u = cx - f y / x (y left), v = cy - f z / x.
      // Points nearer than near_m or non-finite (NaN fails every comparison; a non-finite y
      // or z gives a non-finite u or v) and points outside the image are not represented.
      const float u = cx - f * ys[i] * inv, v = cy - f * zs[i] * inv;
      const bool in = (x > near) & (x <= std::numeric_limits<float>::max()) & (u >= 0.0f) & (u < w) & (v >= 0.0f) &
                      (v < h);
      const int iu = int(in ? u : 0.0f), iv = int(in ? v : 0.0f);   // converted only where defined
      index[i] = in ? iv * W + iu : -1;
    }
    for (std::size_t i = 0; i < m; ++i) {
      if (index[i] < 0) continue;
      const std::size_t at = std::size_t(index[i]);
      float &d = depth[at], &b = back[at], &bd = bands[at];
      const float x = xs[i];
      // The span's update without branches (the point's side of the nearest is noise: a
      // branch on it mispredicts about every other point). The new nearest n = min(d, x);
      // the new back is the farthest of {back, nearest, x} within band(n) of n. This is the
      // sequential rule exactly: a first point (d = kNone, b = 0) gives n = b = x; a nearer
      // one keeps b if b - x <= band(x), else d if d - x <= band(x), else x; a farther one
      // gives max(b, x) if x - d <= band(d), else b (b - d <= band(d) holds by construction,
      // with the same float expression). Of x and d, the nearer is n (kept: the band is not
      // negative), the farther is kept when within the band of n (else n stands for it: n
      // is positive, a discarded back 0). band(d) is kept beside the pixel (band_, set with
      // d): the chain from one point of a pixel to the next is then a few selects, not the
      // band's products (the demo frame's level-1 step under load: 2.82 ms with the
      // products here, 2.58 ms with band_).
      // band(n) = min(band(x), band(d)): the band's float expression is monotonic in the
      // depth (bd is infinite while the pixel has no point).
      const float n = std::min(x, d), far = std::max(x, d);
      const float band = std::min(bc + bq * x * x, bd);
      const float keep_far = far - n <= band ? far : n;   // d = kNone: inf - x > band
      const float keep_b = b - n <= band ? b : 0.0f;
      b = std::max(keep_far, keep_b);
      d = n;
      bd = band;
    }
  }
  // Single-pixel holes between two measured pixels (a cloud slightly sparser than the
  // pixels) take the farther neighbour: a hole is not a wall, and silhouettes do not grow.
  // (A pixel filled in a pass has measured neighbours along it, so no fill of that pass
  // depends on another: the passes are order-free. Along a row the fills read a copy of
  // the row, across rows the rows above and below; both run four pixels at a time.)
  const std::size_t Wz = std::size_t(W);
  const auto fill = [](float d, float a, float b) {
    const bool hole = (d == kNone) & (a != kNone) & (b != kNone);
    return hole ? std::max(a, b) : d;   // back stays 0: no point
  };
  float* const row = row_.data();
  for (std::size_t v = 0; v < std::size_t(height_); ++v) {
    float* const r = depth + v * Wz;
    std::copy(r, r + Wz, row);
    for (std::size_t u = 1; u + 1 < Wz; ++u) r[u] = fill(row[u], row[u - 1], row[u + 1]);
  }
  for (std::size_t v = 1; v + 1 < std::size_t(height_); ++v) {
    float* const r = depth + v * Wz;
    const float* const above = r - Wz;
    const float* const below = r + Wz;
    for (std::size_t u = 0; u < Wz; ++u) r[u] = fill(r[u], above[u], below[u]);
  }
  // The blocks' bounds: the finest level from the pixels (per column over a block's rows,
  // four columns at a time, then per block over its columns), each coarser one from the 16
  // blocks of the next finer; the pixels with a measurement counted on the way.
  constexpr int kFine = kLevels - 1, kFineShift = block_shift(kFine), kFineSize = 1 << kFineShift;
  std::vector<Tile>& fine = blocks_[kFine];
  const int fw = blocks_w_[kFine];
  // Per column of the current block row: nearest depth, farthest depth or back, and the
  // number of pixels without a measurement.
  float* const col_near = columns_.data();
  float* const col_far = col_near + Wz;
  float* const col_holes = col_far + Wz;
  std::size_t holes_total = 0;
  for (int bv = 0; bv < blocks_h_[kFine]; ++bv) {
    std::fill(col_near, col_near + Wz, kNone);
    std::fill(col_far, col_far + Wz, 0.0f);
    std::fill(col_holes, col_holes + Wz, 0.0f);
    for (int v = bv * kFineSize, v1 = std::min(height_, v + kFineSize); v < v1; ++v) {
      const float* const rd = depth + std::size_t(v) * Wz;
      const float* const rb = back + std::size_t(v) * Wz;
      std::uint8_t* const rm = measured_.data() + std::size_t(v) * Wz;
      for (std::size_t u = 0; u < Wz; ++u) rm[u] = rd[u] != kNone;
      for (std::size_t u = 0; u < Wz; ++u) {
        // All read, selects on values: no branch in the loop. kNone is infinite: no
        // change to the nearest.
        const float d = rd[u], b = rb[u], cn = col_near[u], cf = col_far[u];
        const bool none = d == kNone;
        const float reach = none ? 0.0f : (d < b ? b : d);
        col_near[u] = d < cn ? d : cn;
        col_far[u] = cf < reach ? reach : cf;
        col_holes[u] += none ? 1.0f : 0.0f;
      }
    }
    Tile* const blocks = &fine[std::size_t(bv) * std::size_t(fw)];
    for (int b = 0; b < fw; ++b) {
      Tile t{kNone, 0.0f, false};
      float holes = 0.0f;
      for (int u = b * kFineSize, u1 = std::min(width_, u + kFineSize); u < u1; ++u) {
        t.nearest = std::min(t.nearest, col_near[u]);
        t.farthest = std::max(t.farthest, col_far[u]);
        holes += col_holes[u];
      }
      t.holes = holes > 0.0f;
      holes_total += std::size_t(holes);
      blocks[b] = t;
    }
  }
  const std::size_t filled = depth_.size() - holes_total;
  filled_ = filled;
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
  const double bcd = p_.band_const_m, bqd = p_.band_quad_per_m;
  for (int l = 0; l < kLevels; ++l)
    for (std::size_t i = 0; i < blocks_[l].size(); ++i) {
      const double n = blocks_[l][i].nearest, fa = blocks_[l][i].farthest;
      limits_[l][i] = Limits{std::min(n - noise_band(bcd, bqd, n), fa - noise_band(bcd, bqd, fa)), fa + noise_band(bcd, bqd, fa)};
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
    const float* row = &depth_[std::size_t(vv) * std::size_t(width_)];
    const bool near_v = std::abs(vv - v) <= 1;
    for (int uu = u0; uu <= u1; ++uu) {
      const float d = row[uu];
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
