#include <gtest/gtest.h>

#include "perspecta/objects/tabletop.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::objects;

namespace {
// A table top 1.2 m x 1 m at z_R = -0.10 (a 0.75 m table, R 0.85 m above the floor), a box
// and a standing cylinder on it, and the floor; in K of the paper's mounting.
PointCloud table_scene() {
  const Eigen::Isometry3d T_R_K = camera_mount(0.575, deg2rad(26));
  const Eigen::Isometry3d T_K_R = T_R_K.inverse();
  PointCloud c;
  c.T_R_K = T_R_K;
  auto add = [&](const Eigen::Vector3d& p_R, std::array<std::uint8_t, 3> bgr) {
    c.points.push_back((T_K_R * p_R).cast<float>());
    c.colors.push_back(bgr);
  };
  for (double x = 0.45; x < 1.65; x += 0.005)
    for (double y = -0.5; y < 0.5; y += 0.005) add({x, y, -0.10}, {60, 120, 180});
  for (double x = 0.5; x < 2.5; x += 0.02)
    for (double y = -1.5; y < 1.5; y += 0.02) add({x, y, -0.85}, {128, 128, 128});
  // A box 0.10 x 0.16 x 0.06 centred at (1.0, 0.2): its top and front (camera side).
  for (double x = 0.95; x <= 1.05; x += 0.004)
    for (double y = 0.12; y <= 0.28; y += 0.004) add({x, y, -0.04}, {200, 60, 40});
  for (double y = 0.12; y <= 0.28; y += 0.004)
    for (double z = -0.10; z <= -0.04; z += 0.004) add({0.95, y, z}, {200, 60, 40});
  // A cylinder r = 0.04, h = 0.10 at (1.2, -0.2): its front half and top.
  for (double a = -kPi / 2; a <= kPi / 2; a += 0.05)
    for (double z = -0.10; z <= 0.0; z += 0.004) add({1.2 - 0.04 * std::cos(a), -0.2 + 0.04 * std::sin(a), z}, {20, 120, 240});
  for (double r = 0; r <= 0.04; r += 0.004)
    for (double a = 0; a < 2 * kPi; a += 0.1) add({1.2 + r * std::cos(a), -0.2 + r * std::sin(a), 0.0}, {20, 120, 240});
  c.width = int(c.points.size());
  return c;
}
}  // namespace

TEST(Tabletop, FindsTheTableAndTheObjectsOnIt) {
  const PointCloud c = table_scene();
  const TabletopResult r = segment_tabletop(c.points, c.colors, c.T_R_K, TabletopOptions{});
  ASSERT_TRUE(r.table_found);
  EXPECT_NEAR(r.table_z_R, -0.10, 0.003);
  ASSERT_EQ(r.clusters.size(), 2u);
  const TabletopCluster& box = r.clusters[0];   // ordered by x
  const TabletopCluster& cyl = r.clusters[1];
  EXPECT_LT((box.centre_R - Eigen::Vector3d(1.0, 0.2, -0.07)).norm(), 0.02) << box.centre_R.transpose();
  EXPECT_LT((cyl.centre_R - Eigen::Vector3d(1.2, -0.2, -0.05)).norm(), 0.02) << cyl.centre_R.transpose();
  EXPECT_NEAR(box.features.height_m, 0.06, 0.01);
  EXPECT_NEAR(cyl.features.height_m, 0.10, 0.01);
  EXPECT_NEAR(std::max(box.features.width_m, box.features.depth_m), 0.16, 0.02);
  EXPECT_NEAR(box.features.mean_bgr[0], 200, 1);
  EXPECT_NEAR(cyl.radius, 0.5 * std::sqrt(0.08 * 0.08 * 2 + 0.1 * 0.1), 0.015);
}

TEST(Tabletop, NoTableNoObjects) {
  PointCloud c = table_scene();
  // Only the floor: nothing in the table band.
  const TabletopResult r = segment_tabletop({}, {}, c.T_R_K, TabletopOptions{});
  EXPECT_FALSE(r.table_found);
  EXPECT_TRUE(r.clusters.empty());
}

TEST(TabletopNode, LearnsFromTruthThenLabels) {
  const auto model = std::filesystem::temp_directory_path() / "perspecta_tabletop_node_model.json";
  std::filesystem::remove(model);
  auto cloud = std::make_shared<PointCloud>(table_scene());
  auto truth = std::make_shared<SceneTruth>();
  Object box, cyl;
  box.id = 7, box.label = "book", box.position_R = {1.0, 0.2, -0.07};
  cyl.id = 8, cyl.label = "cup", cyl.position_R = {1.2, -0.2, -0.05};
  truth->objects.objects = {box, cyl};
  {
    perspecta::testing::Harness learn(std::make_unique<TabletopNode>());
    learn.param("learn_to", model.string()).open();
    learn.push("cloud", cloud).push("truth", truth);
    learn.tick();
    learn.finish();
  }
  ASSERT_TRUE(std::filesystem::exists(model));
  perspecta::testing::Harness h(std::make_unique<TabletopNode>());
  h.param("model", model.string()).open();
  h.push("cloud", cloud);
  h.tick();
  auto out = h.output<Objects>("objects");
  ASSERT_TRUE(out);
  ASSERT_EQ(out->objects.size(), 2u);
  EXPECT_EQ(out->objects[0].label, "book");
  EXPECT_EQ(out->objects[1].label, "cup");
  EXPECT_EQ(out->objects[1].id, 1);
  // Without a model every cluster is an "object".
  perspecta::testing::Harness plain(std::make_unique<TabletopNode>());
  plain.param("classify", ParamValue(false)).open();
  plain.push("cloud", cloud);
  plain.tick();
  EXPECT_EQ(plain.output<Objects>("objects")->objects[0].label, "object");
  // Learning needs the truth.
  perspecta::testing::Harness bad(std::make_unique<TabletopNode>());
  bad.param("learn_to", model.string()).open();
  bad.push("cloud", cloud);
  EXPECT_THROW(bad.tick(), InvalidInput);
}

// Bad input: an empty cloud or a frame without a table gives no objects (not the last
// frame's) and says why in the metrics.
TEST(TabletopNode, EmptyCloudAndNoTableGiveNoObjectsAndSaySo) {
  perspecta::testing::Harness h(std::make_unique<TabletopNode>());
  h.param("classify", ParamValue(false)).open();
  auto metric = [&](const char* name) {
    for (const auto& [k, v] : h.output<Metrics>("metrics")->values)
      if (k == name) return v;
    ADD_FAILURE() << name;
    return -1.0;
  };
  h.push("cloud", std::make_shared<PointCloud>(table_scene()));
  h.tick();
  EXPECT_EQ(h.output<Objects>("objects")->objects.size(), 2u);
  EXPECT_EQ(metric("no_table"), 0.0);
  auto empty = std::make_shared<PointCloud>();
  empty->T_R_K = table_scene().T_R_K;
  h.push("cloud", empty);
  h.tick();
  EXPECT_TRUE(h.output<Objects>("objects")->objects.empty());
  EXPECT_EQ(metric("empty_cloud"), 1.0);
  EXPECT_EQ(metric("no_table"), 1.0);
  // Only the floor: no table.
  PointCloud floor = table_scene();
  const Eigen::Isometry3d T_R_K = floor.T_R_K;
  floor.points.erase(std::remove_if(floor.points.begin(), floor.points.end(),
                                    [&](const Eigen::Vector3f& p) { return (T_R_K * p.cast<double>()).z() > -0.5; }),
                     floor.points.end());
  floor.colors.clear();
  h.push("cloud", std::make_shared<PointCloud>(floor));
  h.tick();
  EXPECT_TRUE(h.output<Objects>("objects")->objects.empty());
  EXPECT_EQ(metric("empty_cloud"), 0.0);
  EXPECT_EQ(metric("no_table"), 1.0);
  // The table again: the same objects keep their ids.
  h.push("cloud", std::make_shared<PointCloud>(table_scene()));
  h.tick();
  const auto back = h.output<Objects>("objects");
  ASSERT_EQ(back->objects.size(), 2u);
  EXPECT_EQ(back->objects[0].id, 0);
  EXPECT_EQ(back->objects[1].id, 1);
}

// Clusters at a person's head are not objects.
TEST(TabletopNode, ClustersAtAHeadAreDropped) {
  PointCloud c = table_scene();
  auto heads = std::make_shared<HeadPoses>();
  HeadPose h0;
  h0.centre_K = c.T_R_K.inverse() * Eigen::Vector3d(1.2, -0.35, 0.3);   // above and beside the cylinder
  heads->heads.push_back(h0);
  heads->T_R_K = c.T_R_K;
  perspecta::testing::Harness h(std::make_unique<TabletopNode>());
  h.param("classify", ParamValue(false)).open();
  h.push("cloud", std::make_shared<PointCloud>(c)).push("heads", heads);
  h.tick();
  const auto out = h.output<Objects>("objects");
  ASSERT_EQ(out->objects.size(), 1u);
  EXPECT_NEAR(out->objects[0].position_R.x(), 1.0, 0.02);
}

// A "head" low over the table (an object the head-pose estimator took for a head, as the toy
// of the Fig. 7 scene) is no person: the object under it stays.
TEST(Tabletop, AHeadLowOverTheTableIsAnObjectNotAPerson) {
  const PointCloud c = table_scene();
  const std::vector<Eigen::Vector3d> toy_head{{1.2, -0.2, -0.05}};   // at the cylinder's centre
  const TabletopResult r = segment_tabletop(c.points, c.colors, c.T_R_K, TabletopOptions{}, toy_head);
  EXPECT_EQ(r.clusters.size(), 2u);
  EXPECT_EQ(r.heads_on_table, 1u);
  EXPECT_EQ(r.person_parts, 0u);
  // A real head 0.4 m above the table there takes the cylinder with it.
  const TabletopResult p = segment_tabletop(c.points, c.colors, c.T_R_K, TabletopOptions{}, {{1.2, -0.35, 0.3}});
  EXPECT_EQ(p.clusters.size(), 1u);
  EXPECT_EQ(p.heads_on_table, 0u);
}

// Object permanence through the node: the cylinder hidden behind something the camera sees
// is reported at its last place with its id and confidence 0; once its place is in plain
// view and empty, it is not.
TEST(TabletopNode, AHiddenObjectIsRememberedAnEmptyPlaceIsNot) {
  perspecta::testing::Harness h(std::make_unique<TabletopNode>());
  h.param("classify", ParamValue(false)).param("remember_frames", 5).open();
  auto metric = [&](const char* name) {
    for (const auto& [k, v] : h.output<Metrics>("metrics")->values)
      if (k == name) return v;
    ADD_FAILURE() << name;
    return -1.0;
  };
  const PointCloud full = table_scene();
  h.push("cloud", std::make_shared<PointCloud>(full));
  h.tick();
  const auto first = h.output<Objects>("objects");
  ASSERT_EQ(first->objects.size(), 2u);
  const int cylinder_id = first->objects[1].id;   // ordered by x: the box (x 1.0), the cylinder (x 1.2)
  // The cylinder's points removed (in R: within 6 cm of its axis, above the table).
  const Eigen::Isometry3d T_R_K = full.T_R_K;
  PointCloud without = full;
  without.points.clear();
  without.colors.clear();
  for (std::size_t i = 0; i < full.points.size(); ++i) {
    const Eigen::Vector3d p = T_R_K * full.points[i].cast<double>();
    if ((p.head<2>() - Eigen::Vector2d(1.2, -0.2)).norm() < 0.06 && p.z() > -0.095) continue;
    without.points.push_back(full.points[i]);
    without.colors.push_back(full.colors[i]);
  }
  // Hidden: a 6 x 6 cm patch halfway along the camera's line of sight to it (in K).
  PointCloud hidden = without;
  const Eigen::Vector3d c_K = T_R_K.inverse() * Eigen::Vector3d(1.2, -0.2, -0.05);
  const Eigen::Vector3d mid = 0.5 * c_K, u = c_K.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d v = c_K.cross(u).normalized();
  for (double a = -0.03; a <= 0.03; a += 0.004)
    for (double b = -0.03; b <= 0.03; b += 0.004) {
      hidden.points.push_back((mid + a * u + b * v).cast<float>());
      hidden.colors.push_back({90, 90, 90});
    }
  h.push("cloud", std::make_shared<PointCloud>(hidden));
  h.tick();
  const auto remembered = h.output<Objects>("objects");
  EXPECT_EQ(metric("remembered"), 1.0);
  bool found = false;
  for (const Object& o : remembered->objects)
    if (o.id == cylinder_id) {
      found = true;
      EXPECT_EQ(o.confidence, 0.0);   // not observed in this frame
      EXPECT_LT((o.position_R - first->objects[1].position_R).norm(), 1e-9);
    }
  EXPECT_TRUE(found);
  // In plain view and empty: the cylinder has left.
  h.push("cloud", std::make_shared<PointCloud>(without));
  h.tick();
  EXPECT_EQ(metric("remembered"), 0.0);
  for (const Object& o : h.output<Objects>("objects")->objects) EXPECT_NE(o.id, cylinder_id);
}
