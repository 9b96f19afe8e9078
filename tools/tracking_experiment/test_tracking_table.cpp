// docs/tracking.md's "Result" tables through the graph at their measured level:
// `perspecta ab configs/experiments/tracking_demos.yaml` (all 930 frames of the 5
// demonstrations, every variant), tabulated by `tracking_experiment --ab DIR --tables-only`
// through core/ab, the cells compared as the docs print them. The first table (every variant:
// centre error mean / median / max, frames within 10 px, marker point error, position and
// orientation error mean / median) and the worst centre error per demonstration (grouped by
// eval.tracking's `demonstration` metric). Deterministic (seeded source and noise, the
// recording replayed into every variant): the docs' run and this test's give the same
// tables, spread 0, so the expected cells are the rounded text and any change of a figure
// fails. No timing is asserted (the trackers' speed: bench/tracking, docs/benchmarks/tracking.md).
// About 1 min CPU, 3-5 min wall on the loaded shared machine: the source renders 930 frames
// and the nine variants each track them.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../../tests/support/markdown_table.hpp"

namespace fs = std::filesystem;

namespace {

// Row "result <variant>": | variant | frames | centre mean / median / max | within 10 px |
//     point error | position mean / median | orientation mean / median |
// Row "demo <variant>":   | variant | demo 1 | demo 2 | demo 3 | demo 4 | demo 5 |
const std::map<std::string, std::vector<std::string>> kRows = {
    {"result weighted", {"`weighted`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.34 / 0.29", "2.80 / 2.43"}},
    {"result unweighted", {"`unweighted`", "930", "10.12 / 7.69 / 30.9", "59.6%", "0.09", "0.34 / 0.29", "3.89 / 3.08"}},
    {"result csrt", {"`csrt`", "930", "1.30 / 1.27 / 3.5", "100.0%", "1.64", "2.60 / 2.50", "2.72 / 2.36"}},
    {"result kcf", {"`kcf`", "930", "5.90 / 4.74 / 17.4", "80.4%", "6.28", "9.30 / 8.42", "3.42 / 2.60"}},
    {"result pose_on_truth", {"`pose_on_truth`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.29 / 0.25", "2.75 / 2.40"}},
    {"result pose_on_truth_surface_axis", {"`pose_on_truth_surface_axis`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.29 / 0.25", "2.81 / 2.50"}},
    {"result theta=1.5", {"`theta=1.5`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.34 / 0.29", "2.80 / 2.43"}},
    {"result theta=3.0", {"`theta=3.0`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.34 / 0.29", "2.80 / 2.43"}},
    {"result theta=4.0", {"`theta=4.0`", "930", "1.64 / 1.52 / 4.5", "100.0%", "0.09", "0.34 / 0.29", "2.80 / 2.43"}},
    {"demo weighted", {"`weighted`", "3.3", "4.5", "3.6", "2.0", "3.0"}},
    {"demo unweighted", {"`unweighted`", "30.9", "9.5", "11.1", "11.4", "28.9"}},
    {"demo csrt", {"`csrt`", "3.2", "3.0", "3.0", "3.4", "3.5"}},
    {"demo kcf", {"`kcf`", "16.9", "16.5", "16.1", "13.0", "17.4"}},
};

}  // namespace

TEST(TrackingTable, FullRunThroughPerspectaAb) {
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-tracking-table-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string bin = std::string(PERSPECTA_BINARY_DIR) + "/bin/";
  const std::string ab = bin + "perspecta ab " + std::string(PERSPECTA_SOURCE_DIR) +
                         "/configs/experiments/tracking_demos.yaml --quiet --out " + (dir / "ab").string() +
                         " > " + (dir / "ab.log").string() + " 2>&1";
  ASSERT_EQ(std::system(ab.c_str()), 0) << ab;
  const fs::path out = dir / "tables.md";
  const std::string tab = bin + "tracking_experiment --ab " + (dir / "ab").string() + " --tables-only > " +
                          out.string() + " 2> " + (dir / "tables.log").string();
  ASSERT_EQ(std::system(tab.c_str()), 0) << tab;
  std::map<std::string, std::vector<std::string>> rows;
  std::ifstream in(out);
  std::string line, section = "result ";
  while (std::getline(in, line)) {
    if (line.rfind("Worst centre error per demonstration", 0) == 0) section = "demo ";
    if (line.rfind("| variant (first", 0) == 0) section = "first ";
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> c = perspecta_test::markdown_cells(line);
    const std::string name = c[0].substr(1, c[0].size() - 2);   // without the backticks
    rows[section + name] = c;
  }
  for (const auto& [key, want] : kRows) {
    ASSERT_TRUE(rows.count(key)) << "no row " << key << " in " << out;
    EXPECT_EQ(rows[key], want) << key;
  }
  EXPECT_EQ(rows.size(), kRows.size() + 5) << "the table has rows this test does not know (the 5 'first' rows are "
                                              "Experiments.TrackingOnTheDemonstrations')";
  fs::remove_all(dir);
}
