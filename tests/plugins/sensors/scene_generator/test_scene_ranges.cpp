// Issue 16, item 5: coordinates far outside any room are refused by the scene's
// validation, naming the key and the value and stating the accepted range.
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/synthetic/scene_parser.hpp"

using namespace perspecta;
using namespace perspecta::synthetic;

namespace {

const std::string kBase =
    "name: t\ntable: { centre: [1.0, 0.0], size: [1.2, 1.0, 0.75] }\n"
    "objects:\n  - { id: 0, label: cup, shape: cylinder, radius: 0.04, height: 0.1, on_table: true, position: [1.0, 0.1] }\n";

// The error text of a scene, or "" when it parses.
std::string error_of(const std::string& yaml) {
  try {
    parse_scene(yaml, "absurd.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& yaml, const std::string& key, const std::string& value) {
  const std::string e = error_of(yaml);
  EXPECT_NE(e.find("absurd.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find(key), std::string::npos) << "expected the key " << key << " in: " << e;
  EXPECT_NE(e.find(value), std::string::npos) << "expected the value " << value << " in: " << e;
  EXPECT_NE(e.find("far outside any room (accepted: -100 to 100"), std::string::npos) << e;
}

}  // namespace

TEST(SceneRanges, TheIssuesReproducersAreRefused) {
  // The fuzzing findings: a person at y = 4294967296 m or -1e308, an object at x = 1e300.
  expect_refused(kBase + "people:\n  - { id: 0, position: [2.0, 4294967296, 1.2] }\n", "people[0].position[1]",
                 "4.29497e+09");
  expect_refused(kBase + "people:\n  - { id: 0, position: [2.0, -1e308, 1.2] }\n", "people[0].position[1]", "-1e+308");
  expect_refused(
      "name: t\nobjects:\n  - { id: 0, label: cup, shape: sphere, radius: 0.04, position: [1e300, 0.1, 0.8] }\n",
      "objects[0].position[0]", "1e+300");
}

TEST(SceneRanges, EveryPlaceAndSizeIsBounded) {
  expect_refused(kBase + "people:\n  - { id: 0, position: [2, 0, 1.2], gaze_target: [1, 0, 1e9] }\n",
                 "people[0].gaze_target[2]", "1e+09");
  expect_refused(kBase + "people:\n  - id: 0\n    position: [2, 0, 1.2]\n    motion: { keyframes: [ { frame: 3, "
                         "position: [2, 500, 1] } ] }\n",
                 "people[0].motion.keyframes[0].position[1]", "500");
  expect_refused("name: t\ntable: { centre: [1.0, -1e6], size: [1.2, 1.0, 0.75] }\n", "table.centre[1]", "-1e+06");
  expect_refused("name: t\ntable: { centre: [1.0, 0], size: [1.2, 1e5, 0.75] }\n", "table.size[1]", "100000");
  expect_refused("name: t\nroom: { centre: [1.0, 0], size: [6, 5, 1e10] }\n", "room.size[2]", "1e+10");
  expect_refused("name: t\nrobot: { position: [1e20, 0] }\n", "robot.position[0]", "1e+20");
  expect_refused(kBase + "barriers:\n  - { size: [0.1, 0.1, 0.1], position: [0, 1e300, 1] }\n", "barriers[0].position[1]",
                 "1e+300");
  const std::string speed = error_of(
      kBase + "people:\n  - id: 0\n    position: [2, 0, 1.2]\n    motion: { scripts: [ { type: linear, velocity: [0, "
              "1e6, 0] } ] }\n");
  EXPECT_NE(speed.find("people[0].motion.scripts[0].velocity[1]"), std::string::npos) << speed;
  EXPECT_NE(speed.find("accepted: -10 to 10 m/s"), std::string::npos) << speed;
  const std::string radius =
      error_of("name: t\nobjects:\n  - { id: 0, label: b, shape: sphere, radius: 1e300, position: [1, 0, 1] }\n");
  EXPECT_NE(radius.find("objects[0].radius"), std::string::npos) << radius;
  EXPECT_NE(radius.find("at most 100 m"), std::string::npos) << radius;
}

TEST(SceneRanges, RoomSizedScenesStillParse) {
  EXPECT_EQ(error_of(kBase + "people:\n  - { id: 0, position: [99.5, -99.5, 1.2] }\n"), "");
  EXPECT_EQ(error_of(kBase), "");
}
