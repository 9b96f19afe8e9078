// Conformance suite for the occlusion-tracer role (perspecta::OcclusionTracer).
//
// Any implementation runs the same checks by instantiating the suite in ONE test file
// (other files of the executable may use the scene helpers: see the end of this header),
// as sdk/examples/occlusion_tracer/test_conformance.cpp does for its tracer, verbatim
// (tests/sdk: sdk.occlusion_snippet_is_the_example; built against the installed SDK
// with perspecta::testing by sdk.installed_occlusion_tracer):
//
//   #include <perspecta/testing/conformance/occlusion_tracer.hpp>
//   #include "straight_line_tracer.hpp"
//   using perspecta::testing::conformance::OcclusionTracerConformance;
//   using perspecta::testing::conformance::TracerCase;
//   INSTANTIATE_TEST_SUITE_P(StraightLine, OcclusionTracerConformance,
//       ::testing::Values(TracerCase{"defaults", [] { return std::make_unique<StraightLineTracer>(); }, {}},
//                         TracerCase{"thin", [] { return std::make_unique<StraightLineTracer>(); },
//                                    {{"radius_m", perspecta::ParamValue(0.005)}}}),
//       perspecta::testing::conformance::tracer_case_name);
//
// The scenes are small synthetic clouds: a 1 m x 1 m wall, a person's head (a shell of
// points behind the nose tip), an object's own surface. The contract checked:
// - the role's ports (cloud, heads, objects -> visibility) with their types;
// - an empty cloud leaves every object visible;
// - a wall between the nose tip and an object occludes it, an object in front of the
//   wall stays visible, and the trace stops near the wall;
// - the person's own head (points around the nose tip) does not occlude objects in
//   front; an object straight behind the head is not visible (own head or field of view);
// - the object's own surface points do not occlude it;
// - no heads or no objects give an empty matrix with the right dimensions and ids;
// - NaN points are ignored; a NaN head or object is bad input (InvalidInput);
// - T_R_K is applied to the objects; the result is deterministic;
// - bad input has a defined answer, never a hang or crash (issue 12, issue 16): ends at
//   1e300 m terminate at once with the answer of the whole segment, a zero-length line
//   is visible, a head inside a closed box sees nothing outside it, an object far outside
//   the cloud is visible when nothing lies between.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/node.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct TracerCase {
  std::string name;                                  // suffix of the test names
  std::function<std::unique_ptr<Node>()> make;       // a fresh tracer node
  std::map<std::string, ParamValue> params;          // parameters to set (defaults otherwise)
};

// Keeps GTest from printing the case as bytes.
inline void PrintTo(const TracerCase& c, std::ostream* os) { *os << c.name; }

inline std::string tracer_case_name(const ::testing::TestParamInfo<TracerCase>& info) { return info.param.name; }

// ---- scene helpers ----
// Points of an axis-aligned rectangle x = `x`, y in [y0, y1], z in [z0, z1], every `step` m.
inline void add_wall_x(PointCloud& c, double x, double y0, double y1, double z0, double z1, double step = 0.005) {
  for (double y = y0; y <= y1 + 1e-9; y += step)
    for (double z = z0; z <= z1 + 1e-9; z += step) c.points.emplace_back(float(x), float(y), float(z));
  c.width = int(c.points.size());
}
// Points on a sphere of radius r around `centre` (roughly `n` points, Fibonacci lattice).
inline void add_sphere(PointCloud& c, const Eigen::Vector3d& centre, double r, int n = 2000) {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rad = std::sqrt(1.0 - z * z), phi = golden * i;
    c.points.emplace_back((centre + r * Eigen::Vector3d(rad * std::cos(phi), rad * std::sin(phi), z)).cast<float>());
  }
  c.width = int(c.points.size());
}
// A head at the nose tip `nose` (frame K) looking along `gaze`.
inline HeadPose make_head(int id, const Eigen::Vector3d& nose, const Eigen::Vector3d& gaze) {
  HeadPose h;
  h.id = id;
  const Eigen::Vector3d x = gaze.normalized();
  Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY();
  y.normalize();
  h.T_K_H.linear() << x, y, x.cross(y);
  h.T_K_H.translation() = nose;
  h.centre_K = nose - 0.1 * x;
  return h;
}
inline Object make_object(int id, const std::string& label, const Eigen::Vector3d& p_R, double radius = 0.0) {
  Object o;
  o.id = id;
  o.label = label;
  o.position_R = p_R;
  o.radius = radius;
  return o;
}

class OcclusionTracerConformance : public ::testing::TestWithParam<TracerCase> {
 protected:
  std::shared_ptr<const VisibilityMatrix> run(const PointCloud& cloud, const HeadPoses& heads, const Objects& objects) {
    Harness h(GetParam().make(), "tracer");
    for (const auto& [k, v] : GetParam().params) h.param(k, v);
    h.open();
    h.push("cloud", std::make_shared<PointCloud>(cloud));
    h.push("heads", std::make_shared<HeadPoses>(heads));
    h.push("objects", std::make_shared<Objects>(objects));
    h.tick();
    auto out = h.output<VisibilityMatrix>("visibility");
    EXPECT_TRUE(out) << "no visibility emitted";
    return out;
  }
  // One head at the origin looking along +x; objects in front of and behind a wall at x = 1.
  static HeadPoses one_head() {
    HeadPoses hp;
    hp.index = 7;
    hp.heads.push_back(make_head(3, {0, 0, 0}, {1, 0, 0}));
    return hp;
  }
  static Objects wall_objects() {
    Objects o;
    o.objects.push_back(make_object(10, "behind_wall", {2.0, 0.0, 0.0}));
    o.objects.push_back(make_object(11, "before_wall", {0.6, 0.1, 0.0}));
    o.objects.push_back(make_object(12, "beside_wall", {2.0, 1.5, 0.0}));
    return o;
  }
  static PointCloud wall_cloud() {
    PointCloud c;
    add_wall_x(c, 1.0, -0.5, 0.5, -0.5, 0.5);
    return c;
  }
};

// Define PERSPECTA_CONFORMANCE_HELPERS_ONLY before including this header in further
// files of the same test executable to get the helpers without the test definitions.
#ifndef PERSPECTA_CONFORMANCE_HELPERS_ONLY

TEST_P(OcclusionTracerConformance, DeclaresTheRolePorts) {
  Harness h(GetParam().make());
  const Spec& s = h.spec();
  ASSERT_NE(s.find_input("cloud"), nullptr);
  ASSERT_NE(s.find_input("heads"), nullptr);
  ASSERT_NE(s.find_input("objects"), nullptr);
  ASSERT_NE(s.find_output("visibility"), nullptr);
  EXPECT_EQ(s.find_input("cloud")->type, std::string(PointCloud::kType));
  EXPECT_EQ(s.find_input("heads")->type, std::string(HeadPoses::kType));
  EXPECT_EQ(s.find_input("objects")->type, std::string(Objects::kType));
  EXPECT_EQ(s.find_output("visibility")->type, std::string(VisibilityMatrix::kType));
  EXPECT_FALSE(s.description().empty());
}

TEST_P(OcclusionTracerConformance, EmptyCloudLeavesEverythingVisible) {
  auto m = run(PointCloud{}, one_head(), wall_objects());
  ASSERT_TRUE(m);
  ASSERT_EQ(m->heads, 1);
  ASSERT_EQ(m->objects, 3);
  ASSERT_EQ(m->traces.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(m->visible(0, i)) << m->object_labels[std::size_t(i)];
}

TEST_P(OcclusionTracerConformance, WallOccludesWhatIsBehindIt) {
  auto m = run(wall_cloud(), one_head(), wall_objects());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 7);
  EXPECT_EQ(m->head_ids, std::vector<int>{3});
  EXPECT_EQ(m->object_ids, (std::vector<int>{10, 11, 12}));
  EXPECT_EQ(m->object_labels[0], "behind_wall");
  EXPECT_FALSE(m->visible(0, 0)) << "object behind the wall";
  EXPECT_TRUE(m->visible(0, 1)) << "object in front of the wall";
  EXPECT_TRUE(m->visible(0, 2)) << "object beside the wall";
  // The occluded trace stopped at the wall, not at the object.
  EXPECT_NEAR(m->at(0, 0).end_K.x(), 1.0, 0.1);
  EXPECT_TRUE(m->at(0, 0).from_K.isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(m->at(0, 0).to_K.isApprox(Eigen::Vector3d(2, 0, 0)));
}

TEST_P(OcclusionTracerConformance, OwnHeadDoesNotOccludeWhatIsInFront) {
  PointCloud c;
  // The face and skull: a sphere of radius 0.1 m whose front touches the nose tip.
  add_sphere(c, {-0.1, 0, 0}, 0.1, 3000);
  Objects o;
  o.objects.push_back(make_object(1, "ahead", {1.0, 0.0, -0.3}));      // on a table, lower than the eyes
  o.objects.push_back(make_object(2, "ahead_left", {0.8, 0.5, -0.4}));
  o.objects.push_back(make_object(3, "behind", {-1.0, 0.0, 0.0}));     // straight behind the head
  auto m = run(c, one_head(), o);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->visible(0, 0));
  EXPECT_TRUE(m->visible(0, 1));
  EXPECT_FALSE(m->visible(0, 2)) << "an object straight behind the head cannot be seen";
}

TEST_P(OcclusionTracerConformance, ObjectsOwnSurfaceDoesNotOccludeIt) {
  PointCloud c;
  add_sphere(c, {1.5, 0.2, -0.2}, 0.05, 2000);
  Objects o;
  o.objects.push_back(make_object(1, "ball", {1.5, 0.2, -0.2}, 0.05));
  auto m = run(c, one_head(), o);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->visible(0, 0));
}

TEST_P(OcclusionTracerConformance, NoHeadsOrNoObjectsGiveAnEmptyMatrix) {
  auto none = run(wall_cloud(), HeadPoses{}, wall_objects());
  ASSERT_TRUE(none);
  EXPECT_EQ(none->heads, 0);
  EXPECT_EQ(none->objects, 3);
  EXPECT_TRUE(none->traces.empty());
  EXPECT_EQ(none->object_ids.size(), 3u);
  auto empty = run(wall_cloud(), one_head(), Objects{});
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->heads, 1);
  EXPECT_EQ(empty->objects, 0);
  EXPECT_TRUE(empty->traces.empty());
  EXPECT_EQ(empty->head_ids, std::vector<int>{3});
}

TEST_P(OcclusionTracerConformance, NanPointsAreIgnored) {
  PointCloud c = wall_cloud();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // NaN points in between, as an organised cloud keeps its invalid pixels.
  for (int i = 0; i < 500; ++i) c.points.insert(c.points.begin() + i * 7, Eigen::Vector3f(nan, nan, nan));
  c.points.emplace_back(nan, 0.0f, 0.0f);
  c.points.emplace_back(0.5f, nan, 0.0f);
  c.points.emplace_back(std::numeric_limits<float>::infinity(), 0.0f, 0.0f);
  c.width = int(c.points.size());
  auto m = run(c, one_head(), wall_objects());
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->visible(0, 0));
  EXPECT_TRUE(m->visible(0, 1));
  EXPECT_TRUE(m->visible(0, 2));
}

TEST_P(OcclusionTracerConformance, NonFiniteHeadOrObjectIsBadInput) {
  HeadPoses hp = one_head();
  hp.heads[0].T_K_H.translation().x() = std::numeric_limits<double>::quiet_NaN();
  Harness h(GetParam().make(), "tracer");
  for (const auto& [k, v] : GetParam().params) h.param(k, v);
  h.open();
  h.push("cloud", std::make_shared<PointCloud>(wall_cloud()));
  h.push("heads", std::make_shared<HeadPoses>(hp));
  h.push("objects", std::make_shared<Objects>(wall_objects()));
  EXPECT_THROW(h.tick(), InvalidInput);
}

TEST_P(OcclusionTracerConformance, ObjectsAreTakenFromTheRobotFrame) {
  // Camera 0.575 m above R, pitched 26 degrees down; objects given in R.
  HeadPoses hp = one_head();
  hp.T_R_K = camera_mount(0.575, deg2rad(26.0));
  Objects o;
  const Eigen::Vector3d behind_K(2.0, 0.0, 0.0), before_K(0.6, 0.1, 0.0);
  o.objects.push_back(make_object(1, "behind_wall", hp.T_R_K * behind_K));
  o.objects.push_back(make_object(2, "before_wall", hp.T_R_K * before_K));
  auto m = run(wall_cloud(), hp, o);
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->visible(0, 0));
  EXPECT_TRUE(m->visible(0, 1));
  EXPECT_TRUE(m->at(0, 0).to_K.isApprox(behind_K, 1e-9));
}

TEST_P(OcclusionTracerConformance, SeveralHeadsAreTracedHeadMajor) {
  HeadPoses hp;
  hp.heads.push_back(make_head(1, {0, 0, 0}, {1, 0, 0}));     // wall between it and the object
  hp.heads.push_back(make_head(2, {0, 2.0, 0}, {1, -0.5, 0}));  // sees past the wall's edge
  Objects o;
  o.objects.push_back(make_object(5, "target", {2.0, 0.0, 0.0}));
  o.objects.push_back(make_object(6, "near", {0.5, 0.5, 0.0}));
  auto m = run(wall_cloud(), hp, o);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->traces.size(), 4u);
  EXPECT_FALSE(m->visible(0, 0));
  EXPECT_TRUE(m->visible(0, 1));
  EXPECT_TRUE(m->visible(1, 0));
  EXPECT_TRUE(m->visible(1, 1));
  EXPECT_EQ(m->head_ids, (std::vector<int>{1, 2}));
}

TEST_P(OcclusionTracerConformance, IsDeterministic) {
  PointCloud c = wall_cloud();
  add_sphere(c, {-0.1, 0, 0}, 0.1);
  auto a = run(c, one_head(), wall_objects());
  auto b = run(c, one_head(), wall_objects());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->content_hash(), b->content_hash());
}

TEST_P(OcclusionTracerConformance, FarEndsTerminateWithTheAnswerOfTheWholeSegment) {
  Objects o;
  o.objects.push_back(make_object(1, "far_behind_wall", {1e300, 0.0, 0.0}));
  o.objects.push_back(make_object(2, "far_beside_wall", {1e300, 1e300, 0.0}));
  o.objects.push_back(make_object(3, "far_right", {1e12, -1e12, -1e11}));
  auto m = run(wall_cloud(), one_head(), o);
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->visible(0, 0)) << "the wall lies between";
  EXPECT_TRUE(m->visible(0, 1)) << "nothing lies between";
  EXPECT_TRUE(m->visible(0, 2)) << "nothing lies between";
  HeadPoses far;
  far.heads.push_back(make_head(4, {1e300, 0, 0}, {-1, 0, 0}));
  Objects near;
  near.objects.push_back(make_object(5, "before_wall", {0.5, 0.0, 0.0}));
  auto f = run(wall_cloud(), far, near);
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->visible(0, 0)) << "a line from 1e300 m through the wall";
}

TEST_P(OcclusionTracerConformance, ZeroLengthLineIsVisible) {
  Objects o;
  o.objects.push_back(make_object(1, "at_the_nose", {0.0, 0.0, 0.0}));
  auto m = run(wall_cloud(), one_head(), o);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->visible(0, 0));
  EXPECT_TRUE(m->at(0, 0).end_K.allFinite());
}

TEST_P(OcclusionTracerConformance, HeadInsideAClosedBoxSeesNothingOutside) {
  PointCloud c;
  // A closed 0.6 m box around the head (walls 0.3 m from the nose tip, beyond the clearance).
  for (double s : {-0.3, 0.3}) {
    add_wall_x(c, s, -0.3, 0.3, -0.3, 0.3);
    for (double u = -0.3; u <= 0.3 + 1e-9; u += 0.005)
      for (double v = -0.3; v <= 0.3 + 1e-9; v += 0.005) {
        c.points.emplace_back(float(u), float(s), float(v));
        c.points.emplace_back(float(u), float(v), float(s));
      }
  }
  c.width = int(c.points.size());
  auto m = run(c, one_head(), wall_objects());
  ASSERT_TRUE(m);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(m->visible(0, i)) << m->object_labels[std::size_t(i)];
}

TEST_P(OcclusionTracerConformance, ObjectFarOutsideTheCloudIsVisibleWhenNothingLiesBetween) {
  Objects o;
  o.objects.push_back(make_object(1, "outside", {6.0, 4.0, 2.0}));
  o.objects.push_back(make_object(2, "outside_behind_wall", {6.0, 0.0, 0.0}));
  auto m = run(wall_cloud(), one_head(), o);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->visible(0, 0));
  EXPECT_FALSE(m->visible(0, 1));
}

#endif  // PERSPECTA_CONFORMANCE_HELPERS_ONLY

}  // namespace perspecta::testing::conformance
