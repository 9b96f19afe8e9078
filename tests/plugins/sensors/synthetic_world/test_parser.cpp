// Malformed scenes give `file:line:column: key.path: message` errors.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/synthetic/scene_parser.hpp"

using namespace perspecta;
using namespace perspecta::synthetic;

namespace {

std::string error_of(const std::string& yaml, SceneLoadOptions o = {}) {
  try {
    parse_scene(yaml, "/scenes/test.yaml", o);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SyntheticSceneParser, MinimalSceneHasTheDocumentedDefaults) {
  const Scene s = parse_scene("frames: 3\n", "/scenes/min.yaml");
  EXPECT_EQ(s.frames, 3);
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_EQ(s.camera.intrinsics, Intrinsics{});
  // Paper A §VI: 57.5 cm above R, 26 deg down.
  EXPECT_NEAR(s.camera.T_R_K.translation().z(), 0.575, 1e-12);
  EXPECT_NEAR(rad2deg(ypr_from_rotation(s.camera.T_R_K.linear())[1]), 26.0, 1e-9);
  EXPECT_TRUE(s.room.enabled);
  EXPECT_FALSE(s.table.has_value());
  EXPECT_NEAR(rad2deg(s.truth.theta), 7.5, 1e-12);
}

TEST(SyntheticSceneParser, UnknownKeyNamesLineColumnAndClosestKey) {
  const std::string e = error_of("frames: 2\ncamera:\n  widht: 320\n");
  EXPECT_NE(e.find("/scenes/test.yaml:3:3: camera.widht: unknown key (did you mean 'width'?)"), std::string::npos) << e;
}

TEST(SyntheticSceneParser, WrongTypeIsReportedWithItsValue) {
  const std::string e = error_of("frames: many\n");
  EXPECT_NE(e.find("/scenes/test.yaml:1:9: frames: expected an integer, got 'many'"), std::string::npos) << e;
  const std::string e2 = error_of("table: { size: [1, 2] }\n");
  EXPECT_NE(e2.find("1:16: table.size: expected a list of 3 numbers, got 2"), std::string::npos) << e2;
  const std::string e3 = error_of("objects:\n  - { label: cup, shape: cylinder, radius: -1, height: 0.1, position: [1, 0, 1] }\n");
  EXPECT_NE(e3.find("2:44: objects[0].radius: -1 is out of range (must be > 0)"), std::string::npos) << e3;
}

TEST(SyntheticSceneParser, EveryProblemIsListed) {
  const std::string e = error_of(
      "fps: -1\n"
      "objects:\n"
      "  - { shape: blob, position: [1, 2, 3] }\n"
      "people:\n"
      "  - { head: { model: robot }, position: [1, 2] }\n");
  EXPECT_NE(e.find("1:6: fps:"), std::string::npos) << e;
  EXPECT_NE(e.find("3:5: objects[0]: missing 'label'"), std::string::npos) << e;
  EXPECT_NE(e.find("3:14: objects[0].shape: unknown shape 'blob' (box, cylinder, sphere, mesh)"), std::string::npos) << e;
  EXPECT_NE(e.find("5:22: people[0].head.model: unknown head model 'robot'"), std::string::npos) << e;
  EXPECT_NE(e.find("5:41: people[0].position: expected a list of 3 numbers, got 2"), std::string::npos) << e;
}

TEST(SyntheticSceneParser, MissingFilesAreNamed) {
  try {
    load_scene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.yaml: cannot open the scene file");
  }
  const std::string e = error_of("objects:\n  - { label: duck, shape: mesh, mesh: duck.obj, position: [1, 0, 1] }\n");
  EXPECT_NE(e.find("2:39: objects[0].mesh: file '/scenes/duck.obj' does not exist"), std::string::npos) << e;
}

TEST(SyntheticSceneParser, MissingMakeHumanFolderNamesIt) {
  SceneLoadOptions o;
  o.makehuman_dir = "/no/such/makehuman";
  const std::string e = error_of("people:\n  - { head: { model: makehuman }, position: [2, 0, 1.2] }\n", o);
  EXPECT_NE(e.find("2:22: people[0].head.model: MakeHuman data folder '/no/such/makehuman' does not exist"),
            std::string::npos)
      << e;
  // The parametric head never needs it.
  EXPECT_NO_THROW(parse_scene("people:\n  - { head: { model: parametric }, position: [2, 0, 1.2] }\n", "/s.yaml", o));
}

TEST(SyntheticSceneParser, YamlSyntaxErrorHasAPosition) {
  const std::string e = error_of("objects: [ { label: a\n");
  EXPECT_NE(e.find("/scenes/test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(SyntheticSceneParser, OnTableNeedsATableAndKeyframesMustIncrease) {
  const std::string e = error_of("objects:\n  - { label: a, shape: sphere, radius: 0.1, on_table: true, position: [1, 0] }\n");
  EXPECT_NE(e.find("objects[0].on_table: the scene has no table"), std::string::npos) << e;
  const std::string e2 = error_of(
      "people:\n  - position: [2, 0, 1.2]\n    motion: { keyframes: [ { frame: 5, ypr_deg: [0, 0, 0] }, { frame: 5, "
      "gaze_target: [1, 0, 1] } ] }\n");
  EXPECT_NE(e2.find("people[0].motion.keyframes[1].frame: keyframes must have increasing frames"), std::string::npos) << e2;
}

// fuzz_scene, session 5: a frame number beyond int's range was converted before it was
// checked (UBSan: 2.98889e+108 is outside the range of representable values of type 'int').
TEST(SyntheticSceneParser, FrameRangesBeyondIntAreClearErrors) {
  for (const char* frames : {"[0, 2.98889e+108]", "[-1e300, 3]", "[1.5, 3]", "[4, 2]"}) {
    const std::string e = error_of(std::string("objects:\n  - { label: box, shape: box, size: [0.1, 0.1, 0.1], "
                                               "position: [1, 0, 1], frames: ") + frames + " }\n");
    EXPECT_NE(e.find("objects[0].frames: expected [first, last] frame numbers with 0 <= first <= last"),
              std::string::npos)
        << frames << ": " << e;
  }
}

TEST(SyntheticSceneParser, ReadsEveryKindOfItem) {
  const Scene s = parse_scene(R"(
name: all
frames: 4
camera: { width: 320, height: 240, fx: 262.5, mount: { height_m: 0.5, tilt_deg: 10 } }
robot: { root_height_m: 0.7, position: [0.1, 0.2], yaw_deg: 90 }
room: { centre: [1, 0], size: [4, 4, 2.5], floor: { color: grey } }
table: { centre: [1, 0], size: [1, 1, 0.7], color: [200, 100, 50] }
barriers: [ { name: wall, size: [0.02, 0.3, 0.3], on_table: true, position: [1.2, 0] } ]
objects:
  - { label: box, shape: box, size: [0.1, 0.1, 0.1], position: [1, 0, 1], ypr_deg: [10, 0, 0], frames: [1, 2] }
people:
  - id: 7
    head: { model: parametric, nose_length_m: 0.03 }
    body: false
    position: [2, 0, 1.2]
    ypr_deg: [180, 10, 0]
    motion: { scripts: [ { type: oscillate, channel: pitch, amplitude: 5, period_s: 2 } ] }
noise: { sigma_const_m: 0.002, quantise: false }
truth: { theta_deg: 10, skeleton_noise_m: 0.02 }
lighting: { ambient: 0.5, background: black }
)",
                              "/s/all.yaml");
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.camera.intrinsics.width, 320);
  EXPECT_DOUBLE_EQ(s.camera.intrinsics.cx, 159.5);
  EXPECT_DOUBLE_EQ(s.camera.intrinsics.fy, 262.5);
  EXPECT_DOUBLE_EQ(s.robot.root_height_m, 0.7);
  EXPECT_NEAR(s.robot.yaw, kPi / 2, 1e-12);
  ASSERT_TRUE(s.table);
  EXPECT_EQ(s.table->appearance.color, (Bgr{50, 100, 200}));   // RGB in YAML, BGR inside
  ASSERT_EQ(s.barriers.size(), 1u);
  EXPECT_TRUE(s.barriers[0].on_table);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_FALSE(s.objects[0].frames.contains(0));
  EXPECT_TRUE(s.objects[0].frames.contains(2));
  ASSERT_EQ(s.people.size(), 1u);
  EXPECT_EQ(s.people[0].id, 7);
  EXPECT_FALSE(s.people[0].body.enabled);
  ASSERT_EQ(s.people[0].pose.motion.scripts.size(), 1u);
  EXPECT_NEAR(s.people[0].pose.motion.scripts[0].amplitude, deg2rad(5), 1e-12);
  EXPECT_DOUBLE_EQ(s.noise.sigma_const_m, 0.002);
  EXPECT_FALSE(s.noise.quantise);
  EXPECT_NEAR(rad2deg(s.truth.theta), 10, 1e-12);
}
