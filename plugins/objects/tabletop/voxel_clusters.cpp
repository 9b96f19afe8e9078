#include "perspecta/objects/voxel_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace perspecta::objects {

namespace {
constexpr std::int64_t kBias = 1 << 20;   // keys of +-10 km at 1 cm
std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return ((x + kBias) << 42) | ((y + kBias) << 21) | (z + kBias);
}
int find(std::vector<int>& parent, int a) {
  while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
  return a;
}
}  // namespace

std::vector<std::vector<int>> voxel_clusters(const std::vector<Eigen::Vector3f>& points, double leaf_m,
                                             int min_points, bool point_gap) {
  const double inv = 1.0 / leaf_m;
  // Occupied voxels, sorted by key (a flat index instead of a hash map).
  std::vector<std::pair<std::int64_t, int>> keyed;
  keyed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!p.allFinite()) continue;
    keyed.emplace_back(pack(std::int64_t(std::floor(p.x() * inv)), std::int64_t(std::floor(p.y() * inv)),
                            std::int64_t(std::floor(p.z() * inv))),
                       int(i));
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int64_t> cells;
  std::vector<int> cell_of(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (cells.empty() || cells.back() != keyed[k].first) cells.push_back(keyed[k].first);
    cell_of[k] = int(cells.size()) - 1;
  }
  std::vector<std::size_t> first(cells.size() + 1, keyed.size());   // cell c: keyed[first[c] .. first[c + 1])
  for (std::size_t k = keyed.size(); k-- > 0;) first[std::size_t(cell_of[k])] = k;
  const float gap2 = float(leaf_m * leaf_m);
  // Two neighbouring cells have a pair of points within leaf_m.
  auto touch = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = first[a]; i < first[a + 1]; ++i)
      for (std::size_t j = first[b]; j < first[b + 1]; ++j)
        if ((points[std::size_t(keyed[i].second)] - points[std::size_t(keyed[j].second)]).squaredNorm() <= gap2)
          return true;
    return false;
  };
  std::vector<int> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::int64_t key = cells[c];
    const std::int64_t x = (key >> 42) - kBias, y = ((key >> 21) & ((1 << 21) - 1)) - kBias,
                       z = (key & ((1 << 21) - 1)) - kBias;
    // The 13 neighbours with a larger key suffice (the others link back to this one).
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
          const std::int64_t n = pack(x + dx, y + dy, z + dz);
          auto it = std::lower_bound(cells.begin(), cells.end(), n);
          if (it == cells.end() || *it != n) continue;
          const int a = find(parent, int(c)), b = find(parent, int(it - cells.begin()));
          if (a == b || (point_gap && !touch(c, std::size_t(it - cells.begin())))) continue;
          parent[std::size_t(std::max(a, b))] = std::min(a, b);
        }
  }
  // Gather points per root, ordered by each cluster's first point index.
  std::vector<int> root_of_point(points.size(), -1);
  for (std::size_t k = 0; k < keyed.size(); ++k) root_of_point[std::size_t(keyed[k].second)] = find(parent, cell_of[k]);
  std::vector<int> slot(cells.size(), -1);
  std::vector<std::vector<int>> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int r = root_of_point[i];
    if (r < 0) continue;
    if (slot[std::size_t(r)] < 0) slot[std::size_t(r)] = int(out.size()), out.emplace_back();
    out[std::size_t(slot[std::size_t(r)])].push_back(int(i));
  }
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](const std::vector<int>& c) { return int(c.size()) < min_points; }),
            out.end());
  return out;
}

}  // namespace perspecta::objects
