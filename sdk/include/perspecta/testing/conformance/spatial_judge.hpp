// Conformance suite for the spatial-judge role (perspecta::SpatialJudge).
//
// Instantiate it in ONE test file of an implementation:
//
//   #include "perspecta/testing/conformance/spatial_judge.hpp"
//   using perspecta::testing::conformance::JudgeCase;
//   using perspecta::testing::conformance::SpatialJudgeConformance;
//   INSTANTIATE_TEST_SUITE_P(LeftRight, SpatialJudgeConformance,
//       ::testing::Values(JudgeCase{"default", [] { return std::make_unique<MyJudge>(); }, {}}),
//       perspecta::testing::conformance::judge_case_name);
//
// The contract checked (with the implementation's default parameters, whose central
// sector must be narrower than 20 degrees each side and wider than 2):
// - the role's ports (heads, objects -> sides) with their types;
// - straight ahead is central; 45 degrees to the person's left (+y of H) is left, to the
//   right is right; behind-left is left and behind-right is right (sign of the azimuth);
// - the head's orientation and T_R_K are applied (Eq. 14): a person facing the robot has
//   left and right mirrored with respect to the robot;
// - the azimuth reported is atan2(o_y, o_x) in the head frame;
// - no heads or no objects give an empty matrix; a NaN head is bad input (InvalidInput);
// - the result is deterministic.
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/node.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct JudgeCase {
  std::string name;
  std::function<std::unique_ptr<Node>()> make;
  std::map<std::string, ParamValue> params;
};
inline void PrintTo(const JudgeCase& c, std::ostream* os) { *os << c.name; }
inline std::string judge_case_name(const ::testing::TestParamInfo<JudgeCase>& info) { return info.param.name; }

class SpatialJudgeConformance : public ::testing::TestWithParam<JudgeCase> {
 protected:
  std::shared_ptr<const SideMatrix> run(const HeadPoses& heads, const Objects& objects) {
    Harness h(GetParam().make(), "judge");
    for (const auto& [k, v] : GetParam().params) h.param(k, v);
    h.open();
    h.push("heads", std::make_shared<HeadPoses>(heads));
    h.push("objects", std::make_shared<Objects>(objects));
    h.tick();
    auto out = h.output<SideMatrix>("sides");
    EXPECT_TRUE(out) << "no sides emitted";
    return out;
  }
  // A head at `nose_R` (robot frame, camera frame K = R) with the given yaw.
  static HeadPose head_R(int id, const Eigen::Vector3d& nose, double yaw_deg) {
    HeadPose h;
    h.id = id;
    h.T_K_H = pose_from_ypr(nose, deg2rad(yaw_deg), 0.0, 0.0);
    h.centre_K = nose;
    return h;
  }
  // Objects at the given azimuths (degrees, person's frame), 1 m away, for a head at
  // the origin looking along +x.
  static Objects ring(const std::vector<double>& azimuths_deg) {
    Objects o;
    int id = 0;
    for (double a : azimuths_deg) {
      Object ob;
      ob.id = id++;
      ob.label = "at" + std::to_string(int(a));
      ob.position_R = Eigen::Vector3d(std::cos(deg2rad(a)), std::sin(deg2rad(a)), -0.2);
      o.objects.push_back(ob);
    }
    return o;
  }
};

// Define PERSPECTA_CONFORMANCE_HELPERS_ONLY before including this header in further
// files of the same test executable to get the helpers without the test definitions.
#ifndef PERSPECTA_CONFORMANCE_HELPERS_ONLY

TEST_P(SpatialJudgeConformance, DeclaresTheRolePorts) {
  Harness h(GetParam().make());
  const Spec& s = h.spec();
  ASSERT_NE(s.find_input("heads"), nullptr);
  ASSERT_NE(s.find_input("objects"), nullptr);
  ASSERT_NE(s.find_output("sides"), nullptr);
  EXPECT_EQ(s.find_input("heads")->type, std::string(HeadPoses::kType));
  EXPECT_EQ(s.find_input("objects")->type, std::string(Objects::kType));
  EXPECT_EQ(s.find_output("sides")->type, std::string(SideMatrix::kType));
  EXPECT_FALSE(s.description().empty());
}

TEST_P(SpatialJudgeConformance, JudgesAroundTheHead) {
  HeadPoses hp;
  hp.index = 4;
  hp.heads.push_back(head_R(1, {0, 0, 0}, 0.0));
  auto m = run(hp, ring({0, 1.5, -1.5, 45, -45, 135, -135, 90, -90}));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->index, 4);
  ASSERT_EQ(m->sides.size(), 9u);
  ASSERT_EQ(m->azimuth_rad.size(), 9u);
  const Side expect[] = {Side::central, Side::central, Side::central, Side::left, Side::right,
                         Side::left,    Side::right,   Side::left,    Side::right};
  for (int i = 0; i < 9; ++i)
    EXPECT_EQ(m->at(0, i), expect[i]) << m->object_labels[std::size_t(i)] << ": " << to_string(m->at(0, i));
  EXPECT_NEAR(m->azimuth_rad[3], deg2rad(45), 1e-9);
  EXPECT_NEAR(m->azimuth_rad[6], deg2rad(-135), 1e-9);
}

TEST_P(SpatialJudgeConformance, SectorBoundaryIsBetweenTwoAndTwentyDegrees) {
  HeadPoses hp;
  hp.heads.push_back(head_R(1, {0, 0, 0}, 0.0));
  auto m = run(hp, ring({2, -2, 20, -20}));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->at(0, 0), Side::central);
  EXPECT_EQ(m->at(0, 1), Side::central);
  EXPECT_EQ(m->at(0, 2), Side::left);
  EXPECT_EQ(m->at(0, 3), Side::right);
}

TEST_P(SpatialJudgeConformance, PersonFacingTheRobotSeesLeftAndRightMirrored) {
  // The robot at the origin looks along +x; a person 1.5 m away faces it (yaw 180).
  // Camera mounted 0.575 m up, 26 degrees down; the head is given in K.
  HeadPoses hp;
  hp.T_R_K = camera_mount(0.575, deg2rad(26));
  HeadPose h = head_R(9, {1.5, 0, 0.4}, 180.0);
  h.T_K_H = hp.T_R_K.inverse() * h.T_K_H;   // head pose given in R, converted to K
  hp.heads.push_back(h);
  Objects o;
  Object a, b, c;
  a.id = 0, a.label = "robot_left", a.position_R = {0.7, 0.4, 0.0};
  b.id = 1, b.label = "between", b.position_R = {0.7, 0.0, 0.0};
  c.id = 2, c.label = "robot_right", c.position_R = {0.7, -0.4, 0.0};
  o.objects = {a, b, c};
  auto m = run(hp, o);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->head_ids, std::vector<int>{9});
  EXPECT_EQ(m->object_ids, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m->at(0, 0), Side::right) << "robot's left is the person's right";
  EXPECT_EQ(m->at(0, 1), Side::central);
  EXPECT_EQ(m->at(0, 2), Side::left);
}

TEST_P(SpatialJudgeConformance, FollowsTheGaze) {
  // Looking 45 degrees to the left makes the object at 45 degrees central, and the one
  // straight ahead of the body right.
  HeadPoses hp;
  hp.heads.push_back(head_R(1, {0, 0, 0}, 45.0));
  auto m = run(hp, ring({45, 0, 90}));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->at(0, 0), Side::central);
  EXPECT_EQ(m->at(0, 1), Side::right);
  EXPECT_EQ(m->at(0, 2), Side::left);
}

TEST_P(SpatialJudgeConformance, NoHeadsOrNoObjectsGiveAnEmptyMatrix) {
  auto a = run(HeadPoses{}, ring({0, 45}));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->heads, 0);
  EXPECT_EQ(a->objects, 2);
  EXPECT_TRUE(a->sides.empty());
  HeadPoses hp;
  hp.heads.push_back(head_R(1, {0, 0, 0}, 0.0));
  auto b = run(hp, Objects{});
  ASSERT_TRUE(b);
  EXPECT_EQ(b->heads, 1);
  EXPECT_EQ(b->objects, 0);
  EXPECT_TRUE(b->sides.empty());
}

TEST_P(SpatialJudgeConformance, NonFiniteHeadIsBadInput) {
  HeadPoses hp;
  hp.heads.push_back(head_R(1, {std::nan(""), 0, 0}, 0.0));
  Harness h(GetParam().make(), "judge");
  for (const auto& [k, v] : GetParam().params) h.param(k, v);
  h.open();
  h.push("heads", std::make_shared<HeadPoses>(hp));
  h.push("objects", std::make_shared<Objects>(ring({0})));
  EXPECT_THROW(h.tick(), InvalidInput);
}

TEST_P(SpatialJudgeConformance, IsDeterministic) {
  HeadPoses hp;
  hp.heads.push_back(head_R(1, {0.2, 0.1, 0}, 30.0));
  hp.heads.push_back(head_R(2, {1.5, 0.0, 0}, 170.0));
  auto a = run(hp, ring({0, 10, -30, 100}));
  auto b = run(hp, ring({0, 10, -30, 100}));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->content_hash(), b->content_hash());
}

#endif  // PERSPECTA_CONFORMANCE_HELPERS_ONLY

}  // namespace perspecta::testing::conformance
