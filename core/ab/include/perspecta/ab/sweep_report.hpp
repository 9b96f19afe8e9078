// The summary report of `perspecta ab` over a sweep of a source's parameter (docs/ab_report.md,
// "Sweeping a source"): one table per metric with a row per sweep value and a column per
// variant, read back from the values' run folders. The paired tests stay in each value's own
// report (<out>/sweep/<value>/report/); across values the input differs, so nothing is paired.
#pragma once

#include <string>
#include <vector>

#include "perspecta/ab/run_directory.hpp"

namespace perspecta::ab {

struct SweepReportFiles {
  std::string markdown;   // <ab_dir>/report/report.md
  std::string json;       // <ab_dir>/report/report.json
};

// Reads <ab_dir>/<run.folder>/variants/<folder of each variant> of every value of `index`
// (`variant_folders`: variant name -> its folder name under variants/, in report order) and
// writes the summary: per whole-run metric the value, per per-frame metric the mean and n,
// per value the frames and whether every variant saw identical input; each value's own
// report linked. report.md tables the metrics every value recorded (and counts the others),
// report.json has all. Throws perspecta::InvalidInput (naming the file) for a missing or malformed
// run folder, or when the report cannot be written.
SweepReportFiles write_sweep_report(const std::string& ab_dir, const SweepIndex& index,
                                    const std::vector<std::pair<std::string, std::string>>& variant_folders,
                                    const std::string& title);

}  // namespace perspecta::ab
