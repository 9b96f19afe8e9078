#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "perspecta/errors.hpp"
#include "perspecta/sinks/trajectory_plot.hpp"
#include "perspecta/sinks/trajectory_sink.hpp"
#include "perspecta/testing/harness.hpp"

namespace fs = std::filesystem;
using namespace perspecta;

namespace {
Trajectory curve(int k, int n, int dims = 2) {
  Trajectory t;
  t.name = "demo " + std::to_string(k);
  const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int d = 0; d < dims; ++d) t.dims.emplace_back(names[d]);
  t.samples.resize(n, dims);
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / (n - 1);
    t.t.push_back(0.01 * i);
    for (int d = 0; d < dims; ++d) t.samples(i, d) = 0.05 * std::sin(3 * s + d) + 0.001 * k * (d + 1);
  }
  return t;
}
int count_colour(const cv::Mat& img, cv::Vec3b c, int tol) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol && std::abs(p[2] - c[2]) <= tol;
    }
  return n;
}
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(TrajectoryPlot, PathPlotDrawsEverySeries) {
  sinks::TrajectoryPlotData d;
  for (int k = 0; k < 4; ++k) d.demonstrations.push_back(curve(k, 200));
  d.references.push_back(curve(5, 200));
  d.others.emplace_back("baseline", curve(7, 150));
  d.result = curve(2, 300);
  sinks::TrajectoryPlotOptions o;
  o.title = "test";
  o.unit = "mm";
  o.unit_scale = 1000;
  const ColorImage img = sinks::render_trajectory_plot(d, o);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 700);
  const cv::Mat m(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.data.data()));
  EXPECT_GT(count_colour(m, {40, 40, 215}, 10), 500) << "thick red generalised trajectory";
  EXPECT_GT(count_colour(m, {160, 160, 160}, 8), 300) << "grey demonstrations";
  EXPECT_GT(count_colour(m, {60, 150, 40}, 10), 100) << "baseline colour";
  EXPECT_GT(count_colour(m, {0, 0, 0}, 30), 2000) << "axes, ticks and labels";
  const fs::path dir = fresh("perspecta_test_plot");
  sinks::write_png(dir / "p.png", img);
  const cv::Mat back = cv::imread((dir / "p.png").string());
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0);
  fs::remove_all(dir);
}

TEST(TrajectoryPlot, TimePlotForSixDimensions) {
  sinks::TrajectoryPlotData d;
  for (int k = 0; k < 3; ++k) d.demonstrations.push_back(curve(k, 100, 6));
  d.result = curve(1, 120, 6);
  const ColorImage img = sinks::render_trajectory_plot(d, {});
  const cv::Mat m(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.data.data()));
  EXPECT_GT(count_colour(m, {40, 40, 215}, 10), 500);
}

TEST(TrajectoryPlot, RejectsBadInput) {
  EXPECT_THROW(sinks::render_trajectory_plot({}, {}), InvalidInput);
  sinks::TrajectoryPlotData d;
  d.result = curve(0, 50, 2);
  sinks::TrajectoryPlotOptions o;
  o.y_column = 4;
  EXPECT_THROW(sinks::render_trajectory_plot(d, o), InvalidInput);
  d.demonstrations.push_back(curve(0, 50, 3));
  EXPECT_THROW(sinks::render_trajectory_plot(d, {}), InvalidInput);  // column counts differ
  EXPECT_THROW(
      sinks::write_png("/nonexistent/folder/p.png", sinks::render_trajectory_plot({{}, {}, {}, curve(0, 9)}, {})),
      InvalidInput);
}

TEST(TrajectorySink, WritesCsvYamlAndPlotAtFinish) {
  const fs::path dir = fresh("perspecta_test_sink");
  perspecta::testing::Harness h(std::make_unique<sinks::TrajectorySink>(), "sink");
  h.output_dir(dir).param("format", "both").param("unit", "mm").param("name", "result").param("write_demonstrations", true);
  h.open();
  auto demos = std::make_shared<TrajectorySet>();
  for (int k = 0; k < 3; ++k) demos->trajectories.push_back(curve(k, 80));
  h.push("demonstrations", demos);
  h.tick();
  const Trajectory g = curve(1, 90);
  h.push("trajectory", std::make_shared<Trajectory>(g));
  h.finish();
  ASSERT_TRUE(fs::exists(dir / "sink" / "result.png"));
  for (const char* f : {"000.csv", "001.csv", "002.csv"}) EXPECT_TRUE(fs::exists(dir / "sink" / "demonstrations" / f)) << f;
  // CSV: header and values with full precision.
  std::ifstream csv(dir / "sink" / "result.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,x,y");
  int rows = 0;
  while (std::getline(csv, row)) {
    if (rows == 37) {
      std::stringstream ss(row);
      std::string f;
      std::vector<double> v;
      while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
      ASSERT_EQ(v.size(), 3u);
      EXPECT_EQ(v[0], g.t[37]);
      EXPECT_EQ(v[2], g.samples(37, 1));
    }
    ++rows;
  }
  EXPECT_EQ(rows, 90);
  const YAML::Node y = YAML::LoadFile((dir / "sink" / "result.yaml").string());
  EXPECT_EQ(y["samples"].size(), 90u);
  EXPECT_EQ(y["samples"][5][0].as<double>(), g.samples(5, 0));
  fs::remove_all(dir);
}

TEST(TrajectorySink, NothingToWriteIsAClearError) {
  perspecta::testing::Harness h(std::make_unique<sinks::TrajectorySink>(), "sink");
  h.output_dir(fresh("perspecta_test_sink2"));
  h.open();
  h.tick();
  try {
    h.finish();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no trajectory"), std::string::npos) << e.what();
  }
}

// The sink role's conformance suite (perspecta/testing/conformance/sink.hpp): a batch sink
// that writes its files at the end of the stream.
#include "perspecta/testing/conformance/sink.hpp"

using perspecta::testing::conformance::SinkConformance;

INSTANTIATE_TEST_SUITE_P(Trajectory, SinkConformance,
                         ::testing::Values(perspecta::testing::conformance::SinkCase{
                             "trajectory", [] { return std::make_unique<sinks::TrajectorySink>(); },
                             [](perspecta::testing::Harness& h, int t) {
                               h.push("trajectory", std::make_shared<Trajectory>(curve(t, 40)));
                             },
                             perspecta::testing::conformance::SinkOutput::folder,
                             {{"width", std::int64_t(300)}, {"height", std::int64_t(240)}}}),
                         perspecta::testing::conformance::sink_case_name);
