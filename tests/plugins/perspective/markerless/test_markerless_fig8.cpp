// Issue 11 acceptance: "the Fig. 8 focal points are judged central >= 90% of the time" with the
// estimated head. Paper A §VI-C, Fig. 8: six MakeHuman subjects look in turn at five focal points
// (configs/scenes/fig8_focal_points.yaml). The demo graph runs on that scene twice over the same
// 60 frames: `true_objects` (head_pose.normalise with the committed forest; the focal points are
// truth-only targets, not physical objects, so they come from the truth) and `truth` (true heads
// too). The point a subject looks at is the one the truth run judges central (the only central
// one: SpatialPaper.Figure8FocalPointsFromTrueHeadPoses); the estimated run must judge it central.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "final_metrics.hpp"
#include "perspecta/testing/data.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<nlohmann::json> run_fig8(const std::string& variant) {
  const fs::path config = fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "perspective_taking.yaml";
  const auto dir = perspecta_test::temp_dir("markerless-fig8-" + variant);
  const auto r = perspecta_test::run_perspecta("run " + config.string() +
                                                   " --set camera.scene=scenes/fig8_focal_points.yaml"
                                                   " --set camera.frames=60 --variant " +
                                                   variant + " --quiet --out " + (dir / "run").string(),
                                               false);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  std::vector<nlohmann::json> frames;
  std::istringstream p(perspecta_test::slurp(dir / "run" / "perception" / "perception.jsonl"));
  for (std::string line; std::getline(p, line);) frames.push_back(nlohmann::json::parse(line));
  fs::remove_all(dir);
  return frames;
}

std::vector<std::string> sides_of_person_0(const nlohmann::json& frame) {
  std::vector<std::string> s;
  if (frame["heads"].get<int>() < 1) return s;
  for (const auto& e : frame["P"][0]) s.push_back(e["side"].get<std::string>());
  return s;
}

}  // namespace

// Measured on 2026-12-22 with session 4's models/heads.forest (run E's trees, the mode of the
// angle votes and the trainer's calibration of yaw and pitch):
//   perspecta run configs/perspective_taking.yaml --set camera.scene=scenes/fig8_focal_points.yaml
//     --set camera.frames=60 --variant true_objects        (and --variant truth)
// 60 frames, head found in 60; the focused point is judged central in 58 of 60 frames (0.967)
// and is the only central point in 58 of 60. (Run E's trees with the release's mean: 60 and
// 60; the calibration's yaw gain enlarges the small yaw errors of Fig. 8's level heads,
// docs/head_pose.md. The camera-view forest before: 60 and 58.) The runs are deterministic;
// the margin of one frame each covers float differences between builds.
constexpr int kFrames = 60;
constexpr int kFocusedCentralAtLeast = 57;   // measured 58
constexpr int kOnlyCentralAtLeast = 57;      // measured 58

TEST(MarkerlessFig8, FocusedPointIsJudgedCentralWithTheEstimatedHead) {
  PERSPECTA_REQUIRE_DATA(mh, "makehuman");
  const auto estimated = run_fig8("true_objects");
  const auto truth = run_fig8("truth");
  ASSERT_EQ(truth.size(), std::size_t(kFrames));
  ASSERT_EQ(estimated.size(), truth.size());
  int focused_central = 0, only_central = 0;
  for (std::size_t f = 0; f < truth.size(); ++f) {
    const auto t = sides_of_person_0(truth[f]);
    ASSERT_EQ(t.size(), 5u) << "frame " << f;
    int focus = -1, n = 0;
    for (int i = 0; i < 5; ++i)
      if (t[std::size_t(i)] == "central") focus = i, ++n;
    ASSERT_EQ(n, 1) << "frame " << f << ": the truth run judges exactly one focal point central";
    const auto e = sides_of_person_0(estimated[f]);
    if (e.size() != 5u) continue;   // head missed: the focal point is not judged at all
    if (e[std::size_t(focus)] != "central") continue;
    ++focused_central;
    int central = 0;
    for (const auto& s : e) central += s == "central";
    only_central += central == 1;
  }
  std::printf("Fig. 8 with the estimated head: focused point central in %d of %zu frames, the only central in %d\n",
              focused_central, truth.size(), only_central);
  EXPECT_GE(focused_central, kFocusedCentralAtLeast);
  EXPECT_GE(double(focused_central) / double(truth.size()), 0.90) << "issue 11's acceptance level";
  EXPECT_GE(only_central, kOnlyCentralAtLeast);
}
