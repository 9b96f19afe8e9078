// The paired comparison of two conditions over independent units (docs/ab_report.md, "Tests
// over independent units"): repeated measurements are averaged into one pair per unit
// (aggregate_units), the Wilcoxon signed-rank and t tests run over the units (n = units),
// the permutation test flips the signs of whole clusters, and the interval of the mean
// difference and of d_z comes from a bootstrap over clusters. Used by the experiment tools
// (e.g. paper A's Fig. 8: units subject x focal point, clusters subjects).
#pragma once

#include <vector>

#include "perspecta/ab/bootstrap.hpp"
#include "perspecta/ab/paired_t_test.hpp"
#include "perspecta/ab/permutation_test.hpp"
#include "perspecta/ab/units.hpp"
#include "perspecta/ab/wilcoxon.hpp"

namespace perspecta::ab {

struct UnitComparisonOptions {
  WilcoxonOptions wilcoxon{};   // automatic: exact for n <= 25 without ties
  PermutationOptions permutation{};
  BootstrapOptions bootstrap{};
};

struct UnitComparison {
  int observations = 0;   // finite pairs averaged into the units
  int units = 0;          // n of the Wilcoxon and t tests
  int clusters = 0;       // independent draws of the permutation test and the bootstrap
  WilcoxonResult wilcoxon;
  TTestResult t_test;
  PermutationResult permutation;
  BootstrapResult ci;     // mean difference a - b and d_z over clusters, with intervals
};

// Difference a - b. Pairs with a non-finite member are dropped before averaging (so a frame
// where one condition has no value does not enter either mean).
UnitComparison compare_units(const std::vector<PairedObservation>& observations,
                             const UnitComparisonOptions& options = {});

}  // namespace perspecta::ab
