// Fig. 8 with the release trees (paper A: p < 0.01), at 1.0 m, through the experiment
// command: the paired test over 30 subject x focal-point units of 6 subjects. Release-tree
// figures do not depend on the project's forest. Two runs gave identical tables (the
// synthetic world's noise is seeded, the forest is deterministic): spread 0; tolerances
// only absorb rounding of the printed table. Needs ${PERSPECTA_DATA}/fanelli-forest/trees
// and ${PERSPECTA_DATA}/makehuman; skips, naming them, without. About 1.5 min.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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
