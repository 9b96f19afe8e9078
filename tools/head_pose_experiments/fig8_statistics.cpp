#include "fig8_statistics.hpp"

#include <set>
#include <string>

#include "perspecta/ab/units.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

Fig8Test fig8_test(const std::vector<Record>& a, const std::vector<Record>& b) {
  if (a.size() != b.size())
    throw InvalidInput("fig8_test: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " frames");
  std::vector<ab::PairedObservation> obs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].subject != b[i].subject || a[i].focal != b[i].focal)
      throw InvalidInput("fig8_test: frame " + std::to_string(i) + " is of another subject or focal point");
    if (!a[i].detected || !b[i].detected) continue;
    const std::string subject = "subject " + std::to_string(a[i].subject);
    obs.push_back({subject, subject + " / focal " + std::to_string(a[i].focal), a[i].horizontal_err,
                   b[i].horizontal_err});
  }
  const std::vector<ab::UnitDifference> units = ab::aggregate_units(obs);
  const std::vector<double> d = ab::unit_differences(units);
  const std::vector<std::string> clusters = ab::unit_clusters(units);
  Fig8Test t;
  for (const auto& u : units) t.frames += u.observations;
  t.units = int(units.size());
  t.subjects = int(std::set<std::string>(clusters.begin(), clusters.end()).size());
  ab::WilcoxonOptions w;
  w.exact_max_n = 25;
  t.wilcoxon = ab::wilcoxon_signed_rank(d, w);
  t.t_test = ab::paired_t_test(d);
  t.permutation = ab::cluster_permutation_test(d, clusters);
  t.ci = ab::cluster_bootstrap_mean(d, clusters);
  return t;
}

}  // namespace perspecta::head_pose
