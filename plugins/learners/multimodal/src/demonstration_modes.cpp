#include "perspecta/learning/demonstration_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include "perspecta/errors.hpp"
#include "perspecta/learning/phase_alignment.hpp"

namespace perspecta::learning {

namespace {

struct Merge {
  int a = 0, b = 0;
  double distance = 0.0;
};

// Average linkage (UPGMA): merge distances are non-decreasing.
std::vector<Merge> average_linkage(const Eigen::MatrixXd& dist, std::vector<std::vector<int>>& clusters) {
  const int K = int(dist.rows());
  clusters.clear();
  for (int k = 0; k < K; ++k) clusters.push_back({k});
  std::vector<Merge> merges;
  std::vector<bool> alive(std::size_t(K), true);
  for (int step = 0; step + 1 < K; ++step) {
    Merge best{-1, -1, std::numeric_limits<double>::infinity()};
    for (int a = 0; a < int(clusters.size()); ++a) {
      if (!alive[std::size_t(a)]) continue;
      for (int b = a + 1; b < int(clusters.size()); ++b) {
        if (!alive[std::size_t(b)]) continue;
        double s = 0;
        for (int i : clusters[std::size_t(a)])
          for (int j : clusters[std::size_t(b)]) s += dist(i, j);
        s /= double(clusters[std::size_t(a)].size() * clusters[std::size_t(b)].size());
        if (s < best.distance) best = {a, b, s};
      }
    }
    merges.push_back(best);
    std::vector<int> joined = clusters[std::size_t(best.a)];
    joined.insert(joined.end(), clusters[std::size_t(best.b)].begin(), clusters[std::size_t(best.b)].end());
    alive[std::size_t(best.a)] = alive[std::size_t(best.b)] = false;
    clusters.push_back(std::move(joined));
    alive.push_back(true);
  }
  return merges;
}

// Cluster label (the id of the cluster alive) per demonstration after the first j merges.
std::vector<int> labels_after(const std::vector<std::vector<int>>& clusters, int K, int j) {
  std::vector<int> root(static_cast<std::size_t>(K));
  std::iota(root.begin(), root.end(), 0);
  for (int step = 0; step < j; ++step)
    for (int i : clusters[std::size_t(K + step)]) root[std::size_t(i)] = K + step;
  return root;
}

// Mean silhouette (Rousseeuw 1987): s_i = (b_i - a_i) / max(a_i, b_i), a_i the mean distance
// to the own cluster, b_i to the nearest other; s_i = 0 for a singleton.
double mean_silhouette(const Eigen::MatrixXd& dist, const std::vector<int>& label) {
  const int K = int(label.size());
  double total = 0;
  for (int i = 0; i < K; ++i) {
    std::map<int, std::pair<double, int>> by;   // label -> (sum, count)
    for (int j = 0; j < K; ++j)
      if (j != i) {
        auto& e = by[label[std::size_t(j)]];
        e.first += dist(i, j);
        e.second += 1;
      }
    const auto own = by.find(label[std::size_t(i)]);
    if (own == by.end()) continue;   // singleton: 0
    const double a = own->second.first / own->second.second;
    double b = std::numeric_limits<double>::infinity();
    for (const auto& [l, e] : by)
      if (l != label[std::size_t(i)]) b = std::min(b, e.first / e.second);
    const double den = std::max(a, b);
    total += den > 0 ? (b - a) / den : 0.0;
  }
  return total / K;
}

}  // namespace

DemonstrationModes cluster_demonstrations(const std::vector<Demonstration>& demos, const ModeOptions& o) {
  if (demos.empty()) throw InvalidInput("learner.multimodal: no demonstrations");
  if (!(o.min_silhouette > 0.0 && o.min_silhouette <= 1.0))
    throw InvalidInput("learner.multimodal: min_silhouette must be in (0, 1], got " + std::to_string(o.min_silhouette));
  if (o.max_modes < 1) throw InvalidInput("learner.multimodal: max_modes must be >= 1");
  const int K = int(demos.size());
  DemonstrationModes m;
  m.distances = dtw_distance_matrix(demos, o.dtw_band);
  std::vector<std::vector<int>> clusters;
  const std::vector<Merge> merges = average_linkage(m.distances, clusters);
  for (const auto& g : merges) m.merge_distances.push_back(g.distance);
  // Cut after j merges (K - j modes, 2 <= K - j <= max_modes) where the mean silhouette
  // is highest, if it reaches min_silhouette; else one mode.
  int merges_kept = K - 1;
  double best = o.min_silhouette;
  for (int j = std::max(1, K - o.max_modes); j <= K - 2; ++j) {
    const double s = mean_silhouette(m.distances, labels_after(clusters, K, j));
    if (s >= best) {
      best = s;
      merges_kept = j;
    }
  }
  m.silhouette = merges_kept < K - 1 ? best : std::numeric_limits<double>::quiet_NaN();
  const std::vector<int> root = labels_after(clusters, K, merges_kept);
  std::vector<int> roots = root;
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  for (int r : roots) {
    std::vector<int> members;
    for (int i = 0; i < K; ++i)
      if (root[std::size_t(i)] == r) members.push_back(i);
    m.members.push_back(std::move(members));
  }
  std::stable_sort(m.members.begin(), m.members.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  m.mode_of.assign(std::size_t(K), 0);
  for (std::size_t c = 0; c < m.members.size(); ++c)
    for (int i : m.members[c]) m.mode_of[std::size_t(i)] = int(c);
  return m;
}

}  // namespace perspecta::learning
