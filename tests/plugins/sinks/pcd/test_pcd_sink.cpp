// sink.pcd: clouds written as PCD and read back with PCL.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <limits>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/pcd_writer.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sinks;

fs::path fresh_dir(const std::string& name) { return perspecta::testing::fresh_test_dir("sink-pcd", name); }

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A 4x3 organized coloured cloud with one NaN point.
std::shared_ptr<PointCloud> organized_cloud(float shift = 0.0f) {
  auto c = std::make_shared<PointCloud>();
  c->width = 4;
  c->height = 3;
  for (int i = 0; i < 12; ++i) {
    c->points.emplace_back(1.0f + 0.1f * i + shift, 0.2f - 0.05f * i, 0.3f);
    c->colors.push_back({std::uint8_t(10 * i), std::uint8_t(100), std::uint8_t(200 - i)});
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c->points[5] = {nan, nan, nan};
  return c;
}

TEST(PcdWriter, OrganizedColourCloudRoundTripsThroughPcl) {
  const fs::path d = fresh_dir("roundtrip");
  const auto c = organized_cloud();
  write_pcd(d / "a.pcd", *c, false, PcdCoordinates::body);
  pcl::PointCloud<pcl::PointXYZRGB> back;
  ASSERT_EQ(pcl::io::loadPCDFile(d / "a.pcd", back), 0);
  EXPECT_EQ(back.width, 4u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_FALSE(back.is_dense);
  EXPECT_TRUE(std::isnan(back.points[5].x));
  for (int i : {0, 7, 11}) {
    EXPECT_FLOAT_EQ(back.points[i].x, c->points[i].x());
    EXPECT_FLOAT_EQ(back.points[i].y, c->points[i].y());
    EXPECT_EQ(back.points[i].b, c->colors[i][0]);
    EXPECT_EQ(back.points[i].r, c->colors[i][2]);
  }
  const std::string text = bytes_of(d / "a.pcd");
  EXPECT_NE(text.find("FIELDS x y z rgb"), std::string::npos);
  EXPECT_NE(text.find("DATA binary\n"), std::string::npos);
}

TEST(PcdWriter, OpticalCoordinatesAndCompression) {
  const fs::path d = fresh_dir("optical");
  PointCloud c;
  c.points = {Eigen::Vector3f(2.0f, 0.5f, -0.25f)};  // body: 2 m ahead, 0.5 left, 0.25 down
  c.width = 1;
  write_pcd(d / "o.pcd", c, true, PcdCoordinates::optical);
  pcl::PointCloud<pcl::PointXYZ> back;
  ASSERT_EQ(pcl::io::loadPCDFile(d / "o.pcd", back), 0);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_FLOAT_EQ(back.points[0].x, -0.5f);  // right
  EXPECT_FLOAT_EQ(back.points[0].y, 0.25f);  // down
  EXPECT_FLOAT_EQ(back.points[0].z, 2.0f);   // forward
  EXPECT_NE(bytes_of(d / "o.pcd").find("DATA binary_compressed"), std::string::npos);
}

TEST(PcdWriter, EmptyCloudIsAValidPcd) {
  const fs::path d = fresh_dir("empty");
  write_pcd(d / "e.pcd", PointCloud{}, false, PcdCoordinates::body);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  EXPECT_EQ(reader.readHeader((d / "e.pcd").string(), blob), 0);
  EXPECT_EQ(blob.width * blob.height, 0u);
}

TEST(PcdSink, OneFilePerPortAndTickDeterministically) {
  const fs::path d = fresh_dir("node");
  for (const char* run : {"a", "b"}) {
    perspecta::testing::Harness h(std::make_unique<PcdSink>(), "clouds");
    h.param("path", (d / run).string()).open();
    h.push("cloud", organized_cloud()).push("map", organized_cloud(1.0f));
    h.tick();
    h.push("cloud", organized_cloud(2.0f));
    h.tick();
    h.finish();
  }
  for (const char* f : {"cloud_000000.pcd", "map_000000.pcd", "cloud_000001.pcd"}) {
    ASSERT_TRUE(fs::exists(d / "a" / f)) << f;
    EXPECT_EQ(bytes_of(d / "a" / f), bytes_of(d / "b" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(d / "a" / "map_000001.pcd"));
  pcl::PointCloud<pcl::PointXYZRGB> back;
  ASSERT_EQ(pcl::io::loadPCDFile(d / "a" / "cloud_000001.pcd", back), 0);
  EXPECT_FLOAT_EQ(back.points[0].x, 3.0f);
}

TEST(PcdSink, UnwritableFolderIsRejected) {
  const fs::path d = fresh_dir("unwritable");
  std::ofstream(d / "file").put('x');
  perspecta::testing::Harness h(std::make_unique<PcdSink>(), "clouds");
  h.param("path", (d / "file" / "sub").string());
  EXPECT_THROW(h.open(), InvalidInput);
  EXPECT_THROW(write_pcd(d / "file" / "x.pcd", *organized_cloud(), false, PcdCoordinates::body), InvalidInput);
}

}  // namespace

// The sink role's conformance suite (perspecta/testing/conformance/sink.hpp).
#include "../sink_test_messages.hpp"
#include "perspecta/testing/conformance/sink.hpp"

using perspecta::testing::conformance::SinkConformance;

INSTANTIATE_TEST_SUITE_P(Pcd, SinkConformance,
                         ::testing::Values(perspecta::testing::conformance::SinkCase{
                             "pcd", [] { return std::make_unique<PcdSink>(); },
                             [](perspecta::testing::Harness& h, int t) {
                               h.push("cloud", perspecta_test::sink_tick(t).cloud);
                             }}),
                         perspecta::testing::conformance::sink_case_name);
