#include "perspecta/ab/permutation_test.hpp"

#include <cmath>
#include <map>
#include <random>

#include "perspecta/errors.hpp"

namespace perspecta::ab {

PermutationResult cluster_permutation_test(const std::vector<double>& d, const std::vector<std::string>& clusters,
                                           const PermutationOptions& o) {
  if (d.size() != clusters.size())
    throw InvalidInput("cluster_permutation_test: " + std::to_string(d.size()) + " differences but " +
                       std::to_string(clusters.size()) + " cluster labels");
  if (o.exact_max_clusters < 0 || o.exact_max_clusters > 30 || o.draws < 1)
    throw InvalidInput("cluster_permutation_test: exact_max_clusters must be in [0, 30] and draws >= 1");
  PermutationResult r;
  // Per cluster: the sum of its differences (a flip negates it) and how many there are.
  std::map<std::string, std::size_t> index;
  std::vector<double> sums;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) continue;
    auto [it, fresh] = index.emplace(clusters[i], sums.size());
    if (fresh) sums.push_back(0.0);
    sums[it->second] += d[i];
    r.n_units += 1;
  }
  r.n_clusters = sums.size();
  if (r.n_units == 0) {
    r.reason = "no finite differences";
    return r;
  }
  double total = 0;
  for (double s : sums) total += s;
  const double n = double(r.n_units);
  r.mean_difference = total / n;
  // A tolerance so that permutations equal to the observed statistic count as extreme.
  const double tol = 1e-12 * (1.0 + std::abs(total));
  auto extreme = [&](double t) {
    switch (o.alternative) {
      case Alternative::greater: return t >= total - tol;
      case Alternative::less: return t <= total + tol;
      default: return std::abs(t) >= std::abs(total) - tol;
    }
  };
  const std::size_t C = r.n_clusters;
  if (int(C) <= o.exact_max_clusters) {
    r.exact = true;
    const std::uint64_t patterns = std::uint64_t(1) << C;
    std::uint64_t hits = 0;
    for (std::uint64_t m = 0; m < patterns; ++m) {
      double t = 0;
      for (std::size_t c = 0; c < C; ++c) t += (m >> c & 1) ? -sums[c] : sums[c];
      hits += extreme(t);
    }
    r.p = double(hits) / double(patterns);
    r.p_floor = (o.alternative == Alternative::two_sided ? 2.0 : 1.0) / double(patterns);
  } else {
    std::mt19937_64 rng(o.seed);
    std::bernoulli_distribution flip(0.5);
    std::uint64_t hits = 0;
    for (int k = 0; k < o.draws; ++k) {
      double t = 0;
      for (double s : sums) t += flip(rng) ? -s : s;
      hits += extreme(t);
    }
    r.p = double(1 + hits) / double(1 + o.draws);
    r.p_floor = 1.0 / double(1 + o.draws);
  }
  if (r.p > 1.0) r.p = 1.0;
  return r;
}

}  // namespace perspecta::ab
