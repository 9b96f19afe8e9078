// Occupancy of a point cloud as a grid of cubic voxels of leaf size ξ (paper A, Eq. 7-8).
//
// A voxel's integer key is floor(p / ξ) (Eq. 8), in absolute coordinates of the cloud's
// frame, so grids built from different clouds share voxel boundaries (and agree with
// OctoMap's keys). Storage is two-level: a dense index of 8x8x8-voxel bricks over the
// cloud's bounding box, and a 512-bit mask per brick that holds at least one point. A
// 640x480 frame builds in about a millisecond, and memory grows with the observed surface
// (not the enclosed volume), which keeps accumulated maps of a room bounded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace perspecta::occlusion {

using VoxelKey = Eigen::Vector3i;

class VoxelGrid {
 public:
  // `leaf_m` is ξ. Points farther than `max_range_m` from the frame's origin are ignored
  // (a bound on memory for stray points); 0 disables the bound.
  explicit VoxelGrid(double leaf_m = 0.02, double max_range_m = 0.0);

  // Rebuilds the grid from points (metres). Non-finite points are ignored.
  void build(const Eigen::Vector3f* points, std::size_t count);
  void build(const std::vector<Eigen::Vector3f>& points) { build(points.data(), points.size()); }
  void clear();

  double leaf() const { return leaf_; }
  double max_range() const { return max_range_; }

  // Eq. 8: the voxel holding a point.
  VoxelKey key(const Eigen::Vector3d& p) const {
    return {floor_int(p.x() * inv_leaf_), floor_int(p.y() * inv_leaf_), floor_int(p.z() * inv_leaf_)};
  }
  // Centre of a voxel (Algorithm 1's VoxelTo3D).
  Eigen::Vector3d centre(const VoxelKey& k) const { return (k.cast<double>().array() + 0.5).matrix() * leaf_; }

  // True when the voxel holds at least one point of the cloud.
  bool occupied(const VoxelKey& k) const { return occupied(k.x(), k.y(), k.z()); }
  bool occupied(int x, int y, int z) const {
    const unsigned rx = unsigned(x - lo_.x()), ry = unsigned(y - lo_.y()), rz = unsigned(z - lo_.z());
    if (rx >= span_.x() || ry >= span_.y() || rz >= span_.z()) return false;  // also negatives
    const std::int32_t b = index_[(std::size_t(rz >> 3) * bricks_.y() + (ry >> 3)) * bricks_.x() + (rx >> 3)];
    if (b < 0) return false;
    const unsigned bit = (rx & 7u) | ((ry & 7u) << 3) | ((rz & 7u) << 6);
    return (masks_[std::size_t(b) * 8 + (bit >> 6)] >> (bit & 63u)) & 1u;
  }

  // Brick-level access for traversals. Bricks are 8x8x8 voxels; brick (0, 0, 0) starts at
  // min_key(). Returns the brick's number, or -1 when it is empty or outside the index.
  std::int32_t brick(int bx, int by, int bz) const {
    if (unsigned(bx) >= unsigned(bricks_.x()) || unsigned(by) >= unsigned(bricks_.y()) ||
        unsigned(bz) >= unsigned(bricks_.z()))
      return -1;
    return index_[(std::size_t(bz) * bricks_.y() + std::size_t(by)) * bricks_.x() + std::size_t(bx)];
  }
  // One bit per brick (set when it holds a point): small enough to stay in cache while a
  // traversal crosses empty space; false outside the index.
  bool brick_nonempty(int bx, int by, int bz) const {
    if (unsigned(bx) >= unsigned(bricks_.x()) || unsigned(by) >= unsigned(bricks_.y()) ||
        unsigned(bz) >= unsigned(bricks_.z()))
      return false;
    const std::size_t i = (std::size_t(bz) * bricks_.y() + std::size_t(by)) * bricks_.x() + std::size_t(bx);
    return (brick_bits_[i >> 6] >> (i & 63u)) & 1u;
  }
  // Coarser summaries for crossing empty space: one bit per cell of 2^shift voxels per
  // side (shift = kCoarseShifts[level]), set when any brick inside holds a point; cell
  // (0, 0, 0) starts at min_key(); false outside.
  static constexpr int kCoarseLevels = 3;
  static constexpr int kCoarseShifts[kCoarseLevels] = {4, 5, 6};   // 16^3, 32^3 and 64^3 voxels
  bool coarse_nonempty(int level, int cx, int cy, int cz) const {
    const Coarse& c = coarse_[level];
    if (unsigned(cx) >= unsigned(c.dims.x()) || unsigned(cy) >= unsigned(c.dims.y()) ||
        unsigned(cz) >= unsigned(c.dims.z()))
      return false;
    const std::size_t i = (std::size_t(cz) * c.dims.y() + std::size_t(cy)) * c.dims.x() + std::size_t(cx);
    return (c.bits[i >> 6] >> (i & 63u)) & 1u;
  }
  // The 512-bit mask of brick `b` (>= 0): bit (x & 7) | (y & 7) << 3 | (z & 7) << 6.
  const std::uint64_t* brick_mask(std::int32_t b) const { return masks_.data() + std::size_t(b) * 8; }

  bool empty() const { return occupied_ == 0; }
  std::size_t occupied_count() const { return occupied_; }
  std::size_t point_count() const { return points_used_; }
  // Inclusive key bounds of the occupied voxels (meaningless when empty()).
  VoxelKey min_key() const { return lo_; }
  VoxelKey max_key() const { return hi_; }
  // Bytes held by the index and the brick masks.
  std::size_t memory_bytes() const {
    return index_.capacity() * sizeof(std::int32_t) +
           (masks_.capacity() + brick_bits_.capacity() + coarse_[0].bits.capacity() + coarse_[1].bits.capacity() +
            coarse_[2].bits.capacity()) * 8;
  }

  // Visits every occupied voxel (for rendering and tests).
  template <class F>
  void for_each_occupied(F&& f) const {
    for (unsigned bz = 0; bz < unsigned(bricks_.z()); ++bz)
      for (unsigned by = 0; by < unsigned(bricks_.y()); ++by)
        for (unsigned bx = 0; bx < unsigned(bricks_.x()); ++bx) {
          const std::int32_t b = index_[(std::size_t(bz) * bricks_.y() + by) * bricks_.x() + bx];
          if (b < 0) continue;
          for (unsigned bit = 0; bit < 512; ++bit)
            if ((masks_[std::size_t(b) * 8 + (bit >> 6)] >> (bit & 63u)) & 1u)
              f(VoxelKey(lo_.x() + int(bx * 8 + (bit & 7u)), lo_.y() + int(by * 8 + ((bit >> 3) & 7u)),
                         lo_.z() + int(bz * 8 + (bit >> 6))));
        }
  }

 private:
  static int floor_int(double v) {
    const int i = int(v);
    return i - (double(i) > v);
  }

  double leaf_, inv_leaf_, max_range_;
  VoxelKey lo_{0, 0, 0}, hi_{-1, -1, -1};
  Eigen::Matrix<unsigned, 3, 1> span_{0, 0, 0};   // voxels per axis covered by the index
  Eigen::Vector3i bricks_{0, 0, 0};                // bricks per axis
  std::vector<std::int32_t> index_;                // brick number or -1
  std::vector<std::uint64_t> masks_;               // 8 words per brick
  std::vector<std::uint64_t> brick_bits_;          // one bit per brick of the index
  struct Coarse {
    Eigen::Vector3i dims{0, 0, 0};
    std::vector<std::uint64_t> bits;
  };
  Coarse coarse_[kCoarseLevels];
  std::size_t occupied_ = 0, points_used_ = 0;
  std::vector<VoxelKey> keys_;   // scratch of build(), kept to avoid reallocating per frame
};

}  // namespace perspecta::occlusion
