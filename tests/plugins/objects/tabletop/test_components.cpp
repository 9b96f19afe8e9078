// The parts of objects.tabletop: table plane, voxel clusters, person filter, tracker.
#include <random>

#include <gtest/gtest.h>

#include "perspecta/geometry.hpp"
#include "perspecta/objects/object_tracker.hpp"
#include "perspecta/objects/person_filter.hpp"
#include "perspecta/objects/table_plane.hpp"
#include "perspecta/objects/tabletop.hpp"
#include "perspecta/objects/voxel_clusters.hpp"

using namespace perspecta;
using namespace perspecta::objects;

namespace {
std::vector<Eigen::Vector3f> grid(double x0, double x1, double y0, double y1, double z, double step) {
  std::vector<Eigen::Vector3f> p;
  for (double x = x0; x < x1; x += step)
    for (double y = y0; y < y1; y += step) p.emplace_back(float(x), float(y), float(z));
  return p;
}
}  // namespace

TEST(TablePlane, FindsTheDensestHorizontalPlaneAndItsOutline) {
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.f, 0.003f);
  auto pts = grid(0.45, 1.65, -0.5, 0.5, -0.10, 0.01);   // the table top, 12,000 points
  for (auto& p : pts) p.z() += noise(rng);
  // A body slice at the table's height 0.3 m beyond its far edge (not the table), and a wall.
  for (const auto& p : grid(1.95, 2.05, -0.2, 0.2, -0.10, 0.01)) pts.push_back(p);
  for (double z = -0.6; z < 0.4; z += 0.01)
    for (double y = -2; y < 2; y += 0.05) pts.emplace_back(3.0f, float(y), float(z));
  const TablePlane t = find_table_plane(pts, TablePlaneOptions{});
  ASSERT_TRUE(t.found);
  EXPECT_NEAR(t.table_z(), -0.10, 0.002);
  EXPECT_NEAR(t.coeff.x(), 0.0, 0.01);
  EXPECT_TRUE(t.inside({1.0, 0.0}));
  EXPECT_TRUE(t.inside({0.5, 0.45}));
  EXPECT_FALSE(t.inside({2.0, 0.0}));   // the body slice is not part of the outline
  EXPECT_FALSE(t.inside({1.0, 0.6}));
  EXPECT_GE(t.points, 11000u);
}

TEST(TablePlane, ATiltedPlaneBeyondTheLimitIsNoTable) {
  std::vector<Eigen::Vector3f> pts;
  for (auto p : grid(0.45, 1.65, -0.5, 0.5, 0.0, 0.01)) {
    p.z() = -0.1f + 0.35f * (p.x() - 1.0f);   // 19 degrees
    pts.push_back(p);
  }
  EXPECT_FALSE(find_table_plane(pts, TablePlaneOptions{}).found);
  EXPECT_FALSE(find_table_plane({}, TablePlaneOptions{}).found);
}

TEST(TablePlane, AHorizontalSliceOfAWallIsNoTable) {
  // The camera facing a wall (x = 2 m): every height band of it is a dense, horizontal,
  // 1-2 cm wide strip of points.
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.003f);   // depth noise
  std::vector<Eigen::Vector3f> pts;
  for (double y = -1.5; y < 1.5; y += 0.003)
    for (double z = -0.6; z < 0.4; z += 0.003) pts.emplace_back(2.0f + noise(rng), float(y), float(z));
  EXPECT_FALSE(find_table_plane(pts, TablePlaneOptions{}).found);
  EXPECT_NEAR(hull_width({{0, 0}, {2, 0}, {2, 0.05}, {0, 0.05}}), 0.05, 1e-12);
}

TEST(TablePlane, InsideWithAMarginReachesPastTheOutline) {
  TablePlane t;
  t.hull = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(t.inside({0.5, 0.5}));
  EXPECT_FALSE(t.inside({1.04, 0.5}));
  EXPECT_TRUE(t.inside({1.04, 0.5}, 0.05));
  EXPECT_FALSE(t.inside({1.06, 0.5}, 0.05));
  EXPECT_FALSE(t.inside({0.5, -0.06}, 0.05));
}

TEST(ConvexHull, CounterClockwiseWithoutInnerOrCollinearPoints) {
  const auto h = convex_hull({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}});
  ASSERT_EQ(h.size(), 4u);
  double area = 0;
  for (std::size_t k = 0; k < h.size(); ++k) area += h[k].x() * h[(k + 1) % 4].y() - h[(k + 1) % 4].x() * h[k].y();
  EXPECT_NEAR(area / 2, 1.0, 1e-12);   // positive: counter-clockwise
}

TEST(VoxelClusters, SeparatesObjectsByGapsAndDropsSmallOnes) {
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : grid(0.0, 0.1, 0.0, 0.1, 0.0, 0.005)) pts.push_back(p);    // 400 points
  for (const auto& p : grid(0.15, 0.25, 0.0, 0.1, 0.0, 0.005)) pts.push_back(p);  // 5 cm away: another
  for (const auto& p : grid(0.5, 0.51, 0.0, 0.01, 0.0, 0.005)) pts.push_back(p);  // 4 points: too small
  pts.emplace_back(std::nanf(""), 0.f, 0.f);
  const auto c = voxel_clusters(pts, 0.01, 10);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].size(), 400u);
  EXPECT_EQ(c[1].size(), 400u);
  EXPECT_EQ(c[0].front(), 0);
  // Negative coordinates and a gap below one voxel join.
  std::vector<Eigen::Vector3f> q = grid(-0.1, -0.05, -0.1, 0.0, -0.2, 0.005);
  for (const auto& p : grid(-0.045, 0.0, -0.1, 0.0, -0.2, 0.005)) q.push_back(p);
  EXPECT_EQ(voxel_clusters(q, 0.01, 10).size(), 1u);
}

TEST(VoxelClusters, WithPointGapsObjectsAVoxelApartStayApart) {
  // Two patches 1.15 cm apart (x 0 .. 0.0975 and 0.109 ..) on 1 cm voxels: their points fall
  // in neighbouring voxels, so the voxel rule joins them; with point gaps they stay apart.
  std::vector<Eigen::Vector3f> pts = grid(0.0, 0.1, 0.0, 0.1, 0.0, 0.0025);
  for (const auto& p : grid(0.109, 0.2, 0.0, 0.1, 0.0, 0.0025)) pts.push_back(p);
  EXPECT_EQ(voxel_clusters(pts, 0.01, 10).size(), 1u);
  EXPECT_EQ(voxel_clusters(pts, 0.01, 10, true).size(), 2u);
  // Points 8 mm apart (a sparse row of a far surface) still join with point gaps.
  const auto row = grid(0.0, 0.2, 0.0, 0.001, 0.0, 0.008);
  EXPECT_EQ(voxel_clusters(row, 0.01, 10, true).size(), 1u);
}

TEST(PersonFilter, ClustersAtAHeadOrRisingOutOfTheTableArePeople) {
  const std::vector<Eigen::Vector3d> heads{{2.0, 0.4, 0.35}};
  const double top = -0.10 + 0.45;
  PersonFilterOptions o;
  EXPECT_TRUE(is_person_part({{1.8, 0.45, 0.2f}}, heads, top, o));    // chin / shoulder 0.2 m from the head centre
  EXPECT_FALSE(is_person_part({{1.2, 0.4, -0.05f}}, heads, top, o));  // an object 0.8 m away
  EXPECT_TRUE(is_person_part({{1.2, -0.4, 0.34f}}, {}, top, o));      // reaching the band's top: an arm, a body
  EXPECT_FALSE(is_person_part({{1.2, -0.4, 0.10f}}, {}, top, o));
}

TEST(ObjectTracker, IdsFollowMotionAndSurviveLeavingAndReentering) {
  ObjectTracker t;
  auto ids = t.update({{{1.0, 0.0, 0}, "cup", 1}, {{1.2, 0.3, 0}, "ball", 1}});
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0].id, 0);
  EXPECT_EQ(ids[1].id, 1);
  // Order changes, the cup moves 5 cm: ids follow the objects.
  ids = t.update({{{1.2, 0.3, 0}, "ball", 1}, {{1.05, 0.0, 0}, "cup", 1}});
  EXPECT_EQ(ids[0].id, 1);
  EXPECT_EQ(ids[1].id, 0);
  // The cup leaves for two frames, re-enters 30 cm away: its id again; a new object a new id.
  t.update({{{1.2, 0.3, 0}, "ball", 1}});
  t.update({{{1.2, 0.3, 0}, "ball", 1}});
  ids = t.update({{{1.2, 0.3, 0}, "ball", 1}, {{1.3, -0.2, 0}, "cup", 1}, {{0.8, 0.2, 0}, "book", 1}});
  EXPECT_EQ(ids[1].id, 0);
  EXPECT_EQ(ids[2].id, 2);
  // One misclassified frame does not rename a track.
  ids = t.update({{{1.2, 0.3, 0}, "toy", 0.6}, {{1.3, -0.2, 0}, "cup", 1}, {{0.8, 0.2, 0}, "book", 1}});
  EXPECT_EQ(ids[0].id, 1);
  EXPECT_EQ(ids[0].label, "ball");
  EXPECT_EQ(t.tracks(), 3u);
}

TEST(ObjectTracker, AHiddenObjectIsRememberedAtItsLastPlaceForABoundedTime) {
  TrackerOptions o;
  o.remember_frames = 2;
  ObjectTracker t(o);
  t.update({{{1.0, 0.0, 0}, "cup", 1, 0.05}, {{1.2, 0.3, 0}, "ball", 1, 0.06}});
  // The cup is hidden (something in front of its last place); the ball is seen.
  const auto hidden_cup = [](const Eigen::Vector3d& p, double) { return p.y() < 0.1; };
  t.update({{{1.2, 0.3, 0}, "ball", 1, 0.06}});
  auto r = t.remembered(hidden_cup);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].id, 0);
  EXPECT_EQ(r[0].label, "cup");
  EXPECT_EQ(r[0].frames_unseen, 1);
  EXPECT_DOUBLE_EQ(r[0].radius, 0.05);
  EXPECT_TRUE(r[0].position_R.isApprox(Eigen::Vector3d(1.0, 0.0, 0)));
  t.update({{{1.2, 0.3, 0}, "ball", 1, 0.06}});
  EXPECT_EQ(t.remembered(hidden_cup).size(), 1u);
  // Beyond remember_frames it is no longer reported.
  t.update({{{1.2, 0.3, 0}, "ball", 1, 0.06}});
  EXPECT_TRUE(t.remembered(hidden_cup).empty());
  // It re-appears: its id again.
  const auto ids = t.update({{{1.2, 0.3, 0}, "ball", 1, 0.06}, {{1.01, 0.0, 0}, "cup", 1, 0.05}});
  EXPECT_EQ(ids[1].id, 0);
  // A place in plain view that is empty: the object left, it is not remembered.
  t.update({{{1.2, 0.3, 0}, "ball", 1, 0.06}});
  EXPECT_TRUE(t.remembered([](const Eigen::Vector3d&, double) { return false; }).empty());
  // remember_frames 0: never.
  ObjectTracker never(TrackerOptions{0.1, 1.5, 0});
  never.update({{{1.0, 0.0, 0}, "cup", 1, 0.05}});
  never.update({});
  EXPECT_TRUE(never.remembered(hidden_cup).empty());
}

TEST(HiddenFromCamera, SomethingOnTheLineOfSightHidesTheObject) {
  // The object 1.5 m ahead of the camera (K's x axis), 5 cm radius.
  const Eigen::Vector3d object(1.5, 0, 0);
  // A wall patch at 1 m across the line of sight hides it.
  const auto wall = grid(1.0, 1.0001, -0.05, 0.05, 0.0, 0.0025);   // a row across y at z 0
  EXPECT_TRUE(hidden_from_camera(wall, object, 0.05));
  // The object's own front surface (at 1.45 m) and points behind it do not.
  EXPECT_FALSE(hidden_from_camera(grid(1.45, 1.4501, -0.05, 0.05, 0.0, 0.005), object, 0.05));
  EXPECT_FALSE(hidden_from_camera(grid(1.8, 1.8001, -0.05, 0.05, 0.0, 0.005), object, 0.05));
  // Something beside the line (10 cm off) does not; nor NaN points or too few points.
  EXPECT_FALSE(hidden_from_camera(grid(1.0, 1.0001, 0.1, 0.2, 0.0, 0.005), object, 0.05));
  std::vector<Eigen::Vector3f> few{{1.0f, 0.f, 0.f}, {1.1f, 0.f, 0.f}, {1.2f, 0.f, 0.f}};
  for (int k = 0; k < 20; ++k) few.emplace_back(std::nanf(""), 0.f, 0.f);
  EXPECT_FALSE(hidden_from_camera(few, object, 0.05));
}
