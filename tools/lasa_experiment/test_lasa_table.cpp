// The LASA table of docs/learning.md at its measured level, on four of its 20 shapes (CI
// time; `perspecta ab configs/experiments/lasa_learning.yaml` and `lasa_experiment
// --from-ab DIR` make the full table, every column, the mode count and the summary rows).
// The expected table is kTable (and kModes, kSummary), one place for both tests. The learners are deterministic (fixed
// initialisation, no random numbers): run-to-run spread 0, so the tolerance (1 % or
// 0.01 mm) only absorbs floating-point differences between builds. Needs
// ${PERSPECTA_DATA}/lasa-handwriting; skips, naming it, without.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <sstream>
#include <algorithm>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "lasa_evaluation.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "../../tests/support/markdown_table.hpp"

namespace fs = std::filesystem;

namespace {

// RMSE along the DTW path to the held-out demonstrations, mm, as in docs/learning.md.
const std::map<std::string, std::map<std::string, double>> kTable = {
    {"GShape",
     {{"hmm_keypoints", 2.13}, {"dtw_mean", 2.09}, {"gmr", 2.06}, {"promp", 2.10}, {"multimodal_gmr", 2.06},
      {"dtw_mean_from_start", 1.93}, {"promp_from_start", 4.12}, {"multimodal_promp_from_start", 4.12}}},
    {"Multi_Models_2",
     {{"hmm_keypoints", 24.09}, {"dtw_mean", 24.79}, {"gmr", 24.22}, {"promp", 24.80}, {"multimodal_gmr", 1.18},
      {"dtw_mean_from_start", 11.59}, {"promp_from_start", 0.92}, {"multimodal_promp_from_start", 1.15}}},
    {"Sharpc",
     {{"hmm_keypoints", 2.88}, {"dtw_mean", 2.87}, {"gmr", 2.78}, {"promp", 2.86}, {"multimodal_gmr", 2.78},
      {"dtw_mean_from_start", 1.04}, {"promp_from_start", 0.69}, {"multimodal_promp_from_start", 0.69}}},
    {"Spoon",
     {{"hmm_keypoints", 1.31}, {"dtw_mean", 1.30}, {"gmr", 1.30}, {"promp", 1.30}, {"multimodal_gmr", 1.30},
      {"dtw_mean_from_start", 0.63}, {"promp_from_start", 2.09}, {"multimodal_promp_from_start", 2.09}}},
};

const std::map<std::string, int> kModes = {{"GShape", 1}, {"Multi_Models_2", 2}, {"Sharpc", 1}, {"Spoon", 1}};

// The summary rows over these four shapes (3 single-pattern, 1 multi-pattern set), per
// variant: below the DTW mean (of 4, unrounded) and multi / single-pattern mean, measured
// 2026-12-22 (the same in both tests). Over all 20 shapes docs/learning.md has the same rows
// (e.g. promp_from_start 17 / 20 and 1.9x); these are their subset's values. On this subset
// the multi-pattern set is easier than the single-pattern mean for the start- and mode-aware
// variants (ratio < 1), unlike over all 20: the 2x goal is asserted only as measured here.
const std::map<std::string, std::pair<int, double>> kSummary = {
    {"hmm_keypoints", {1, 11.42}},      {"dtw_mean", {0, 11.89}},
    {"gmr", {3, 11.83}},                {"promp", {1, 11.89}},
    {"multimodal_gmr", {3, 0.577}},     {"dtw_mean_from_start", {4, 9.65}},
    {"promp_from_start", {2, 0.401}},   {"multimodal_promp_from_start", {2, 0.495}},
};

void expect_summary(const std::vector<perspecta::lasa::ShapeResult>& rows) {
  const perspecta::lasa::Summary s = perspecta::lasa::summarise(rows);
  const auto& names = perspecta::lasa::variant_names();
  EXPECT_EQ(s.shapes, 4);
  EXPECT_EQ(s.multi, 1);
  for (std::size_t v = 0; v < names.size(); ++v) {
    if (!kSummary.count(names[v])) continue;
    const auto& [below, ratio] = kSummary.at(names[v]);
    EXPECT_EQ(s.below_dtw_mean[v], below) << names[v];
    EXPECT_NEAR(s.multi_over_single[v], ratio, std::max(0.006, 0.01 * ratio)) << names[v];
  }
}

}  // namespace

TEST(LasaTable, FourShapesAtTheirMeasuredLevel) {
  const fs::path data = perspecta::data_path("lasa-handwriting");
  if (!fs::is_directory(data)) GTEST_SKIP() << "needs " << data.string() << " (set PERSPECTA_DATA)";
  const auto& names = perspecta::lasa::variant_names();
  std::vector<perspecta::lasa::ShapeResult> rows;
  for (const auto& [shape, expected] : kTable) {
    const perspecta::lasa::ShapeResult r = perspecta::lasa::evaluate_shape(data / (shape + ".mat"), {0, 1, 2, 3, 4});
    EXPECT_EQ(r.modes, kModes.at(shape)) << shape;
    ASSERT_EQ(r.rmse.size(), names.size());
    for (std::size_t v = 0; v < names.size(); ++v) {
      const double want = expected.at(names[v]);
      // Table values are rounded to 0.01 mm.
      EXPECT_NEAR(1000 * r.rmse[v], want, std::max(0.006, 0.01 * want)) << shape << " " << names[v];
    }
    rows.push_back(r);
  }
  expect_summary(rows);
}

// The same four rows through the graph: configs/experiments/lasa_learning.yaml with
// `--variants` naming these four of its sweep's values (the same runs as in the whole sweep),
// run by `perspecta ab`, read by `lasa_experiment`'s shapes_from_ab (core/ab): every column
// (the eight variants' final evaluate.rmse_aligned), the mode count (multimodal_gmr's
// learner.modes) and the summary rows. Deterministic; the graph equals the tool's loop in
// every cell (the "from start" variants pair reproduction i with held-out i, eval.trajectory
// `pairing: in_order`; with nearest-start pairing Multi_Models_2 multimodal_promp_from_start
// was 1.139 mm against 1.15).
TEST(LasaTable, FourShapesThroughPerspectaAbGiveTheTable) {
  const fs::path data = perspecta::data_path("lasa-handwriting");
  if (!fs::is_directory(data)) GTEST_SKIP() << "needs " << data.string() << " (set PERSPECTA_DATA)";
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-lasa-ab-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string values;   // the sweep's value names, as the config writes them (unexpanded)
  for (const auto& [shape, _] : kTable)
    values += (values.empty() ? "" : ",") + std::string("file=${PERSPECTA_DATA}/lasa-handwriting/") + shape + ".mat";
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta ab " + PERSPECTA_SOURCE_DIR +
                          "/configs/experiments/lasa_learning.yaml --variants '" + values + "' --quiet --out " +
                          (dir / "ab").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::vector<perspecta::lasa::ShapeResult> rows = perspecta::lasa::shapes_from_ab(dir / "ab");
  ASSERT_EQ(rows.size(), kTable.size());
  const auto& names = perspecta::lasa::variant_names();
  for (const perspecta::lasa::ShapeResult& r : rows) {
    ASSERT_TRUE(kTable.count(r.shape)) << r.shape;
    EXPECT_EQ(r.modes, kModes.at(r.shape)) << r.shape;
    ASSERT_EQ(r.rmse.size(), names.size());
    for (std::size_t v = 0; v < names.size(); ++v) {
      const double want = kTable.at(r.shape).at(names[v]);
      EXPECT_NEAR(1000 * r.rmse[v], want, std::max(0.006, 0.01 * want)) << r.shape << " " << names[v];
    }
  }
  expect_summary(rows);
  // The tool on the same folder: a --docs folder it cannot write into is an error naming the
  // file (it used to print "wrote" and lose the table).
  const fs::path missing = dir / "no-such-docs";
  const std::string tool = std::string(PERSPECTA_BINARY_DIR) + "/bin/lasa_experiment --from-ab " + (dir / "ab").string() +
                           " --docs " + missing.string() + " > /dev/null 2> " + (dir / "err.txt").string();
  EXPECT_NE(std::system(tool.c_str()), 0) << tool;
  std::ifstream err(dir / "err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(text.find("cannot write " + (missing / "learning.md").string()), std::string::npos) << text;
  fs::remove_all(dir);
}

// The whole table of docs/learning.md (all 20 shapes, every column, the modes, the mean and
// summary rows), as committed between its lasa-table markers, against the tool's loop run
// now (lasa_table() writes the rows the doc holds): every number within one unit of its
// rounding (0.01 mm, 0.1x) or 1 %, every count exact. About 23 s of CPU.
TEST(LasaTable, AllTwentyShapesEqualTheDocsTable) {
  const fs::path data = perspecta::data_path("lasa-handwriting");
  if (!fs::is_directory(data)) GTEST_SKIP() << "needs " << data.string() << " (set PERSPECTA_DATA)";
  const fs::path doc_path = fs::path(PERSPECTA_SOURCE_DIR) / "docs" / "learning.md";
  std::ifstream doc_in(doc_path);
  ASSERT_TRUE(doc_in) << doc_path;
  std::vector<std::vector<std::string>> doc;
  bool inside = false;
  for (std::string line; std::getline(doc_in, line);) {
    if (line.find("lasa-table:begin") != std::string::npos) inside = true;
    else if (line.find("lasa-table:end") != std::string::npos) inside = false;
    else if (inside && line.rfind("|", 0) == 0 && line.find("---") == std::string::npos)
      doc.push_back(perspecta_test::markdown_cells(line));
  }
  ASSERT_GT(doc.size(), 21u) << "no LASA table between the markers of " << doc_path;
  std::vector<perspecta::lasa::ShapeResult> rows;
  for (std::size_t i = 1; i < doc.size(); ++i)
    if (doc[i][0].rfind("**", 0) != 0) rows.push_back(perspecta::lasa::evaluate_shape(data / (doc[i][0] + ".mat"), {0, 1, 2, 3, 4}));
  ASSERT_EQ(rows.size(), 20u);
  std::vector<std::vector<std::string>> now;
  std::istringstream table(perspecta::lasa::lasa_table(rows));
  for (std::string line; std::getline(table, line);)
    if (line.rfind("|", 0) == 0 && line.find("---") == std::string::npos) now.push_back(perspecta_test::markdown_cells(line));
  ASSERT_EQ(now.size(), doc.size());
  const auto number = [](std::string c, double* v) {
    for (const char* strip : {"**", "x"})
      for (std::size_t k; (k = c.find(strip)) != std::string::npos;) c.erase(k, std::string(strip).size());
    char* end = nullptr;
    *v = std::strtod(c.c_str(), &end);
    return !c.empty() && end && *end == '\0';
  };
  for (std::size_t r = 0; r < doc.size(); ++r) {
    for (auto* row : {&doc[r], &now[r]})   // the summary rows' empty "modes" cell (markdown_cells drops it)
      if (row->size() + 1 == doc[0].size()) row->insert(row->begin() + 1, "");
    ASSERT_EQ(now[r].size(), doc[r].size()) << doc[r][0];
    for (std::size_t c = 0; c < doc[r].size(); ++c) {
      double a = 0, b = 0;
      const bool ratio = doc[r][c].find('x') != std::string::npos;
      if (c > 1 && number(doc[r][c], &a) && number(now[r][c], &b))
        EXPECT_NEAR(b, a, std::max(ratio ? 0.1 : 0.011, 0.01 * a)) << doc[r][0] << " column " << doc[0][c];
      else
        EXPECT_EQ(now[r][c], doc[r][c]) << doc[r][0] << " column " << doc[0][c];
    }
  }
}

// A folder that is not a lasa_learning.yaml ab run is a clear error naming it.
TEST(LasaTable, NotAnAbRunIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-lasa-notab-" + std::to_string(::getpid()));
  try {
    perspecta::lasa::shapes_from_ab(dir);
    FAIL() << "no error";
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("--from-ab " + dir.string() + ": no sweep.json"), std::string::npos) << e.what();
  }
}
