// eval.perception: every stage's error counts, missed and spurious entries are wrong.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/eval/perception_eval.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::eval;

namespace {
HeadPose head(int id, const Eigen::Vector3d& nose, double yaw) {
  HeadPose h;
  h.id = id;
  h.T_K_H = pose_from_ypr(nose, yaw, 0, 0);
  h.centre_K = h.T_K_H * Eigen::Vector3d(-0.1, 0, 0);
  return h;
}
Object object(int id, const char* label, const Eigen::Vector3d& p) {
  Object o;
  o.id = id, o.label = label, o.position_R = p;
  return o;
}

// Truth: two heads, three objects; visibility: all visible but (1, 2); sides: left, central, right.
SceneTruth truth() {
  SceneTruth t;
  t.heads.heads = {head(0, {2, 0.4, 0.3}, kPi), head(1, {2, -0.4, 0.3}, kPi)};
  t.objects.objects = {object(0, "cup", {1.0, -0.3, 0}), object(1, "ball", {1.0, 0, 0}), object(2, "book", {1.0, 0.3, 0})};
  t.visibility.heads = t.sides.heads = 2;
  t.visibility.objects = t.sides.objects = 3;
  t.visibility.head_ids = t.sides.head_ids = {0, 1};
  t.visibility.object_ids = t.sides.object_ids = {0, 1, 2};
  t.visibility.traces.resize(6);
  for (auto& s : t.visibility.traces) s.visible = true;
  t.visibility.at(1, 2).visible = false;
  t.sides.sides = {Side::left, Side::central, Side::right, Side::left, Side::central, Side::right};
  return t;
}

// P over the given heads and objects with S and L copied from the truth where they pair.
PerceptionMatrix perception(const HeadPoses& h, const Objects& o, const std::vector<int>& true_head,
                            const std::vector<int>& true_obj, const SceneTruth& t) {
  PerceptionMatrix P;
  P.heads = int(h.heads.size()), P.objects = int(o.objects.size());
  for (const auto& x : h.heads) P.head_ids.push_back(x.id);
  for (const auto& x : o.objects) P.object_ids.push_back(x.id), P.object_labels.push_back(x.label);
  for (int j = 0; j < P.heads; ++j)
    for (int i = 0; i < P.objects; ++i) {
      PerceptionEntry e;
      if (true_head[std::size_t(j)] >= 0 && true_obj[std::size_t(i)] >= 0) {
        e.visible = t.visibility.visible(true_head[std::size_t(j)], true_obj[std::size_t(i)]);
        e.side = t.sides.at(true_head[std::size_t(j)], true_obj[std::size_t(i)]);
      }
      P.entries.push_back(e);
    }
  return P;
}
}  // namespace

TEST(PerceptionEval, ThePerfectEstimateScoresOne) {
  const SceneTruth t = truth();
  HeadPoses h = t.heads;
  Objects o = t.objects;
  std::swap(o.objects[0], o.objects[2]);   // another order and other ids: paired by position
  for (auto& x : o.objects) x.id += 10;
  const auto P = perception(h, o, {0, 1}, {2, 1, 0}, t);
  const PerceptionScore s = score_perception(P, h, o, t);
  EXPECT_EQ(s.entries, 6);
  EXPECT_DOUBLE_EQ(s.p_accuracy(), 1.0);
  EXPECT_DOUBLE_EQ(s.head_detection(), 1.0);
  EXPECT_DOUBLE_EQ(s.object_recall(), 1.0);
  EXPECT_DOUBLE_EQ(s.label_accuracy(), 1.0);
  EXPECT_NEAR(s.mean_angle_error_deg(), 0.0, 1e-9);
}

TEST(PerceptionEval, MissedSpuriousAndWrongEntriesCount) {
  const SceneTruth t = truth();
  HeadPoses h;
  h.heads = {head(5, {2.02, 0.4, 0.3}, kPi - deg2rad(10))};   // head 1 missed, head 0 off by 10 degrees
  Objects o;
  o.objects = {object(0, "cup", {1.0, -0.3, 0}), object(1, "toy", {1.02, 0, 0}),   // ball mislabelled
               object(2, "object", {1.9, 0.42, 0.1})};                              // a person part
  PerceptionMatrix P = perception(h, o, {0}, {0, 1, -1}, t);
  P.entries[1].side = Side::left;   // the judge got the ball wrong
  const PerceptionScore s = score_perception(P, h, o, t);
  EXPECT_EQ(s.true_heads, 2);
  EXPECT_EQ(s.found_heads, 1);
  EXPECT_NEAR(s.mean_angle_error_deg(), 10.0, 1e-6);
  EXPECT_NEAR(s.mean_yaw_error_deg(), 10.0, 1e-6);
  EXPECT_EQ(s.found_objects, 2);   // book missed
  EXPECT_EQ(s.spurious_objects, 1);
  EXPECT_EQ(s.person_parts, 1);
  EXPECT_EQ(s.right_labels, 1);
  // 6 true entries + 1 spurious (head 0 x the person part); right: (0,cup) only for P,
  // S right for (0,cup) and (0,ball).
  EXPECT_EQ(s.entries, 7);
  EXPECT_EQ(s.p_right, 1);
  EXPECT_EQ(s.s_right, 2);
  EXPECT_EQ(s.l_right, 1);
  EXPECT_NEAR(s.p_accuracy(), 1.0 / 7, 1e-12);
}

TEST(PerceptionEval, NobodyAndNothingFoundIsAllWrongNotUndefined) {
  const SceneTruth t = truth();
  const PerceptionScore s = score_perception(PerceptionMatrix{}, HeadPoses{}, Objects{}, t);
  EXPECT_EQ(s.entries, 6);
  EXPECT_DOUBLE_EQ(s.p_accuracy(), 0.0);
  EXPECT_DOUBLE_EQ(s.object_recall(), 0.0);
  EXPECT_TRUE(std::isnan(s.label_accuracy()));
  // Why P is empty, for the metrics.
  EXPECT_EQ(s.frames_without_heads, 1);
  EXPECT_EQ(s.frames_without_objects, 1);
  const Metrics m = to_metrics(s, 0);
  std::map<std::string, double> v(m.values.begin(), m.values.end());
  EXPECT_EQ(v["no_heads"], 1.0);
  EXPECT_EQ(v["no_objects"], 1.0);
  EXPECT_EQ(v["person_part_frame_rate"], 0.0);
}

TEST(PerceptionEval, NodeEmitsPerFrameAndFinalFigures) {
  const SceneTruth t = truth();
  auto h = std::make_shared<HeadPoses>(t.heads);
  auto o = std::make_shared<Objects>(t.objects);
  auto P = std::make_shared<PerceptionMatrix>(perception(*h, *o, {0, 1}, {0, 1, 2}, t));
  perspecta::testing::Harness e(std::make_unique<PerceptionEvaluator>());
  e.open();
  e.push("perception", P).push("heads", h).push("objects", o).push("truth", std::make_shared<SceneTruth>(t));
  e.tick();
  auto m = e.output<Metrics>("metrics");
  ASSERT_TRUE(m);
  double p = -1;
  for (const auto& [k, v] : m->values)
    if (k == "P_accuracy") p = v;
  EXPECT_DOUBLE_EQ(p, 1.0);
  // An object of P that is not among the objects input is an error naming it.
  auto bad = std::make_shared<PerceptionMatrix>(*P);
  bad->object_ids[0] = 99;
  e.push("perception", bad).push("heads", h).push("objects", o).push("truth", std::make_shared<SceneTruth>(t));
  EXPECT_THROW(e.tick(), RuntimeFailure);
}

// The evaluator role's conformance suite (perspecta/testing/conformance/evaluator.hpp).
#include "perspecta/testing/conformance/evaluator.hpp"

using perspecta::testing::conformance::EvaluatorConformance;

namespace {
void feed_perception(perspecta::testing::Harness& e, int t) {
  SceneTruth tr = truth();
  tr.index = t;
  auto h = std::make_shared<HeadPoses>(tr.heads);
  auto o = std::make_shared<Objects>(tr.objects);
  // Every other frame the third object's entries are judged without a true pair (wrong).
  const std::vector<int> objects{0, 1, t % 2 ? -1 : 2};
  auto P = std::make_shared<PerceptionMatrix>(perception(*h, *o, {0, 1}, objects, tr));
  e.push("perception", P).push("heads", h).push("objects", o).push("truth", std::make_shared<SceneTruth>(tr));
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Perception, EvaluatorConformance,
                         ::testing::Values(perspecta::testing::conformance::EvaluatorCase{
                             "perception", [] { return std::make_unique<PerceptionEvaluator>(); }, feed_perception}),
                         perspecta::testing::conformance::evaluator_case_name);
