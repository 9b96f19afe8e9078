// Paired permutation (randomisation) test that respects clusters: under H0 the two
// conditions are exchangeable within a cluster (a subject), so the signs of the
// differences are flipped together per cluster (Good, Permutation Tests, 2005, §3.6;
// with one difference per cluster it is Fisher's sign-flip test). Statistic: the mean
// difference. Exact over all 2^C sign patterns for C <= exact_max_clusters, else Monte
// Carlo with a fixed seed (p = (1 + hits) / (1 + draws), Phipson & Smyth 2010).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/ab/common.hpp"

namespace perspecta::ab {

struct PermutationOptions {
  Alternative alternative = Alternative::two_sided;
  int exact_max_clusters = 20;
  int draws = 100000;
  std::uint64_t seed = 1;
};

struct PermutationResult {
  std::size_t n_units = 0;       // differences used
  std::size_t n_clusters = 0;    // independent sign flips
  double mean_difference = kNaN;
  double p = kNaN;
  // The smallest p this design can give (exact: 2 / 2^C two-sided, 1 / 2^C one-sided).
  double p_floor = kNaN;
  bool exact = false;
  std::string reason;   // empty when p is defined
  bool valid() const { return reason.empty(); }
};

// differences[i] belongs to clusters[i]. Non-finite differences are dropped. Throws
// perspecta::InvalidInput if the sizes differ or the options are out of range.
PermutationResult cluster_permutation_test(const std::vector<double>& differences,
                                           const std::vector<std::string>& clusters,
                                           const PermutationOptions& options = {});

}  // namespace perspecta::ab
