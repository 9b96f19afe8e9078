// head_pose.normalise as a node around head_pose.forest: the role's conformance suite, the
// nested node wiring, and the real Biwi frames seen by a virtual robot camera.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <unistd.h>
#include <vector>

#include "perspecta/head_pose/biwi.hpp"
#include "perspecta/head_pose/depth_splatting.hpp"
#include "perspecta/head_pose/forest_io.hpp"
#include "perspecta/head_pose/forest_node.hpp"
#include "perspecta/head_pose/normalise_node.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/testing/conformance/head_pose_estimator.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/harness.hpp"
#include <tbb/global_control.h>

#include "scene.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;
using perspecta::testing::Harness;
using perspecta::testing::conformance::HeadPoseCase;
using perspecta::testing::conformance::HeadPoseEstimatorConformance;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Node> make_forest() { return std::make_unique<ForestHeadPoseNode>(); }
std::unique_ptr<Node> make_normalise() { return std::make_unique<NormaliseNode>(); }

// A two-tree forest voting for a point 60 mm behind any patch whose centre is nearer than its surroundings.
fs::path tiny_forest_file() {
  static const fs::path file = [] {
    Forest f;
    Tree t;
    t.max_depth = 1;
    t.nodes.resize(3);
    t.nodes[0].left = 1;
    t.nodes[0].test = {30, 30, 20, 20, 0, 0, 80, 80, -10.f};
    t.nodes[1].leaf = 0;
    t.nodes[2].leaf = 1;
    t.leaves.resize(2);
    t.leaves[0].p_head = 1.f;
    t.leaves[0].offset_mm = {0, 0, 60};
    t.leaves[0].trace = 100;
    f.trees = {t, t};
    const fs::path p = fs::temp_directory_path() / ("perspecta-tiny-norm-" + std::to_string(::getpid()) + ".forest");
    write_forest(f, p);
    return p;
  }();
  return file;
}

std::shared_ptr<const RgbdFrame> person_frame() {
  return test::person_scene(camera_mount(0.575, deg2rad(26.0)), Eigen::Vector3d(1.8, 0.1, 0.05));
}

std::vector<HeadPoseCase> cases() {
  std::vector<HeadPoseCase> c;
  c.push_back({"tiny_forest", make_normalise,
               {{"inner_params", ParamValue(ParamTable{{"forest", tiny_forest_file().string()}, {"head_threshold", 1.0}})}},
               {{"head_pose.forest", make_forest}},
               person_frame});
  if (fs::exists(data_path("fanelli-forest") / "trees"))
    c.push_back({"release_forest", make_normalise,
                 {{"inner_params", ParamValue(ParamTable{{"forest", (data_path("fanelli-forest") / "trees").string()}})}},
                 {{"head_pose.forest", make_forest}},
                 person_frame});
  return c;
}

// A Biwi frame seen by a camera 57.5 cm higher than Biwi's, pitched 26 degrees down, with
// the head `distance` ahead horizontally (paper A §VI's mounting), and the truth in that camera.
struct RobotView {
  std::shared_ptr<RgbdFrame> frame;
  HeadPose truth;
};
RobotView biwi_in_robot_camera(const fs::path& dir, const std::string& name, double distance) {
  const DepthImage depth = read_biwi_depth(dir / ("frame_" + name + "_depth.bin"));
  const Intrinsics Kb = read_biwi_calibration(dir / "depth.cal");
  const HeadPose truth_b = head_pose_from_release(read_biwi_pose(dir / ("frame_" + name + "_pose.bin")));
  Eigen::Isometry3d T_Kb_R = Eigen::Isometry3d::Identity();
  T_Kb_R.translation() = Eigen::Vector3d(truth_b.centre_K.x() - distance, truth_b.centre_K.y(), 0);
  const Eigen::Isometry3d T_R_Kr = camera_mount(0.575, deg2rad(26.0));
  const Eigen::Isometry3d T_Kr_Kb = (T_Kb_R * T_R_Kr).inverse();
  RobotView v;
  v.frame = std::make_shared<RgbdFrame>();
  v.frame->intrinsics = Intrinsics{575.816, 575.816, 320, 240, 640, 480};
  v.frame->T_R_K = T_R_Kr;
  v.frame->depth = reproject_depth(depth, Kb, T_Kr_Kb, v.frame->intrinsics);
  v.truth = truth_b;
  v.truth.centre_K = T_Kr_Kb * truth_b.centre_K;
  v.truth.T_K_H = T_Kr_Kb * truth_b.T_K_H;
  return v;
}

double angle_error_deg(const HeadPose& a, const HeadPose& b) {
  return rad2deg(Eigen::AngleAxisd(a.T_K_H.linear().transpose() * b.T_K_H.linear()).angle());
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Normalise, HeadPoseEstimatorConformance, ::testing::ValuesIn(cases()),
                         perspecta::testing::conformance::head_pose_case_name);

TEST(NormaliseNode, RejectsAnInnerNodeThatIsNoHeadPoseEstimator) {
  Harness h(make_normalise());
  h.param("inner", "head_pose.forest").provide("head_pose.forest", [] {
    // A node with the wrong ports registered under the estimator's name.
    struct NotAnEstimator : Node {
      void setup(Spec& s) override {
        s.describe("wrong");
        s.input<HeadPoses>("frame");
        s.output<HeadPoses>("heads");
      }
      void process(Context&) override {}
    };
    return std::unique_ptr<Node>(new NotAnEstimator());
  });
  EXPECT_THROW(h.open(), InvalidInput);
}

TEST(NormaliseNode, InnerParamsReachTheInnerNode) {
  Harness h(make_normalise());
  h.param("inner_params", ParamValue(ParamTable{{"forest", "/nonexistent/x.forest"}}))
      .provide("head_pose.forest", make_forest);
  try {
    h.open();
    ADD_FAILURE() << "the inner node's missing forest was not reported";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.forest"), std::string::npos) << e.what();
  }
}

// Acceptance 4 in miniature: the release's trees on the real Biwi frames moved into the
// paper's robot camera, original vs normalised.
TEST(NormaliseNode, BiwiFramesFromTheRobotCamera) {
  PERSPECTA_REQUIRE_DATA(dir, "fanelli-forest");
  const std::string trees = (dir / "trees").string();
  Harness original(make_forest());
  original.param("forest", trees).param("max_distance_m", 4.0).open();
  Harness normalised(make_normalise());
  normalised.param("inner_params", ParamValue(ParamTable{{"forest", trees}})).provide("head_pose.forest", make_forest);
  normalised.open();
  int found_norm = 0;
  for (const char* name : {"00100", "00200", "00300"})
    for (double distance : {1.5, 2.0, 2.5}) {
      const RobotView v = biwi_in_robot_camera(dir / "biwi-frames", name, distance);
      original.push("frame", v.frame);
      original.tick();
      normalised.push("frame", v.frame);
      normalised.tick();
      auto o = original.output<HeadPoses>("heads");
      auto n = normalised.output<HeadPoses>("heads");
      std::printf("%s at %.1f m: original %zu head(s)", name, distance, o->heads.size());
      if (!o->heads.empty())
        std::printf(" (%.0f mm, %.1f deg)", 1e3 * (o->heads[0].centre_K - v.truth.centre_K).norm(),
                    angle_error_deg(o->heads[0], v.truth));
      std::printf(", normalised %zu head(s)", n->heads.size());
      if (!n->heads.empty())
        std::printf(" (%.0f mm, %.1f deg)", 1e3 * (n->heads[0].centre_K - v.truth.centre_K).norm(),
                    angle_error_deg(n->heads[0], v.truth));
      std::printf("\n");
      if (n->heads.size() == 1 && (n->heads[0].centre_K - v.truth.centre_K).norm() < 0.03 &&
          angle_error_deg(n->heads[0], v.truth) < 15)
        ++found_norm;
    }
  EXPECT_GE(found_norm, 7);
}

// The anchors' passes run in parallel on copies of the inner node (one per thread the run
// allows): three people, so one copy takes two anchors when there are two threads. The heads
// are exactly those of the one-thread run, on every run.
TEST(NormaliseNode, ParallelAnchorsGiveTheHeadsOfTheOneThreadRun) {
  const Eigen::Isometry3d mount = camera_mount(0.575, deg2rad(26.0));
  const Eigen::Isometry3d T_K_R = mount.inverse();
  std::vector<test::Ellipsoid> parts;
  for (double y : {0.8, 0.0, -0.8}) {
    const Eigen::Vector3d head(2.0, y, 0.05);
    parts.push_back({T_K_R * head, {0.10, 0.078, 0.115}});
    parts.push_back({T_K_R * (head + Eigen::Vector3d(0.03, 0, -0.45)), {0.12, 0.21, 0.28}});
  }
  const std::shared_ptr<const RgbdFrame> frame = test::render(parts, mount);
  const auto heads_with = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    Harness h(make_normalise());
    h.param("inner_params", ParamValue(ParamTable{{"forest", tiny_forest_file().string()}, {"head_threshold", 1.0}}))
        .provide("head_pose.forest", make_forest)
        .open();
    std::vector<HeadPoses> out;
    for (int i = 0; i < 3; ++i) {
      h.push("frame", frame);
      h.tick();
      out.push_back(*h.output<HeadPoses>("heads"));
    }
    return out;
  };
  const auto same = [](const HeadPoses& a, const HeadPoses& b) {
    if (a.heads.size() != b.heads.size()) return false;
    for (std::size_t i = 0; i < a.heads.size(); ++i)
      if (a.heads[i].centre_K != b.heads[i].centre_K || !a.heads[i].T_K_H.isApprox(b.heads[i].T_K_H, 0) ||
          a.heads[i].confidence != b.heads[i].confidence || a.heads[i].id != b.heads[i].id)
        return false;
    return true;
  };
  const std::vector<HeadPoses> one = heads_with(1);
  ASSERT_GE(one[0].heads.size(), 2u);
  for (int threads : {2, 3})
    for (const HeadPoses& heads : heads_with(threads))
      EXPECT_TRUE(same(heads, one[0])) << threads << " threads: " << heads.heads.size() << " heads, one thread "
                                       << one[0].heads.size();
}
