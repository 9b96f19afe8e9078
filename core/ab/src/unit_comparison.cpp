#include "perspecta/ab/unit_comparison.hpp"

#include <set>
#include <string>

namespace perspecta::ab {

UnitComparison compare_units(const std::vector<PairedObservation>& observations, const UnitComparisonOptions& o) {
  const std::vector<UnitDifference> units = aggregate_units(observations);
  const std::vector<double> d = unit_differences(units);
  const std::vector<std::string> clusters = unit_clusters(units);
  UnitComparison c;
  for (const UnitDifference& u : units) c.observations += u.observations;
  c.units = int(units.size());
  c.clusters = int(std::set<std::string>(clusters.begin(), clusters.end()).size());
  c.wilcoxon = wilcoxon_signed_rank(d, o.wilcoxon);
  c.t_test = paired_t_test(d);
  c.permutation = cluster_permutation_test(d, clusters, o.permutation);
  c.ci = cluster_bootstrap_mean(d, clusters, o.bootstrap);
  return c;
}

}  // namespace perspecta::ab
