// Conformance suite for the head-pose-estimator role (perspecta::HeadPoseEstimator).
//
// Any implementation runs the same checks by instantiating the suite in ONE test file:
//
//   #include "perspecta/testing/conformance/head_pose_estimator.hpp"
//   using perspecta::testing::conformance::HeadPoseCase;
//   using perspecta::testing::conformance::HeadPoseEstimatorConformance;
//   INSTANTIATE_TEST_SUITE_P(Forest, HeadPoseEstimatorConformance,
//       ::testing::Values(HeadPoseCase{"release", [] { return std::make_unique<MyEstimator>(); },
//                                      {{"forest", std::string("...")}}, {}, sample_frame}),
//       perspecta::testing::conformance::head_pose_case_name);
//
// The contract checked:
// - the role's ports: input `frame` (RgbdFrame, required), `skeleton` (HeadPositions,
//   optional), output `heads` (HeadPoses);
// - an empty depth image, an all-zero and an all-NaN 640x480 depth image give no heads
//   and do not throw;
// - on the case's sample frame (a frame with a person in it, or the built-in synthetic
//   one) every head has a finite centre and a proper rotation (orthonormal, det +1);
// - the output is deterministic: two fresh instances with the same seed, and one instance
//   run twice, give byte-identical HeadPoses;
// - the frame's index and T_R_K are copied to the output;
// - a skeleton input, when given, does not break the estimator.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/node.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct HeadPoseCase {
  std::string name;                                            // suffix of the test names
  std::function<std::unique_ptr<Node>()> make;                 // a fresh estimator node
  std::map<std::string, ParamValue> params;                    // parameters to set (defaults otherwise)
  std::map<std::string, Harness::Factory> provide;             // nested node kinds it may create
  std::function<std::shared_ptr<const RgbdFrame>()> sample;    // a frame with a person; null = built-in
};

inline void PrintTo(const HeadPoseCase& c, std::ostream* os) { *os << c.name; }

inline std::string head_pose_case_name(const ::testing::TestParamInfo<HeadPoseCase>& info) { return info.param.name; }

// A 640x480 frame (Kinect-like intrinsics) filled with `depth` metres.
inline std::shared_ptr<RgbdFrame> uniform_depth_frame(float depth, std::int64_t index = 0) {
  auto f = std::make_shared<RgbdFrame>();
  f->index = index;
  f->intrinsics = Intrinsics{575.816, 575.816, 320.0, 240.0, 640, 480};
  f->depth = DepthImage(640, 480, depth);
  return f;
}

// A crude person 1 m in front of the camera: an ellipsoidal head with a nose bump on
// an ellipsoidal torso, background removed. Ray-cast analytically, no noise.
inline std::shared_ptr<RgbdFrame> synthetic_person_frame(std::int64_t index = 0) {
  auto f = uniform_depth_frame(0.f, index);
  const Intrinsics& K = f->intrinsics;
  struct Ellipsoid {
    Eigen::Vector3d c, r;
  };
  // Optical frame (x right, y down, z forward), metres.
  const Ellipsoid parts[] = {{{0.0, 0.0, 1.0}, {0.075, 0.11, 0.095}},   // head
                             {{0.0, -0.01, 0.905}, {0.012, 0.02, 0.02}},  // nose
                             {{0.0, 0.38, 1.05}, {0.2, 0.25, 0.12}}};    // torso
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = K.unproject_optical(u, v, 1.0).normalized();
      double best = std::numeric_limits<double>::infinity();
      for (const Ellipsoid& e : parts) {
        const Eigen::Vector3d dd = d.cwiseQuotient(e.r), cc = e.c.cwiseQuotient(e.r);
        const double a = dd.squaredNorm(), b = -2 * dd.dot(cc), c = cc.squaredNorm() - 1;
        const double disc = b * b - 4 * a * c;
        if (disc < 0) continue;
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < best) best = t;
      }
      if (std::isfinite(best)) f->depth.at(u, v) = float(best * d.z());
    }
  return f;
}

class HeadPoseEstimatorConformance : public ::testing::TestWithParam<HeadPoseCase> {
 protected:
  std::unique_ptr<Harness> make_harness(std::uint64_t seed = 1) const {
    const HeadPoseCase& c = GetParam();
    auto h = std::make_unique<Harness>(c.make(), "estimator");
    for (const auto& [k, v] : c.params) h->param(k, v);
    for (const auto& [k, f] : c.provide) h->provide(k, f);
    h->seed(seed);
    h->open();
    return h;
  }
  std::shared_ptr<const RgbdFrame> sample() const {
    const HeadPoseCase& c = GetParam();
    return c.sample ? c.sample() : synthetic_person_frame();
  }
  static std::shared_ptr<const HeadPoses> run(Harness& h, std::shared_ptr<const RgbdFrame> frame,
                                              std::shared_ptr<const HeadPositions> skeleton = nullptr) {
    h.push("frame", frame);
    if (skeleton) h.push("skeleton", skeleton);
    h.tick();
    auto out = h.output<HeadPoses>("heads");
    EXPECT_TRUE(out) << "no HeadPoses emitted on 'heads'";
    return out;
  }
};

TEST_P(HeadPoseEstimatorConformance, DeclaresTheRolePorts) {
  auto h = make_harness();
  const Spec& s = h->spec();
  const PortSpec* frame = s.find_input("frame");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->type, RgbdFrame::kType);
  EXPECT_TRUE(frame->required);
  const PortSpec* skeleton = s.find_input("skeleton");
  ASSERT_TRUE(skeleton);
  EXPECT_EQ(skeleton->type, HeadPositions::kType);
  EXPECT_FALSE(skeleton->required);
  const PortSpec* heads = s.find_output("heads");
  ASSERT_TRUE(heads);
  EXPECT_EQ(heads->type, HeadPoses::kType);
  EXPECT_FALSE(s.description().empty());
}

TEST_P(HeadPoseEstimatorConformance, EmptyDepthImageGivesNoHeads) {
  auto h = make_harness();
  auto f = std::make_shared<RgbdFrame>();
  f->index = 3;
  std::shared_ptr<const HeadPoses> out;
  ASSERT_NO_THROW(out = run(*h, f));
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->heads.empty());
}

TEST_P(HeadPoseEstimatorConformance, ZeroAndNaNDepthGiveNoHeads) {
  auto h = make_harness();
  for (float d : {0.f, std::numeric_limits<float>::quiet_NaN()}) {
    std::shared_ptr<const HeadPoses> out;
    ASSERT_NO_THROW(out = run(*h, uniform_depth_frame(d)));
    ASSERT_TRUE(out);
    EXPECT_TRUE(out->heads.empty()) << "depth " << d;
  }
}

TEST_P(HeadPoseEstimatorConformance, OutputFramesAreProperRotations) {
  auto h = make_harness();
  auto out = run(*h, sample());
  ASSERT_TRUE(out);
  for (const HeadPose& p : out->heads) {
    const Eigen::Matrix3d R = p.T_K_H.linear();
    EXPECT_TRUE(R.allFinite());
    EXPECT_TRUE(p.centre_K.allFinite());
    EXPECT_TRUE(p.T_K_H.translation().allFinite());
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-6);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-6);
  }
}

TEST_P(HeadPoseEstimatorConformance, IsDeterministic) {
  const auto frame = sample();
  auto a = make_harness(5), b = make_harness(5);
  auto oa = run(*a, frame);
  auto ob = run(*b, frame);
  auto oa2 = run(*a, frame);
  ASSERT_TRUE(oa && ob && oa2);
  EXPECT_EQ(oa->content_hash(), ob->content_hash());
  EXPECT_EQ(oa->content_hash(), oa2->content_hash());
}

TEST_P(HeadPoseEstimatorConformance, CopiesIndexAndMounting) {
  auto h = make_harness();
  auto f = std::make_shared<RgbdFrame>(*sample());
  f->index = 1234;
  f->T_R_K = camera_mount(0.575, deg2rad(26.0));
  auto out = run(*h, f);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->index, 1234);
  EXPECT_TRUE(out->T_R_K.isApprox(f->T_R_K));
}

TEST_P(HeadPoseEstimatorConformance, AcceptsASkeletonInput) {
  auto h = make_harness();
  auto skeleton = std::make_shared<HeadPositions>();
  skeleton->positions_K.push_back({1.0, 0.0, 0.0});
  std::shared_ptr<const HeadPoses> out;
  ASSERT_NO_THROW(out = run(*h, sample(), skeleton));
  ASSERT_TRUE(out);
  auto empty_skeleton = std::make_shared<HeadPositions>();
  ASSERT_NO_THROW(out = run(*h, uniform_depth_frame(0.f), empty_skeleton));
  EXPECT_TRUE(out->heads.empty());
}

}  // namespace perspecta::testing::conformance
