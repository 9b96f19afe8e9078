#include "perspecta/ab/units.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace perspecta::ab {

std::vector<UnitDifference> aggregate_units(const std::vector<PairedObservation>& obs) {
  std::vector<UnitDifference> out;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const auto& o : obs) {
    if (!std::isfinite(o.a) || !std::isfinite(o.b)) continue;
    auto [it, fresh] = index.emplace(std::make_pair(o.cluster, o.unit), out.size());
    if (fresh) out.push_back(UnitDifference{o.cluster, o.unit, 0, 0.0, 0.0});
    UnitDifference& u = out[it->second];
    u.observations += 1;
    // Running mean keeps the sum small for long runs.
    u.a += (o.a - u.a) / u.observations;
    u.b += (o.b - u.b) / u.observations;
  }
  return out;
}

std::vector<std::string> unit_clusters(const std::vector<UnitDifference>& units) {
  std::vector<std::string> c;
  for (const auto& u : units) c.push_back(u.cluster);
  return c;
}

std::vector<double> unit_differences(const std::vector<UnitDifference>& units) {
  std::vector<double> d;
  for (const auto& u : units) d.push_back(u.difference());
  return d;
}

}  // namespace perspecta::ab
