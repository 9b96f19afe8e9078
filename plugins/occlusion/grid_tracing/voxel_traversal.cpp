#include "perspecta/occlusion/voxel_traversal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perspecta::occlusion {

namespace {
// 21 bits per axis, offset to non-negative: keys within +-2^20 voxels.
std::int64_t pack(const VoxelKey& k) {
  return (std::int64_t(k.x() + (1 << 20)) << 42) | (std::int64_t(k.y() + (1 << 20)) << 21) |
         std::int64_t(k.z() + (1 << 20));
}
}  // namespace

namespace {
VoxelKey key_of(const Eigen::Vector3d& p, double inv_leaf) {
  return VoxelKey(int(std::floor(p.x() * inv_leaf)), int(std::floor(p.y() * inv_leaf)), int(std::floor(p.z() * inv_leaf)));
}
}  // namespace

TargetVoxels::TargetVoxels(const VoxelGrid& grid, const Eigen::Vector3d& centre, double radius,
                           const Eigen::Vector3d& up, double support_layer_m) {
  if (!(radius > 0) || !centre.allFinite() || radius / grid.leaf() > 200 || grid.empty()) return;
  // The occupied voxels of the sphere's box, read brick by brick (empty bricks skipped).
  const double inv = 1.0 / grid.leaf();
  const VoxelKey lo = key_of(centre - Eigen::Vector3d::Constant(radius), inv);
  const VoxelKey hi = key_of(centre + Eigen::Vector3d::Constant(radius), inv);
  const VoxelKey g0 = grid.min_key();
  std::vector<VoxelKey> occupied;
  const VoxelKey b0 = (lo - g0).unaryExpr([](int v) { return v >> 3; });
  const VoxelKey b1 = (hi - g0).unaryExpr([](int v) { return v >> 3; });
  for (int bz = b0.z(); bz <= b1.z(); ++bz)
    for (int by = b0.y(); by <= b1.y(); ++by)
      for (int bx = b0.x(); bx <= b1.x(); ++bx) {
        if (!grid.brick_nonempty(bx, by, bz)) continue;
        const std::uint64_t* m = grid.brick_mask(grid.brick(bx, by, bz));
        for (int w = 0; w < 8; ++w)
          for (std::uint64_t bits = m[w]; bits; bits &= bits - 1) {
            const int bit = __builtin_ctzll(bits) + 64 * w;
            const VoxelKey k(g0.x() + bx * 8 + (bit & 7), g0.y() + by * 8 + ((bit >> 3) & 7), g0.z() + bz * 8 + (bit >> 6));
            if ((k.array() >= lo.array()).all() && (k.array() <= hi.array()).all()) occupied.push_back(k);
          }
      }
  compute(occupied, grid.leaf(), centre, radius, up, support_layer_m);
}

TargetVoxels::TargetVoxels(const Occupied& occupied, double leaf, const Eigen::Vector3d& centre, double radius,
                           const Eigen::Vector3d& up, double support_layer_m) {
  if (!(radius > 0) || !centre.allFinite() || radius / leaf > 200) return;
  const double inv = 1.0 / leaf;
  const VoxelKey lo = key_of(centre - Eigen::Vector3d::Constant(radius), inv);
  const VoxelKey hi = key_of(centre + Eigen::Vector3d::Constant(radius), inv);
  std::vector<VoxelKey> in_box;
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z)
        if (occupied(VoxelKey(x, y, z))) in_box.emplace_back(x, y, z);
  compute(in_box, leaf, centre, radius, up, support_layer_m);
}

void TargetVoxels::compute(const std::vector<VoxelKey>& occupied, double leaf, const Eigen::Vector3d& centre,
                           double radius, const Eigen::Vector3d& up, double support_layer_m) {
  keys_.clear();
  const auto centre_of = [leaf](const VoxelKey& k) { return ((k.cast<double>().array() + 0.5) * leaf).matrix(); };
  const double r2 = radius * radius;
  // Occupied voxels inside the sphere, the distance of the nearest, the lowest height.
  std::vector<std::pair<double, VoxelKey>> inside;
  double nearest = std::numeric_limits<double>::infinity();
  double lowest = std::numeric_limits<double>::infinity();
  const bool has_up = up.squaredNorm() > 0;
  const Eigen::Vector3d u = has_up ? up.normalized() : Eigen::Vector3d::Zero();
  for (const VoxelKey& k : occupied) {
    const double d2 = (centre_of(k) - centre).squaredNorm();
    if (d2 > r2) continue;
    inside.emplace_back(d2, k);
    nearest = std::min(nearest, d2);
    if (has_up) lowest = std::min(lowest, u.dot(centre_of(k)));
  }
  if (inside.empty()) return;
  const double support_top = lowest + std::max(support_layer_m, 2 * leaf);
  const auto is_support = [&](const VoxelKey& k) { return has_up && u.dot(centre_of(k)) < support_top; };
  // A dense map of the sphere's box: 0 free, 1 occupied inside the sphere, 2 taken.
  VoxelKey lo = inside.front().second, hi = lo;
  for (const auto& [d2, k] : inside) lo = lo.cwiseMin(k), hi = hi.cwiseMax(k);
  const VoxelKey dims = hi - lo + VoxelKey::Ones();
  std::vector<std::uint8_t> state(std::size_t(dims.x()) * dims.y() * dims.z(), 0);
  const auto cell = [&](const VoxelKey& k) -> std::uint8_t* {
    const VoxelKey r = k - lo;
    if ((r.array() < 0).any() || (r.array() >= dims.array()).any()) return nullptr;
    return &state[(std::size_t(r.z()) * dims.y() + std::size_t(r.y())) * dims.x() + std::size_t(r.x())];
  };
  for (const auto& [d2, k] : inside) *cell(k) = 1;
  // Seeds: the voxels within one leaf of the nearest distance; then grow by 26-connectivity.
  const double seed_d = std::sqrt(nearest) + leaf;
  std::vector<VoxelKey> frontier;
  const auto take = [&](const VoxelKey& k) {
    std::uint8_t* c = cell(k);
    if (!c || *c != 1) return;
    *c = 2;
    frontier.push_back(k);
  };
  for (const auto& [d2, k] : inside)
    if (d2 <= seed_d * seed_d) take(k);
  while (!frontier.empty()) {
    const VoxelKey k = frontier.back();
    frontier.pop_back();
    if (is_support(k)) continue;   // joins the object, connects nothing
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (dx || dy || dz) take(VoxelKey(k.x() + dx, k.y() + dy, k.z() + dz));
  }
  for (const auto& [d2, k] : inside)
    if (*cell(k) == 2) keys_.push_back(pack(k));
  std::sort(keys_.begin(), keys_.end());
}

bool TargetVoxels::contains(const VoxelKey& k) const { return std::binary_search(keys_.begin(), keys_.end(), pack(k)); }

TraceResult trace_line(const VoxelGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       double target_radius, const TraceParams& params, const Eigen::Vector3d& up) {
  if (!std::isfinite(target_radius)) {
    TraceResult r;
    r.visible = false;
    r.end = from;
    return r;
  }
  const TargetVoxels own(grid, to, params.own_radius(target_radius), up, params.support_layer_m);
  return trace_line(grid, from, to, &own, params);
}

TraceResult trace_line(const VoxelGrid& grid, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const TargetVoxels* own, const TraceParams& params) {
  TraceResult r;
  if (!from.allFinite() || !to.allFinite()) {
    r.visible = false;
    r.end = from;
    return r;
  }
  const double xi = grid.leaf();
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  const double reach2 = params.delta_m * params.delta_m;
  const double clear2 = params.head_clearance_m * params.head_clearance_m;
  if (own && own->empty()) own = nullptr;

  VoxelKey v = grid.key(from);        // O_V: current voxel
  const VoxelKey target = grid.key(to);
  if (length == 0.0) {
    r.end = grid.centre(v);
    return r;
  }
  // Algorithm 1: direction, step, tMax (parameter of the next boundary), tDelta.
  const Eigen::Vector3d dir = d / length;
  int step[3];
  double t_max[3], t_delta[3], per_t[3];   // per_t: boundaries crossed per unit of t
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double c = (v[i] + 0.5) * xi;   // VoxelTo3D: voxel centre
    per_t[i] = std::abs(dir[i]) / xi;
    if (dir[i] < 0.0) {
      step[i] = -1;
      t_max[i] = (c - xi / 2 - from[i]) / dir[i];
      t_delta[i] = -xi / dir[i];
    } else if (dir[i] > 0.0) {
      step[i] = 1;
      t_max[i] = (c + xi / 2 - from[i]) / dir[i];
      t_delta[i] = xi / dir[i];
    } else {
      step[i] = 0;
      t_max[i] = inf;
      t_delta[i] = inf;
    }
  }
  // The segment crosses this many voxels (plus slack for floating-point drift): the walk
  // ends at the target's voxel at the latest.
  const std::int64_t total = std::int64_t(std::abs(target.x() - v.x())) + std::abs(target.y() - v.y()) +
                             std::abs(target.z() - v.z()) + 3;
  // Before t_near no voxel centre can lie within δ of the target (nor be its voxel): the
  // distance checks start there, and empty bricks may be crossed in one go until then.
  const double t_near = length - params.delta_m - 2.0 * xi;
  // The walk runs in coordinates relative to the grid's first brick.
  const VoxelKey lo = grid.min_key();
  int rel[3] = {v.x() - lo.x(), v.y() - lo.y(), v.z() - lo.z()};
  double t_cur = 0.0;   // where the ray entered the current voxel
  std::int64_t visited = 0;
  // Crosses the empty cell of side 2^shift voxels holding the current voxel, up to its
  // last voxel along the ray (or up to t_near): every boundary before the cell's exit
  // face is crossed at once.
  const auto skip = [&](int shift) {
    const int mask = (1 << shift) - 1;
    double t_exit = t_near;
    int n[3];
    for (int a = 0; a < 3; ++a) {
      const int in_cell = rel[a] & mask;
      n[a] = step[a] > 0 ? mask - in_cell : step[a] < 0 ? in_cell : 0;   // boundaries before the face
      if (step[a] != 0) t_exit = std::min(t_exit, t_max[a] + n[a] * t_delta[a]);
    }
    for (int a = 0; a < 3; ++a) {
      if (n[a] == 0 || !(t_max[a] < t_exit)) continue;
      const double x = (t_exit - t_max[a]) * per_t[a];   // > 0
      int k = int(x);
      k += double(k) < x;   // ceil without a libm call
      k = std::min(n[a], k);
      t_cur = std::max(t_cur, t_max[a] + (k - 1) * t_delta[a]);
      t_max[a] += k * t_delta[a];
      rel[a] += k * step[a];
      visited += k;
    }
  };
  // The 64 bits of a brick's mask covering the 4x4x4 sub-cell of an in-brick voxel: the
  // mask's word z holds the 8x8 slice z, bit x + 8 y.
  const auto subcell_empty = [](const std::uint64_t* m, int x, int y, int z) {
    const std::uint64_t rows = (y & 4) ? 0xFFFFFFFF00000000ull : 0x00000000FFFFFFFFull;
    const std::uint64_t cols = (x & 4) ? 0xF0F0F0F0F0F0F0F0ull : 0x0F0F0F0F0F0F0F0Full;
    const int z0 = z & 4;
    return ((m[z0] | m[z0 + 1] | m[z0 + 2] | m[z0 + 3]) & rows & cols) == 0;
  };
  while (visited <= total) {
    // Arithmetic shifts: the floor of negative coordinates too (outside the grid: empty).
    if (t_cur < t_near) {
      // Far from the target: cross empty space at the coarsest empty level.
      if (!grid.coarse_nonempty(2, rel[0] >> 6, rel[1] >> 6, rel[2] >> 6)) {
        skip(6);
      } else if (!grid.coarse_nonempty(1, rel[0] >> 5, rel[1] >> 5, rel[2] >> 5)) {
        skip(5);
      } else if (!grid.coarse_nonempty(0, rel[0] >> 4, rel[1] >> 4, rel[2] >> 4)) {
        skip(4);
      } else if (!grid.brick_nonempty(rel[0] >> 3, rel[1] >> 3, rel[2] >> 3)) {
        skip(3);
      } else {
        const std::uint64_t* m = grid.brick_mask(grid.brick(rel[0] >> 3, rel[1] >> 3, rel[2] >> 3));
        const int x = rel[0] & 7, y = rel[1] & 7, z = rel[2] & 7;
        if (subcell_empty(m, x, y, z)) {
          skip(2);
        } else if ((m[z] >> (x | (y << 3))) & 1u) {   // isOccluded
          const VoxelKey cur(rel[0] + lo.x(), rel[1] + lo.y(), rel[2] + lo.z());
          const Eigen::Vector3d c = grid.centre(cur);
          if ((c - from).squaredNorm() >= clear2) {   // not the person's own head
            r.end = c;
            r.steps = std::int32_t(visited + 1);
            r.visible = own && own->contains(cur);   // the object's own surface: reached
            return r;
          }
        }
      }
    } else {
      // Near the target: every voxel, as Algorithm 1 does.
      const VoxelKey cur(rel[0] + lo.x(), rel[1] + lo.y(), rel[2] + lo.z());
      const Eigen::Vector3d c = grid.centre(cur);
      if (cur == target || (c - to).squaredNorm() < reach2) {   // within δ: visible
        r.end = c;
        r.steps = std::int32_t(visited + 1);
        return r;
      }
      if (grid.occupied(cur) && (c - from).squaredNorm() >= clear2) {
        r.end = c;
        r.steps = std::int32_t(visited + 1);
        r.visible = own && own->contains(cur);
        return r;
      }
    }
    // Step along the axis whose boundary is nearest.
    const int a = (t_max[0] <= t_max[1] && t_max[0] <= t_max[2]) ? 0 : (t_max[1] <= t_max[2] ? 1 : 2);
    t_cur = t_max[a];
    t_max[a] += t_delta[a];
    rel[a] += step[a];
    ++visited;
  }
  r.end = grid.centre(VoxelKey(rel[0] + lo.x(), rel[1] + lo.y(), rel[2] + lo.z()));
  r.steps = std::int32_t(visited);
  return r;
}

}  // namespace perspecta::occlusion
