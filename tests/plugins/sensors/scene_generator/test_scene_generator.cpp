// The seeded table-scene generator: deterministic per seed, every scene valid (parses,
// no interpenetrating objects or occluders, people outside the table), the option sets
// of both kinds honoured.
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/world.hpp"

using namespace perspecta;
using namespace perspecta::synthetic;

namespace {

constexpr SceneKind kKinds[] = {SceneKind::people_around_table, SceneKind::cluttered_table};

Scene generate(std::uint64_t seed, SceneKind kind) {
  const auto o = SceneGeneratorOptions::defaults(kind);
  return parse_scene(generate_table_scene(seed, o), "generated_" + std::to_string(seed) + ".yaml");
}

// A solid on the table as a local box (half extents) with its pose; `round`: cylinder
// (axis z of the local frame) or sphere, tested exactly.
struct Solid3 {
  Eigen::Isometry3d T_W_S;
  Eigen::Vector3d half;
  char shape;   // 'b', 'c', 's'
  bool contains(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p = T_W_S.inverse() * p_W;
    if (shape == 's') return p.norm() < half.x();
    if ((p.cwiseAbs().array() >= half.array()).any()) return false;
    return shape == 'b' || std::hypot(p.x(), p.y()) < half.x();
  }
};

std::vector<Solid3> solids(const Scene& s, const World& w) {
  std::vector<Solid3> out;
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    Solid3 q{w.object_pose(i, 0), {}, 'b'};
    if (o.shape == Shape::box) q.half = o.size / 2;
    if (o.shape == Shape::cylinder) q.half = {o.radius, o.radius, o.height / 2}, q.shape = 'c';
    if (o.shape == Shape::sphere) q.half = Eigen::Vector3d::Constant(o.radius), q.shape = 's';
    out.push_back(q);
  }
  for (const BoxSpec& b : s.barriers) {
    Solid3 q{pose_from_ypr({b.pose.position.x(), b.pose.position.y(), s.table->top_z() + b.size.z() / 2},
                           b.pose.ypr.x(), b.pose.ypr.y(), b.pose.ypr.z()),
             b.size / 2, 'b'};
    out.push_back(q);
  }
  return out;
}

// True when a grid of points inside `a` has one inside `b`.
bool interpenetrate(const Solid3& a, const Solid3& b) {
  const int n = 9;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d f((i + 0.5) / n * 2 - 1, (j + 0.5) / n * 2 - 1, (k + 0.5) / n * 2 - 1);
        const Eigen::Vector3d p = a.T_W_S * Eigen::Vector3d(f.cwiseProduct(a.half));
        if (a.contains(p) && b.contains(p)) return true;
      }
  return false;
}

}  // namespace

TEST(SceneGenerator, IsDeterministicPerSeed) {
  for (SceneKind k : kKinds) {
    const auto o = SceneGeneratorOptions::defaults(k);
    EXPECT_EQ(generate_table_scene(42, o), generate_table_scene(42, o)) << to_string(k);
    std::set<std::string> distinct;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) distinct.insert(generate_table_scene(seed, o));
    EXPECT_EQ(distinct.size(), 20u) << to_string(k);
  }
}

TEST(SceneGenerator, EveryScenePasesValidationAndHonoursTheCounts) {
  for (SceneKind k : kKinds) {
    const auto o = SceneGeneratorOptions::defaults(k);
    for (std::uint64_t seed = 1; seed <= 150; ++seed) {
      Scene s;
      ASSERT_NO_THROW(s = generate(seed, k)) << to_string(k) << " seed " << seed;
      EXPECT_EQ(s.frames, o.frames);
      EXPECT_GE(int(s.people.size()), o.min_people) << seed;
      EXPECT_LE(int(s.people.size()), o.max_people) << seed;
      EXPECT_GE(int(s.objects.size()), o.min_objects) << seed;
      EXPECT_LE(int(s.objects.size()), o.max_objects) << seed;
      EXPECT_LE(int(s.barriers.size()), o.max_occluders) << seed;
      static const std::set<std::string> known{"clock", "cup", "book", "ball", "bottle", "toy_car", "pen", "joystick"};
      for (const auto& ob : s.objects) EXPECT_TRUE(known.count(ob.label)) << ob.label;
    }
  }
}

TEST(SceneGenerator, ObjectsAndOccludersDoNotInterpenetrate) {
  for (SceneKind k : kKinds)
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const Scene s = generate(seed, k);
      const World w(s);
      const auto v = solids(s, w);
      for (std::size_t a = 0; a < v.size(); ++a)
        for (std::size_t b = 0; b < v.size(); ++b)
          if (a != b) {
            EXPECT_FALSE(interpenetrate(v[a], v[b])) << to_string(k) << " seed " << seed << ": " << a << ", " << b;
          }
    }
}

TEST(SceneGenerator, PeopleStandOutsideTheTableAndApart) {
  for (SceneKind k : kKinds)
    for (std::uint64_t seed = 1; seed <= 150; ++seed) {
      const Scene s = generate(seed, k);
      ASSERT_TRUE(s.table);
      const Eigen::Vector2d c = s.table->centre, h = s.table->size.head<2>() / 2;
      for (std::size_t j = 0; j < s.people.size(); ++j) {
        const Eigen::Vector2d p = s.people[j].pose.position.head<2>();
        const double gap = ((p - c).cwiseAbs() - h).cwiseMax(0.0).norm();
        // The torso (0.42 x 0.24 m, centred near the head) stays clear of the table.
        EXPECT_GE(gap, 0.25) << to_string(k) << " seed " << seed << " person " << j;
        for (std::size_t i = 0; i < j; ++i)
          EXPECT_GE((s.people[i].pose.position.head<2>() - p).norm(), 0.55) << seed;
      }
    }
}

TEST(SceneGenerator, HeadsTurnBetweenObjectsOverTheFrames) {
  int turning = 0, people = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Scene s = generate(seed, SceneKind::people_around_table);
    const World w(s);
    for (std::size_t j = 0; j < s.people.size(); ++j) {
      ++people;
      const Eigen::Vector3d a = w.head_pose(j, 0).linear().col(0);
      double widest = 0;
      for (int k = 1; k < s.frames; k += 5)
        widest = std::max(widest, std::acos(std::clamp(a.dot(w.head_pose(j, k).linear().col(0)), -1.0, 1.0)));
      if (widest > deg2rad(3.0)) ++turning;
    }
  }
  // Four gaze targets per 90 frames, each different from the one before.
  EXPECT_EQ(turning, people);
}

TEST(SceneGenerator, ClutterHasBothVisibleAndHiddenLinesOfSight) {
  int visible = 0, hidden = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const World w(generate(seed, SceneKind::cluttered_table));
    for (const auto& sight : w.truth(0, 1).sights) (sight.visible ? visible : hidden)++;
  }
  EXPECT_GT(hidden, (visible + hidden) / 10);
  EXPECT_GT(visible, (visible + hidden) / 3);
}

TEST(SceneGenerator, RefusesBadOptionsNamingThem) {
  SceneGeneratorOptions o;
  o.min_objects = 5, o.max_objects = 2;
  EXPECT_THROW(generate_table_scene(1, o), InvalidInput);
  o = {};
  o.frames = 0;
  try {
    generate_table_scene(1, o);
    FAIL() << "frames 0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("frames"), std::string::npos) << e.what();
  }
  EXPECT_THROW(scene_kind_from_string("zoo"), InvalidInput);
  EXPECT_EQ(scene_kind_from_string("clutter"), SceneKind::cluttered_table);
}
