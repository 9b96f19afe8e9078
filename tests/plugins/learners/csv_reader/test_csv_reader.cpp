#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/csv_demonstrations.hpp"
#include "perspecta/learning/csv_source.hpp"
#include "perspecta/testing/harness.hpp"

namespace fs = std::filesystem;
using namespace perspecta::learning;

namespace {
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / name) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};
void expect_error(const fs::path& f, const std::string& needle, const CsvDemoOptions& o = {}) {
  try {
    read_csv_demonstration(f, o);
    FAIL() << "accepted " << f;
  } catch (const perspecta::InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(f.string()), std::string::npos) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << m;
  }
}
}  // namespace

TEST(CsvDemonstrations, ReadsHeaderTimeAndColumns) {
  TempDir d("perspecta_test_csv1");
  const fs::path f = d.write("demo.csv", "# a comment\nt, x, y,z\n0,1,2,3\n\n0.5,4,5,6\n1.0,7,8,9\n");
  const perspecta::Trajectory t = read_csv_demonstration(f);
  EXPECT_EQ(t.name, "demo");
  EXPECT_EQ(t.dims, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(t.t, (std::vector<double>{0, 0.5, 1.0}));
  ASSERT_EQ(t.samples.rows(), 3);
  EXPECT_EQ(t.samples(2, 1), 8);
  CsvDemoOptions o;
  o.columns = {"z", "x"};
  o.scale = 0.001;
  const perspecta::Trajectory s = read_csv_demonstration(f, o);
  EXPECT_EQ(s.dims, (std::vector<std::string>{"z", "x"}));
  EXPECT_DOUBLE_EQ(s.samples(1, 0), 0.006);
  EXPECT_DOUBLE_EQ(s.samples(1, 1), 0.004);
  // No time column: rate_hz.
  const fs::path g = d.write("notime.csv", "a,b\n1,2\n3,4\n5,6\n");
  CsvDemoOptions r;
  r.rate_hz = 10;
  const perspecta::Trajectory u = read_csv_demonstration(g, r);
  EXPECT_EQ(u.dims.size(), 2u);
  EXPECT_DOUBLE_EQ(u.t[2], 0.2);
}

TEST(CsvDemonstrations, BrokenFilesNameFileAndLine) {
  TempDir d("perspecta_test_csv2");
  expect_error(d.write("empty.csv", ""), "empty");
  expect_error(d.write("header_only.csv", "t,x\n"), "no data rows");
  expect_error(d.write("short_row.csv", "t,x,y\n0,1,2\n1,2\n"), "short_row.csv:3");
  expect_error(d.write("text.csv", "t,x\n0,1\n1,abc\n"), "'abc'");
  expect_error(d.write("nan.csv", "t,x\n0,1\n1,nan\n"), "finite");
  expect_error(d.write("time.csv", "t,x\n0,1\n0,2\n"), "does not increase");
  CsvDemoOptions o;
  o.columns = {"q"};
  expect_error(d.write("cols.csv", "t,x\n0,1\n"), "no column 'q'", o);
  expect_error(d.path / "missing.csv", "cannot open");
}

TEST(CsvSource, FolderInNameOrderWithSelection) {
  TempDir d("perspecta_test_csv3");
  for (int k = 0; k < 4; ++k)
    d.write("demo_" + std::to_string(k) + ".csv", "t,x,y\n0,0," + std::to_string(k) + "\n1,1,1\n2,2,2\n");
  d.write("notes.txt", "ignored");
  perspecta::testing::Harness h(std::make_unique<perspecta::CsvDemoSource>());
  h.param("path", d.path.string()).param("demonstrations", perspecta::ParamValue(std::vector<double>{0, 2}));
  h.open();
  EXPECT_TRUE(h.tick());
  auto sel = h.output<perspecta::TrajectorySet>("demonstrations");
  auto held = h.output<perspecta::TrajectorySet>("held_out");
  ASSERT_TRUE(sel && held);
  ASSERT_EQ(sel->trajectories.size(), 2u);
  EXPECT_EQ(sel->trajectories[1].name, "demo_2");
  EXPECT_EQ(sel->trajectories[1].samples(0, 1), 2);
  ASSERT_EQ(held->trajectories.size(), 2u);
  EXPECT_EQ(held->trajectories[0].name, "demo_1");
  EXPECT_FALSE(h.tick());
}

TEST(CsvSource, MismatchedColumnsAcrossFiles) {
  TempDir d("perspecta_test_csv4");
  d.write("a.csv", "t,x,y\n0,0,0\n1,1,1\n");
  d.write("b.csv", "t,x,z\n0,0,0\n1,1,1\n");
  perspecta::testing::Harness h(std::make_unique<perspecta::CsvDemoSource>());
  h.param("path", d.path.string());
  try {
    h.open();
    FAIL();
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv"), std::string::npos) << e.what();
  }
}

TEST(CsvSource, ASelectedIndexBeyondTheDemonstrationsNamesTheSourceAndTheValidRange) {
  TempDir d("perspecta_test_csv5");
  d.write("a.csv", "t,x\n0,0\n1,1\n");
  d.write("b.csv", "t,x\n0,0\n1,2\n");
  perspecta::testing::Harness h(std::make_unique<perspecta::CsvDemoSource>());
  h.param("path", d.path.string()).param("demonstrations", perspecta::ParamValue(std::vector<double>{1, 2}));
  try {
    h.open();
    FAIL() << "index 2 of 2 demonstrations accepted";
  } catch (const perspecta::InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("index 2 is not one of the demonstrations of " + d.path.string() + " (they are 0..1)"),
              std::string::npos)
        << m;
  }
}

// The source role's conformance suite (perspecta/testing/conformance/source.hpp): the
// demonstrations of a folder are a stream of one item.
#include "perspecta/testing/conformance/source.hpp"

using perspecta::testing::conformance::SourceConformance;
#include "perspecta/testing/temp_dir.hpp"

namespace {
std::string conformance_demos() {
  const auto dir = perspecta::testing::fresh_test_dir("csv", "conformance");
  for (int k = 0; k < 3; ++k)
    std::ofstream(dir / ("demo_" + std::to_string(k) + ".csv")) << "t,x,y\n0,0," << k << "\n1,1,1\n2,2,2\n";
  return dir.string();
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Csv, SourceConformance,
                         ::testing::Values(perspecta::testing::conformance::SourceCase{
                             "csv", [] { return std::make_unique<perspecta::CsvDemoSource>(); }, 1,
                             {{"path", conformance_demos()},
                              {"demonstrations", perspecta::ParamValue(std::vector<double>{2, 0})}}}),
                         perspecta::testing::conformance::source_case_name);
