#include "perspecta/eval/matching.hpp"

#include <algorithm>

namespace perspecta::eval {

std::map<int, int> index_by_id(const std::vector<int>& ids) {
  std::map<int, int> m;
  for (std::size_t k = 0; k < ids.size(); ++k) m.emplace(ids[k], int(k));
  return m;
}

std::vector<int> nearest_pairs(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                               double radius) {
  struct Pair {
    double d;
    int a, b;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double d = (a[i] - b[k]).norm();
      if (d <= radius) pairs.push_back({d, int(i), int(k)});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
    return p.d < q.d || (p.d == q.d && (p.a < q.a || (p.a == q.a && p.b < q.b)));
  });
  std::vector<int> out(a.size(), -1);
  std::vector<bool> used(b.size(), false);
  for (const Pair& p : pairs)
    if (out[std::size_t(p.a)] < 0 && !used[std::size_t(p.b)]) {
      out[std::size_t(p.a)] = p.b;
      used[std::size_t(p.b)] = true;
    }
  return out;
}

std::vector<int> match_heads(const std::vector<int>& est_ids, const std::vector<Eigen::Vector3d>& est_noses,
                             const std::vector<int>& true_ids, const std::vector<Eigen::Vector3d>& true_noses,
                             const HeadMatching& matching) {
  if (matching.by_position()) {
    std::vector<int> out = nearest_pairs(est_noses, true_noses, matching.radius_m);
    out.resize(est_ids.size(), -1);
    return out;
  }
  const std::map<int, int> pos = index_by_id(true_ids);
  std::vector<int> out(est_ids.size(), -1);
  for (std::size_t k = 0; k < est_ids.size(); ++k) {
    auto it = pos.find(est_ids[k]);
    if (it != pos.end()) out[k] = it->second;
  }
  return out;
}

}  // namespace perspecta::eval
