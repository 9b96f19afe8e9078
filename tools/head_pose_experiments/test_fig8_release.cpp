// Fig. 5 / Fig. 8 with the release trees (paper A: p < 0.01) at 1.0 m, through the graph:
// the paired test over 30 subject x focal-point units of 6 subjects. Release-tree figures do
// not depend on the project's forest. Needs ${PERSPECTA_DATA}/fanelli-forest/trees and
// ${PERSPECTA_DATA}/makehuman; skips, naming them, without.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "perspecta/data.hpp"

namespace fs = std::filesystem;

namespace {
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream ss(row);
  std::string c;
  std::getline(ss, c, '|');
  while (std::getline(ss, c, '|')) {
    const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(c.substr(b, e - b + 1));
  }
  return out;
}
// The asserted cells: (row, column index) -> text, as docs/head_pose.md shows them.
// Row "fig5 <method>": | forest | method | detected | yaw | pitch | centre | yaw at ±33° | ±20° | 0° | ms |
// Row "fig8 <method>": | forest | method | far left | left | centre | right | far right | all |
// Row "fig8 original vs <method>": | forest | comparison | frames | units | subjects |
//     mean difference [CI] | d_z [CI] | Wilcoxon p | paired t p | permutation p (floor) |
// Row "distance <method>": | forest | method | 1.0 m: detected / yaw / horizontal |
const std::map<std::pair<std::string, int>, std::string> kCells = {
    // Fig. 5 at 1.0 m
    {{"fig5 original", 2}, "60/60"},
    {{"fig5 original", 3}, "13.8"},
    {{"fig5 original", 6}, "20.3"},
    {{"fig5 original", 8}, "7.3"},
    {{"fig5 normalised", 3}, "7.0"},
    {{"fig5 normalised", 6}, "4.1"},
    {{"fig5 normalised", 8}, "11.9"},   // worse than the original's 7.3 at 0°
    {{"fig5 normalised_skeleton", 3}, "6.6"},
    // Fig. 8 at 1.0 m: horizontal error over all focal points
    {{"fig8 original", 7}, "14.8"},
    {{"fig8 normalised", 7}, "7.6"},
    {{"fig8 normalised_skeleton", 7}, "7.2"},
    // the paired test over 30 subject x focal-point units of 6 subjects
    {{"fig8 original vs normalised", 2}, "60"},
    {{"fig8 original vs normalised", 3}, "30"},
    {{"fig8 original vs normalised", 4}, "6"},
    {{"fig8 original vs normalised", 5}, "7.1 [5.9, 8.2]"},
    {{"fig8 original vs normalised", 6}, "4.5 [3.1, 12.6]"},
    {{"fig8 original vs normalised", 7}, "0.014"},          // Wilcoxon over units: not < 0.01
    {{"fig8 original vs normalised", 8}, "0.0075"},         // paired t over units: < 0.01 in this draw
    {{"fig8 original vs normalised", 9}, "0.031 (0.031)"},  // permutation over subjects: at its floor 2/64
    {{"fig8 original vs normalised_skeleton", 5}, "7.6 [6.6, 8.7]"},
    {{"fig8 original vs normalised_skeleton", 8}, "0.0048"},
    // the 1.0 m column of the distance table
    {{"distance original", 2}, "60 / 13.8 / 14.8"},
    {{"distance normalised", 2}, "60 / 7.0 / 7.6"},
    {{"distance normalised_skeleton", 2}, "60 / 6.6 / 7.2"},
};

// The same rows at 1.6 m (Fig. 5 / Fig. 8 tables) and the distance table's columns 1.3, 1.6,
// 2.0, 2.4 m (cells 2 to 5).
const std::map<std::pair<std::string, int>, std::string> kCellsFar = {
    {{"fig5 original", 2}, "0/60"},
    {{"fig5 normalised", 2}, "60/60"},
    {{"fig5 normalised", 3}, "6.5"},
    {{"fig5 normalised", 4}, "3.5"},
    {{"fig5 normalised", 6}, "4.6"},
    {{"fig5 normalised", 8}, "9.5"},
    {{"fig5 normalised_skeleton", 3}, "6.9"},
    {{"fig5 normalised_skeleton", 8}, "11.0"},   // worse than normalised's 9.5 at 0°
    {{"fig8 normalised", 7}, "7.1"},
    {{"fig8 normalised_skeleton", 7}, "7.5"},
    {{"fig8 original vs normalised", 3}, "0"},   // no pair: the original finds no head
    {{"distance original", 2}, "0 / – / –"},
    {{"distance original", 3}, "0 / – / –"},
    {{"distance original", 4}, "0 / – / –"},
    {{"distance original", 5}, "0 / – / –"},
    {{"distance normalised", 2}, "60 / 6.3 / 6.9"},
    {{"distance normalised", 3}, "60 / 6.5 / 7.1"},
    {{"distance normalised", 4}, "60 / 6.4 / 7.0"},
    {{"distance normalised", 5}, "56 / 5.7 / 6.2"},
    {{"distance normalised_skeleton", 2}, "60 / 6.8 / 7.4"},
    {{"distance normalised_skeleton", 3}, "60 / 6.9 / 7.5"},
    {{"distance normalised_skeleton", 4}, "60 / 7.3 / 8.0"},
    {{"distance normalised_skeleton", 5}, "59 / 7.0 / 7.6"},
};

}  // namespace

// configs/experiments/fig8_distance_release.yaml's 1.0 m value (`--variants
// scene=scenes/fig8_focal_points_1.0m.yaml`: the same run as in the whole sweep) through
// `perspecta ab`, tabulated by
// `perspecta-head-pose-experiments --from-ab` through core/ab (docs/head_pose.md, "Release
// trees through perspecta ab"). Deterministic (seeded noise, deterministic forest; two runs
// gave identical run folders): spread 0, so the expected cells are the table's rounded text
// and any change of a figure fails. The expected cells are kFig5, kFig8 and kDistance below,
// one table per figure. About 2 min wall on the loaded shared machine (15 s CPU).
// Runs fig8_distance_release.yaml's `values` (comma-separated sweep value names) through
// `perspecta ab` and tabulates them with --main-distances `main`: rows keyed as in kCells.
std::map<std::string, std::vector<std::string>> release_rows(const std::string& values, const std::string& main,
                                                             const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-fig8-ab-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "docs" / "images");
  const std::string bin = std::string(PERSPECTA_BINARY_DIR) + "/bin/";
  const std::string ab = bin + "perspecta ab " + std::string(PERSPECTA_SOURCE_DIR) +
                         "/configs/experiments/fig8_distance_release.yaml --variants " + values + " --quiet --out " +
                         (dir / "ab").string() + " > /dev/null 2>&1";
  std::map<std::string, std::vector<std::string>> rows;   // first cells -> cells
  if (std::system(ab.c_str()) != 0) {
    ADD_FAILURE() << ab;
    return rows;
  }
  const fs::path out = dir / "tables.md";
  const std::string tab = bin + "perspecta-head-pose-experiments --from-ab " + (dir / "ab").string() +
                          " --main-distances " + main + " --docs " + (dir / "docs").string() + " > " + out.string() +
                          " 2>&1";
  if (std::system(tab.c_str()) != 0) {
    ADD_FAILURE() << tab;
    return rows;
  }
  std::ifstream in(out);
  std::string line;
  bool fig8 = false, distance = false;
  while (std::getline(in, line)) {
    if (line.rfind("### Fig. 8", 0) == 0) fig8 = true;
    if (line.rfind("### Against", 0) == 0) distance = true;
    if (line.rfind("| release |", 0) != 0) continue;
    const std::vector<std::string> c = cells(line);
    const std::string key = std::string(distance ? "distance " : fig8 ? "fig8 " : "fig5 ") + c[1];
    if (!rows.count(key)) rows[key] = c;
  }
  fs::remove_all(dir);
  return rows;
}

void expect_cells(std::map<std::string, std::vector<std::string>>& rows,
                  const std::map<std::pair<std::string, int>, std::string>& expected) {
  for (const auto& [key, cell] : expected) {
    ASSERT_TRUE(rows.count(key.first)) << "no row " << key.first;
    ASSERT_GT(rows[key.first].size(), std::size_t(key.second)) << key.first;
    EXPECT_EQ(rows[key.first][std::size_t(key.second)], cell) << key.first << ", column " << key.second;
  }
}

TEST(Fig8ReleaseAb, OneMetreGraphThroughPerspectaAb) {
  for (const char* need : {"fanelli-forest", "makehuman"})
    if (!fs::is_directory(perspecta::data_path(need))) GTEST_SKIP() << "needs " << perspecta::data_path(need).string();
  auto rows = release_rows("scene=scenes/fig8_focal_points_1.0m.yaml", "1.0", "1m");
  expect_cells(rows, kCells);
}

// The 1.6 m tables and the 1.3-2.4 m columns of the distance table (docs/head_pose.md), the
// same way: the original finds no head from 1.3 m on; the normalised methods keep 56-60 of 60.
// About 3 s of CPU per value; 30-50 s wall on the loaded machine.
TEST(Fig8ReleaseAb, FartherDistancesThroughPerspectaAb) {
  for (const char* need : {"fanelli-forest", "makehuman"})
    if (!fs::is_directory(perspecta::data_path(need))) GTEST_SKIP() << "needs " << perspecta::data_path(need).string();
  auto rows = release_rows("scene=scenes/fig8_focal_points_1.3m.yaml,scene=scenes/fig8_focal_points_1.6m.yaml,"
                           "scene=scenes/fig8_focal_points_2.0m.yaml,scene=scenes/fig8_focal_points_2.4m.yaml",
                           "1.6", "far");
  expect_cells(rows, kCellsFar);
}

// A folder that is not an ab run of the Fig. 8 graph is a clear error naming it (exit code 2).
TEST(Fig8ReleaseAb, NotAnAbRunFolderIsAClearError) {
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-fig8-notab-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "docs");
  const fs::path err = dir / "err.txt";
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta-head-pose-experiments --from-ab " +
                          (dir / "nothing").string() + " --docs " + (dir / "docs").string() + " > /dev/null 2> " +
                          err.string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("--from-ab " + (dir / "nothing").string()), std::string::npos) << text;
  EXPECT_NE(text.find("no sweep.json"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "docs" / "head_pose.md"));
  // A sweep whose values are not the distance scenes.
  fs::create_directories(dir / "other" / "sweep" / "scene=x.yaml" / "variants" / "original");
  std::ofstream(dir / "other" / "sweep.json")
      << R"({"format": "perspecta.ab_sweep", "version": 1, "node": "camera", "param": "scene",
             "runs": [{"name": "scene=x.yaml", "value": "x.yaml", "folder": "sweep/scene=x.yaml"}]})";
  const std::string other = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta-head-pose-experiments --from-ab " +
                            (dir / "other").string() + " --docs " + (dir / "docs").string() + " > /dev/null 2> " +
                            err.string();
  const int status2 = std::system(other.c_str());
  ASSERT_TRUE(WIFEXITED(status2));
  EXPECT_EQ(WEXITSTATUS(status2), 2);
  std::ifstream in2(err);
  const std::string text2((std::istreambuf_iterator<char>(in2)), {});
  EXPECT_NE(text2.find("sweep value 'scene=x.yaml' is not a scene named ..._<distance>m.yaml"), std::string::npos)
      << text2;
  fs::remove_all(dir);
}
