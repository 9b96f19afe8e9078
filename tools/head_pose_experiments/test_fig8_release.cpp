// Fig. 8 with the release trees (paper A: p < 0.01), at 1.0 m, through the experiment
// command: the paired test over 30 subject x focal-point units of 6 subjects. Release-tree
// figures do not depend on the project's forest. Two runs gave identical tables (the
// synthetic world's noise is seeded, the forest is deterministic): spread 0; tolerances
// only absorb rounding of the printed table. Needs ${PERSPECTA_DATA}/fanelli-forest/trees
// and ${PERSPECTA_DATA}/makehuman; skips, naming them, without. About 1.5 min.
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
}  // namespace

TEST(Fig8Release, NormalisedViewsLowerTheHorizontalErrorButNotAtPBelowOnePercentOverUnits) {
  for (const char* need : {"fanelli-forest", "makehuman"})
    if (!fs::is_directory(perspecta::data_path(need))) GTEST_SKIP() << "needs " << perspecta::data_path(need).string();
  const fs::path docs = fs::temp_directory_path() / ("perspecta-test-fig8-" + std::to_string(::getpid()));
  fs::create_directories(docs / "images");
  const fs::path out = docs / "stdout.md";
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) +
                          "/bin/perspecta-head-pose-experiments --distances 1.0 --main-distances 1.0 --forests release "
                          "--variants original,normalised --no-biwi --docs " +
                          docs.string() + " > " + out.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  std::string line, row;
  while (std::getline(in, line))
    if (line.rfind("| release | original vs normalised |", 0) == 0) row = line;
  fs::remove_all(docs);
  ASSERT_FALSE(row.empty()) << "no Fig. 8 test row in the output";
  const std::vector<std::string> c = cells(row);
  ASSERT_EQ(c.size(), 10u) << row;
  EXPECT_EQ(c[2], "60");   // frames
  EXPECT_EQ(c[3], "30");   // units = n
  EXPECT_EQ(c[4], "6");    // subjects
  EXPECT_EQ(c[5], "7.0 [5.9, 8.1]");   // mean difference original - normalised, degrees, CI over subjects
  EXPECT_NEAR(std::stod(c[7]), 0.018, 0.0005);    // Wilcoxon over units: not < 0.01
  EXPECT_NEAR(std::stod(c[8]), 0.0084, 0.0005);   // paired t over units: < 0.01
  EXPECT_EQ(c[9], "0.031 (0.031)");               // permutation over subjects: at its floor 2/64
}

// The same experiment as a graph (issue 15): configs/experiments/fig8_release_1m.yaml through
// `perspecta ab`, tabulated by `perspecta-head-pose-experiments --from-ab` through core/ab
// (docs/head_pose.md, "Release trees through perspecta ab"). The runtime seeds the source
// from the node's name, so its noise draw differs from the command above: the figures are
// this graph's. Deterministic (two runs, identical reports): tolerances are the table's
// rounding. About 50 s on the loaded shared machine.
TEST(Fig8ReleaseAb, OneMetreGraphThroughPerspectaAb) {
  for (const char* need : {"fanelli-forest", "makehuman"})
    if (!fs::is_directory(perspecta::data_path(need))) GTEST_SKIP() << "needs " << perspecta::data_path(need).string();
  const fs::path dir = fs::temp_directory_path() / ("perspecta-test-fig8-ab-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "docs" / "images");
  const std::string bin = std::string(PERSPECTA_BINARY_DIR) + "/bin/";
  const std::string ab = bin + "perspecta ab " + std::string(PERSPECTA_SOURCE_DIR) +
                         "/configs/experiments/fig8_release_1m.yaml --quiet --out " + (dir / "ab").string() +
                         " > /dev/null 2>&1";
  ASSERT_EQ(std::system(ab.c_str()), 0) << ab;
  const fs::path out = dir / "tables.md";
  const std::string tab = bin + "perspecta-head-pose-experiments --from-ab " + (dir / "ab").string() +
                          " --main-distances 1.0 --docs " + (dir / "docs").string() + " > " + out.string() + " 2>&1";
  ASSERT_EQ(std::system(tab.c_str()), 0) << tab;
  std::ifstream in(out);
  std::map<std::string, std::vector<std::string>> rows;   // first cells -> cells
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
  // Fig. 5 at 1.0 m: detected, mean yaw, mean pitch, yaw at ±33°, ±20°, 0°.
  ASSERT_EQ(rows["fig5 original"].size(), 10u);
  EXPECT_EQ(rows["fig5 original"][2], "60/60");
  EXPECT_EQ(rows["fig5 original"][3], "13.4");
  EXPECT_EQ(rows["fig5 original"][6], "20.0");
  EXPECT_EQ(rows["fig5 original"][8], "7.1");
  EXPECT_EQ(rows["fig5 normalised"][3], "7.1");
  EXPECT_EQ(rows["fig5 normalised"][6], "4.3");
  EXPECT_EQ(rows["fig5 normalised"][8], "11.7");   // worse than the original's 7.1 at 0°
  EXPECT_EQ(rows["fig5 normalised_skeleton"][3], "6.7");
  // Fig. 8: horizontal error over all focal points.
  EXPECT_EQ(rows["fig8 original"][7], "14.4");
  EXPECT_EQ(rows["fig8 normalised"][7], "7.7");
  EXPECT_EQ(rows["fig8 normalised_skeleton"][7], "7.3");
  // The paired test over 30 subject x focal-point units of 6 subjects.
  const std::vector<std::string>& t = rows["fig8 original vs normalised"];
  ASSERT_EQ(t.size(), 10u);
  EXPECT_EQ(t[2], "60");
  EXPECT_EQ(t[3], "30");
  EXPECT_EQ(t[4], "6");
  EXPECT_EQ(t[5], "6.7 [5.8, 7.6]");
  EXPECT_EQ(t[6], "5.1 [4.2, 12.6]");
  EXPECT_EQ(t[7], "0.02");     // Wilcoxon over units: not < 0.01
  EXPECT_EQ(t[8], "0.011");    // paired t over units: not < 0.01 in this draw either
  EXPECT_EQ(t[9], "0.031 (0.031)");
  const std::vector<std::string>& s = rows["fig8 original vs normalised_skeleton"];
  ASSERT_EQ(s.size(), 10u);
  EXPECT_EQ(s[5], "7.1 [5.6, 8.5]");
  EXPECT_EQ(s[8], "0.0086");
  // The 1.0 m column of the distance table.
  EXPECT_EQ(rows["distance original"][2], "60 / 13.4 / 14.4");
  EXPECT_EQ(rows["distance normalised"][2], "60 / 7.1 / 7.7");
  EXPECT_EQ(rows["distance normalised_skeleton"][2], "60 / 6.7 / 7.3");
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
  EXPECT_NE(text.find("variants/original"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir / "docs" / "head_pose.md"));
  fs::remove_all(dir);
}
