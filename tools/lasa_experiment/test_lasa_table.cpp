// The LASA table of docs/learning.md at its measured level, on four of its 20 shapes (CI
// time; `lasa_experiment` makes the full table). The learners are deterministic (fixed
// initialisation, no random numbers): run-to-run spread 0, so the tolerance (1 % or
// 0.01 mm) only absorbs floating-point differences between builds. Needs
// ${PERSPECTA_DATA}/lasa-handwriting; skips, naming it, without.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "lasa_evaluation.hpp"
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
