// The LASA table of docs/learning.md at its measured level, on four of its 20 shapes (CI
// time; `lasa_experiment` makes the full table, `perspecta ab
// configs/experiments/lasa_learning.yaml` all but its dtw_mean_from_start column and the mode
// count for all 20). The expected table is kTable, one place for both tests. The learners are deterministic (fixed
// initialisation, no random numbers): run-to-run spread 0, so the tolerance (1 % or
// 0.01 mm) only absorbs floating-point differences between builds. Needs
// ${PERSPECTA_DATA}/lasa-handwriting; skips, naming it, without.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "lasa_evaluation.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/data.hpp"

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

}  // namespace

TEST(LasaTable, FourShapesAtTheirMeasuredLevel) {
  const fs::path data = perspecta::data_path("lasa-handwriting");
  if (!fs::is_directory(data)) GTEST_SKIP() << "needs " << data.string() << " (set PERSPECTA_DATA)";
  const auto& names = perspecta::lasa::variant_names();
  for (const auto& [shape, expected] : kTable) {
    const perspecta::lasa::ShapeResult r = perspecta::lasa::evaluate_shape(data / (shape + ".mat"), {0, 1, 2, 3, 4});
    EXPECT_EQ(r.modes, kModes.at(shape)) << shape;
    ASSERT_EQ(r.rmse.size(), names.size());
    for (std::size_t v = 0; v < names.size(); ++v) {
      const double want = expected.at(names[v]);
      // Table values are rounded to 0.01 mm.
      EXPECT_NEAR(1000 * r.rmse[v], want, std::max(0.006, 0.01 * want)) << shape << " " << names[v];
    }
  }
}

// The same four rows through the graph: configs/experiments/lasa_learning.yaml with
// `--variants` naming these four of its sweep's values (the same runs as in the whole sweep),
// run by `perspecta ab`; each shape's final evaluate.rmse_aligned per variant from its
// report.json. Deterministic; the graph equals the tool at the table's rounding except
// Multi_Models_2 multimodal_promp_from_start (1.139 mm against 1.15: 0.9 %, inside the 1 %
// tolerance).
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
  const perspecta::ab::SweepIndex index = perspecta::ab::read_sweep_index((dir / "ab").string());
  ASSERT_EQ(index.runs.size(), kTable.size());
  for (const perspecta::ab::SweepRun& run : index.runs) {
    const std::string shape = fs::path(run.value).stem().string();
    ASSERT_TRUE(kTable.count(shape)) << run.value;
    std::ifstream rj(dir / "ab" / run.folder / "report" / "report.json");
    const nlohmann::json report = nlohmann::json::parse(rj);
    const auto& rmse = report["final_metrics"]["evaluate.rmse_aligned"]["values"];
    int variants = 0;
    for (const auto& [variant, want] : kTable.at(shape)) {
      if (variant == "dtw_mean_from_start") continue;   // not a node: only in lasa_experiment
      ASSERT_TRUE(rmse.contains(variant)) << shape << " " << variant;
      EXPECT_NEAR(1000 * rmse[variant].get<double>(), want, std::max(0.006, 0.01 * want)) << shape << " " << variant;
      ++variants;
    }
    EXPECT_EQ(variants, 7) << shape;
  }
  fs::remove_all(dir);
}
