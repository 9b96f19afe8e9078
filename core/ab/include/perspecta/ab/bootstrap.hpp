// Percentile bootstrap confidence interval of the mean difference, resampling whole
// clusters (subjects) with replacement (Davison & Hinkley 1997, §3.8, "cluster
// bootstrap"): the interval reflects the variation between subjects, not between frames.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/ab/common.hpp"

namespace perspecta::ab {

struct BootstrapOptions {
  int resamples = 10000;
  double confidence = 0.95;
  std::uint64_t seed = 1;
};

struct BootstrapResult {
  std::size_t n_units = 0, n_clusters = 0;
  double estimate = kNaN;                // mean over all units
  double ci_low = kNaN, ci_high = kNaN;  // percentile interval
  // Standardised effect: mean / sd of the per-cluster mean differences (d_z over clusters),
  // with its percentile interval from the same resamples.
  double effect = kNaN, effect_low = kNaN, effect_high = kNaN;
  double confidence = 0.95;
  std::string reason;
  bool valid() const { return reason.empty(); }
};

// values[i] belongs to clusters[i]; non-finite values dropped. Throws InvalidInput if the
// sizes differ or the options are out of range.
BootstrapResult cluster_bootstrap_mean(const std::vector<double>& values, const std::vector<std::string>& clusters,
                                       const BootstrapOptions& options = {});

}  // namespace perspecta::ab
