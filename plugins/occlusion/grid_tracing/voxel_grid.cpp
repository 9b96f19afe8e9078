#include "perspecta/occlusion/voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "perspecta/errors.hpp"

namespace perspecta::occlusion {

namespace {
// Bricks the dense index may hold (4 bytes each): 256 MB. A cloud needing more spans
// kilometres at this leaf size: almost certainly stray points, reported as bad input.
constexpr std::size_t kMaxBricks = std::size_t(1) << 26;
// Keys must stay well inside int range.
constexpr double kMaxKey = double(1 << 29);
}  // namespace

VoxelGrid::VoxelGrid(double leaf_m, double max_range_m) : leaf_(leaf_m), max_range_(max_range_m) {
  if (!(leaf_m > 0.0) || !std::isfinite(leaf_m))
    throw InvalidInput("voxel grid: leaf size must be a positive number of metres, got " + std::to_string(leaf_m));
  if (!(max_range_m >= 0.0))
    throw InvalidInput("voxel grid: max_range_m must be >= 0, got " + std::to_string(max_range_m));
  inv_leaf_ = 1.0 / leaf_;
}

void VoxelGrid::clear() {
  lo_ = {0, 0, 0};
  hi_ = {-1, -1, -1};
  span_.setZero();
  bricks_.setZero();
  index_.clear();
  masks_.clear();
  brick_bits_.clear();
  for (Coarse& c : coarse_) {
    c.dims.setZero();
    c.bits.clear();
  }
  occupied_ = points_used_ = 0;
}

void VoxelGrid::build(const Eigen::Vector3f* points, std::size_t count) {
  clear();
  const bool bounded = max_range_ > 0;
  const float r2 = float(max_range_ * max_range_);
  const float lim = float(kMaxKey * leaf_);
  // Pass 1: the key of every usable point (Eq. 8) and their bounds.
  if (keys_.size() < count) keys_.resize(count);   // scratch, kept between frames
  VoxelKey* out = keys_.data();
  std::size_t m = 0, used = 0;
  int x0 = std::numeric_limits<int>::max(), y0 = x0, z0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1, z1 = x1;
  int lx = std::numeric_limits<int>::min(), ly = 0, lz = 0;
  const double inv = inv_leaf_;
  for (std::size_t i = 0; i < count; ++i) {
    const float x = points[i].x(), y = points[i].y(), z = points[i].z();
    // Written so that NaN fails: non-finite points are skipped.
    if (!(std::abs(x) < lim && std::abs(y) < lim && std::abs(z) < lim)) continue;
    if (bounded && !(x * x + y * y + z * z <= r2)) continue;
    ++used;
    const int kx = floor_int(x * inv), ky = floor_int(y * inv), kz = floor_int(z * inv);
    if (kx == lx && ky == ly && kz == lz) continue;   // neighbours in an organised cloud share voxels
    lx = kx, ly = ky, lz = kz;
    out[m++] = VoxelKey(kx, ky, kz);
    x0 = std::min(x0, kx), y0 = std::min(y0, ky), z0 = std::min(z0, kz);
    x1 = std::max(x1, kx), y1 = std::max(y1, ky), z1 = std::max(z1, kz);
  }
  const VoxelKey kmin(x0, y0, z0), kmax(x1, y1, z1);
  if (used == 0) return;
  lo_ = kmin;
  hi_ = kmax;
  const Eigen::Vector3i n = hi_ - lo_ + Eigen::Vector3i::Ones();
  bricks_ = (n + Eigen::Vector3i::Constant(7)) / 8;
  const std::size_t nb = std::size_t(bricks_.x()) * std::size_t(bricks_.y()) * std::size_t(bricks_.z());
  if (nb > kMaxBricks) {
    std::ostringstream msg;
    msg << "voxel grid: the cloud spans " << ((kmax - kmin).cast<double>() * leaf_).transpose()
        << " m, too large for a leaf of " << leaf_
        << " m; raise the leaf size or bound the cloud with max_range_m";
    clear();
    throw InvalidInput(msg.str());
  }
  span_ = (bricks_ * 8).cast<unsigned>();
  index_.assign(nb, -1);
  brick_bits_.assign((nb + 63) / 64, 0);
  for (int l = 0; l < kCoarseLevels; ++l) {
    const int per = 1 << (kCoarseShifts[l] - 3);   // bricks per cell side
    coarse_[l].dims = (bricks_ + Eigen::Vector3i::Constant(per - 1)) / per;
    coarse_[l].bits.assign((std::size_t(coarse_[l].dims.x()) * coarse_[l].dims.y() * coarse_[l].dims.z() + 63) / 64, 0);
  }
  masks_.reserve(std::min<std::size_t>(nb, m / 16 + 64) * 8);

  // Pass 2: set the bits.
  for (std::size_t i = 0; i < m; ++i) {
    const VoxelKey& k = out[i];
    const unsigned rx = unsigned(k.x() - lo_.x()), ry = unsigned(k.y() - lo_.y()), rz = unsigned(k.z() - lo_.z());
    const std::size_t bi = (std::size_t(rz >> 3) * bricks_.y() + (ry >> 3)) * bricks_.x() + (rx >> 3);
    std::int32_t& b = index_[bi];
    if (b < 0) {
      b = std::int32_t(masks_.size() / 8);
      masks_.resize(masks_.size() + 8, 0);
      brick_bits_[bi >> 6] |= std::uint64_t(1) << (bi & 63u);
      for (int l = 0; l < kCoarseLevels; ++l) {
        const int sh = kCoarseShifts[l];
        Coarse& c = coarse_[l];
        const std::size_t ci = (std::size_t(rz >> sh) * c.dims.y() + (ry >> sh)) * c.dims.x() + (rx >> sh);
        c.bits[ci >> 6] |= std::uint64_t(1) << (ci & 63u);
      }
    }
    const unsigned bit = (rx & 7u) | ((ry & 7u) << 3) | ((rz & 7u) << 6);
    masks_[std::size_t(b) * 8 + (bit >> 6)] |= std::uint64_t(1) << (bit & 63u);
  }
  points_used_ = used;
  for (std::uint64_t w : masks_) occupied_ += std::size_t(__builtin_popcountll(w));
}

}  // namespace perspecta::occlusion
