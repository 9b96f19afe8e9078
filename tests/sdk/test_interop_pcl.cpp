// perspecta/interop/pcl.hpp: a cloud in PCL's layout, a PCL filter run on it, and back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <pcl/filters/passthrough.h>
#include <pcl/filters/voxel_grid.h>

#include "perspecta/interop/pcl.hpp"

using namespace perspecta;

namespace {

// A 4 x 3 organised cloud: point (u, v) at (u, v, 1 + u) metres; pixel (1, 1) invalid.
PointCloud organised_cloud() {
  PointCloud c;
  c.index = 42;
  c.frame = "R";
  c.T_R_K.translation() = Eigen::Vector3d(0, 0, 0.575);
  c.width = 4;
  c.height = 3;
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) c.points.emplace_back(float(u), float(v), 1.0f + float(u));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.points[1 * 4 + 1] = Eigen::Vector3f(nan, nan, nan);
  return c;
}

}  // namespace

TEST(InteropPcl, ToPclKeepsPointsShapeAndInvalidPoints) {
  const PointCloud c = organised_cloud();
  const auto p = interop::to_pcl(c);
  ASSERT_EQ(p->size(), 12u);
  EXPECT_EQ(p->width, 4u);
  EXPECT_EQ(p->height, 3u);
  EXPECT_TRUE(p->isOrganized());
  EXPECT_FALSE(p->is_dense);
  EXPECT_EQ(p->header.frame_id, "R");
  EXPECT_EQ(p->header.seq, 42u);
  EXPECT_EQ(p->at(3, 2).x, 3.0f);   // at(column, row)
  EXPECT_EQ(p->at(3, 2).y, 2.0f);
  EXPECT_EQ(p->at(3, 2).z, 4.0f);
  EXPECT_TRUE(std::isnan(p->at(1, 1).x));

  PointCloud flat;
  flat.points = {Eigen::Vector3f(1, 2, 3)};   // width left at 0: unorganised, one point
  const auto q = interop::to_pcl(flat);
  EXPECT_EQ(q->width, 1u);
  EXPECT_EQ(q->height, 1u);
  EXPECT_TRUE(q->is_dense);
}

TEST(InteropPcl, APclFilterRunsOnTheCloudAndComesBack) {
  const PointCloud c = organised_cloud();
  // Keep z in [1.5, 3.5]: the columns u = 1 and u = 2, less the NaN point (PassThrough drops it).
  pcl::PassThrough<pcl::PointXYZ> pass;
  pass.setInputCloud(interop::to_pcl(c));
  pass.setFilterFieldName("z");
  pass.setFilterLimits(1.5f, 3.5f);
  pcl::PointCloud<pcl::PointXYZ> kept;
  pass.filter(kept);
  const PointCloud back = interop::from_pcl(kept, c);
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back.height, 1);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.index, 42);
  EXPECT_EQ(back.frame, "R");
  EXPECT_TRUE(back.T_R_K.isApprox(c.T_R_K));
  for (const auto& p : back.points) {
    EXPECT_TRUE(p.x() == 1.0f || p.x() == 2.0f) << p.transpose();
    EXPECT_EQ(p.z(), 1.0f + p.x());
  }
  EXPECT_FALSE(back.has_colors());

  // A 10 m voxel grid: the five points share one cell, which keeps their centroid.
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  pcl::PointCloud<pcl::PointXYZ> thinned;
  grid.setInputCloud(interop::to_pcl(back));
  grid.setLeafSize(10.0f, 10.0f, 10.0f);
  grid.filter(thinned);
  ASSERT_EQ(thinned.size(), 1u);   // one cell: the centroid of the five points
  EXPECT_NEAR(thinned[0].x, (1 + 1 + 2 + 2 + 2) / 5.0, 1e-6);
  EXPECT_NEAR(thinned[0].z, thinned[0].x + 1.0, 1e-6);
}

TEST(InteropPcl, ColourPointsCarryTheBgrColours) {
  PointCloud c;
  c.points = {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 1, 1)};
  c.colors = {{10, 20, 30}, {200, 100, 0}};   // BGR
  c.width = 2;
  const auto p = interop::to_pcl<pcl::PointXYZRGB>(c);
  EXPECT_EQ(p->at(0).b, 10);
  EXPECT_EQ(p->at(0).g, 20);
  EXPECT_EQ(p->at(0).r, 30);
  const PointCloud back = interop::from_pcl(*p, c);
  EXPECT_EQ(back.colors, c.colors);
  EXPECT_EQ(back.points, c.points);
}

TEST(InteropPcl, InconsistentInputIsAClearError) {
  PointCloud c = organised_cloud();
  c.points.pop_back();
  try {
    interop::to_pcl(c);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("an organised cloud of 4 x 3 has 11 points"), std::string::npos) << e.what();
  }
  PointCloud grey;
  grey.points = {Eigen::Vector3f(0, 0, 1)};
  try {
    interop::to_pcl<pcl::PointXYZRGB>(grey);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("has 0 colours for 1 points"), std::string::npos) << e.what();
  }
}
