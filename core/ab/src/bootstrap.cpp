#include "perspecta/ab/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "perspecta/ab/descriptive.hpp"
#include "perspecta/errors.hpp"
#include "stats_detail.hpp"

namespace perspecta::ab {

namespace {
// mean / sd of the per-cluster means; NaN when undefined.
double cluster_dz(const std::vector<double>& cluster_means) {
  if (cluster_means.size() < 2) return kNaN;
  const double m = detail::mean_of(cluster_means), sd = detail::sample_sd(cluster_means, m);
  return sd > 0 ? m / sd : kNaN;
}
}  // namespace

BootstrapResult cluster_bootstrap_mean(const std::vector<double>& values, const std::vector<std::string>& clusters,
                                       const BootstrapOptions& o) {
  if (values.size() != clusters.size())
    throw InvalidInput("cluster_bootstrap_mean: " + std::to_string(values.size()) + " values but " +
                       std::to_string(clusters.size()) + " cluster labels");
  detail::check_confidence(o.confidence);
  if (o.resamples < 10) throw InvalidInput("cluster_bootstrap_mean: resamples must be >= 10");
  BootstrapResult r;
  r.confidence = o.confidence;
  std::map<std::string, std::size_t> index;
  std::vector<double> sum;
  std::vector<double> count;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    auto [it, fresh] = index.emplace(clusters[i], sum.size());
    if (fresh) {
      sum.push_back(0.0);
      count.push_back(0.0);
    }
    sum[it->second] += values[i];
    count[it->second] += 1;
    r.n_units += 1;
  }
  r.n_clusters = sum.size();
  if (r.n_units == 0) {
    r.reason = "no finite values";
    return r;
  }
  double s = 0, c = 0;
  std::vector<double> means;
  for (std::size_t k = 0; k < sum.size(); ++k) {
    s += sum[k];
    c += count[k];
    means.push_back(sum[k] / count[k]);
  }
  r.estimate = s / c;
  r.effect = cluster_dz(means);
  if (r.n_clusters < 2) {
    r.reason = "one cluster: no interval over clusters";
    return r;
  }
  std::mt19937_64 rng(o.seed);
  std::uniform_int_distribution<std::size_t> pick(0, r.n_clusters - 1);
  std::vector<double> est, eff;
  est.reserve(std::size_t(o.resamples));
  std::vector<double> m(r.n_clusters);
  for (int b = 0; b < o.resamples; ++b) {
    double bs = 0, bc = 0;
    for (std::size_t k = 0; k < r.n_clusters; ++k) {
      const std::size_t j = pick(rng);
      bs += sum[j];
      bc += count[j];
      m[k] = means[j];
    }
    est.push_back(bs / bc);
    const double e = cluster_dz(m);
    if (std::isfinite(e)) eff.push_back(e);
  }
  std::sort(est.begin(), est.end());
  std::sort(eff.begin(), eff.end());
  const double alpha = 1.0 - o.confidence;
  r.ci_low = quantile_sorted(est, alpha / 2);
  r.ci_high = quantile_sorted(est, 1 - alpha / 2);
  if (!eff.empty()) {
    r.effect_low = quantile_sorted(eff, alpha / 2);
    r.effect_high = quantile_sorted(eff, 1 - alpha / 2);
  }
  return r;
}

}  // namespace perspecta::ab
