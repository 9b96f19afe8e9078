// Experimental units: repeated measurements (frames) of one unit (e.g. subject x focal
// point) are not independent, so tests run on one value per unit, and units are grouped in
// clusters (e.g. subjects) for permutation and bootstrap.
#pragma once

#include <string>
#include <vector>

namespace perspecta::ab {

// One paired measurement of one unit: value of the first and the second condition.
struct PairedObservation {
  std::string cluster;   // e.g. "subject 3"
  std::string unit;      // e.g. "subject 3 / far left"; units are unique within their cluster
  double a = 0.0, b = 0.0;
};

struct UnitDifference {
  std::string cluster, unit;
  int observations = 0;   // finite pairs averaged into this unit
  double a = 0.0, b = 0.0;   // unit means of the two conditions
  double difference() const { return a - b; }
};

// The mean of the finite pairs per (cluster, unit), in order of first appearance. Pairs
// with a non-finite member are dropped; a unit left without pairs is dropped.
std::vector<UnitDifference> aggregate_units(const std::vector<PairedObservation>& observations);

// Cluster label per unit, and the differences a - b, as parallel vectors.
std::vector<std::string> unit_clusters(const std::vector<UnitDifference>& units);
std::vector<double> unit_differences(const std::vector<UnitDifference>& units);

}  // namespace perspecta::ab
