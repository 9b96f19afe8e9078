// tracker.opencv (CSRT, KCF) through the tracker role's conformance suite, and on real frames.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "../real_rgbd_frames.hpp"
#include "perspecta/testing/conformance/tracker.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/tracking/opencv_tracker.hpp"

using perspecta::testing::conformance::case_name;
using perspecta::testing::conformance::TrackerCase;
using perspecta::testing::conformance::TrackerConformance;
using perspecta::tracking::OpenCvTrackerNode;

INSTANTIATE_TEST_SUITE_P(
    OpenCv, TrackerConformance,
    ::testing::Values(TrackerCase{"csrt", [] { return std::make_unique<OpenCvTrackerNode>(); }, {{"algorithm", std::string("csrt")}}},
                      TrackerCase{"kcf", [] { return std::make_unique<OpenCvTrackerNode>(); }, {{"algorithm", std::string("kcf")}}}),
    case_name);

TEST(OpenCvTrackerNode, RejectsAnUnknownAlgorithm) {
  perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
  h.param("algorithm", "mosse");
  EXPECT_THROW(h.open(), perspecta::InvalidInput);
}

TEST(OpenCvTrackerNode, RunsOnRealFrames) {
  PERSPECTA_REQUIRE_DATA(dir, "icl-nuim-rgbd");
  const auto frames = perspecta::testing::load_icl_nuim(dir);
  ASSERT_FALSE(frames.empty());
  for (const char* algorithm : {"csrt", "kcf"}) {
    perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
    h.param("algorithm", algorithm).param("init_rect", std::vector<double>{288, 208, 64, 64});
    h.open();
    for (const auto& f : frames) {
      h.push("frame", f);
      ASSERT_NO_THROW(h.tick()) << algorithm;
      auto t = h.output<perspecta::ObjectTrack>("track");
      ASSERT_TRUE(t);
      EXPECT_TRUE(std::isfinite(t->box.x) && std::isfinite(t->box.y) && t->point.allFinite());
      EXPECT_TRUE(std::isfinite(t->depth_m));
    }
  }
  PERSPECTA_REQUIRE_DATA(tiff, "pcl-clouds/grabber_sequences/tiff");
  const auto grabber = perspecta::testing::load_grabber_tiff(tiff);
  perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
  h.param("init_rect", std::vector<double>{288, 208, 64, 64});
  h.open();
  for (const auto& f : grabber) {
    h.push("frame", f);
    ASSERT_NO_THROW(h.tick());
    ASSERT_TRUE(h.output<perspecta::ObjectTrack>("track"));
  }
}

using perspecta::tracking::CsrtSettings;
using perspecta::tracking::KcfSettings;
using perspecta::tracking::differences;

// The declared defaults are OpenCV's own (compared as OpenCV stores them, in float).
TEST(OpenCvTrackerSettings, DefaultsAreOpenCvs) {
  EXPECT_EQ(differences(KcfSettings{}, perspecta::tracking::opencv_kcf_defaults()), std::vector<std::string>{});
  EXPECT_EQ(differences(CsrtSettings{}, perspecta::tracking::opencv_csrt_defaults()), std::vector<std::string>{});
  // The comparison itself sees a difference.
  KcfSettings other;
  other.detect_thresh = 0.2;
  EXPECT_EQ(differences(other, KcfSettings{}), std::vector<std::string>{"detect_thresh"});
}

// Every setting is declared with its default and a range (describe shows them).
TEST(OpenCvTrackerSettings, AreDeclaredWithDefaultsAndRanges) {
  perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
  int kcf = 0, csrt = 0;
  for (const auto& p : h.spec().params()) {
    const bool k = p.name().rfind("kcf_", 0) == 0, c = p.name().rfind("csrt_", 0) == 0;
    kcf += k;
    csrt += c;
    if (!k && !c) continue;
    EXPECT_TRUE(p.default_value().has_value()) << p.name();
    if (p.type() == perspecta::ParamType::integer || p.type() == perspecta::ParamType::real) {
      EXPECT_TRUE(p.min() && p.max()) << p.name() << " has no range";
    }
  }
  EXPECT_EQ(kcf, 14);
  EXPECT_EQ(csrt, 23);
  const auto* t = h.spec().find_param("kcf_detect_thresh");
  ASSERT_TRUE(t);
  EXPECT_EQ(std::get<double>(*t->default_value()), 0.5);
  EXPECT_EQ(*t->max(), 1.0);
}

TEST(OpenCvTrackerSettings, CombinationsOpenCvCannotRunAreRefusedAtOpen) {
  for (const auto& [algorithm, param, value] :
       {std::tuple<const char*, const char*, perspecta::ParamValue>{"kcf", "kcf_compressed_size", std::int64_t(3)},
        {"csrt", "csrt_use_hog", false}}) {
    perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
    h.param("algorithm", std::string(algorithm)).param(param, value);
    if (std::string(algorithm) == "csrt")
      h.param("csrt_use_color_names", false).param("csrt_use_gray", false).param("csrt_use_rgb", false);
    else
      h.param("kcf_compressed_features", std::vector<std::string>{"gray"});
    EXPECT_THROW(h.open(), perspecta::InvalidInput) << algorithm;
  }
  perspecta::testing::Harness none(std::make_unique<OpenCvTrackerNode>());
  none.param("algorithm", std::string("kcf"))
      .param("kcf_features", std::vector<std::string>{})
      .param("kcf_compressed_features", std::vector<std::string>{});
  EXPECT_THROW(none.open(), perspecta::InvalidInput);
}

// kcf_detect_thresh reaches OpenCV. Initialised on a real frame, then fed frames of
// fixed pseudo-random noise: at OpenCV's default (0.5) and at 0 KCF still reports a
// detection on every frame; at 1 it reports the target lost from the second noise
// frame on (measured with OpenCV 4.6: "11000" for 1.0, "11111" for 0.0 and 0.5).
TEST(OpenCvTrackerSettings, KcfDetectThreshReachesOpenCv) {
  PERSPECTA_REQUIRE_DATA(dir, "icl-nuim-rgbd");
  const auto frames = perspecta::testing::load_icl_nuim(dir);
  ASSERT_GE(frames.size(), 5u);
  std::map<double, std::string> valid;
  for (double thresh : {0.0, 0.5, 1.0}) {
    perspecta::testing::Harness h(std::make_unique<OpenCvTrackerNode>());
    h.param("algorithm", std::string("kcf")).param("kcf_detect_thresh", thresh).param("init_rect", std::vector<double>{288, 208, 64, 64});
    h.open();
    for (int i = 0; i < 5; ++i) {
      auto f = std::make_shared<perspecta::RgbdFrame>(*frames[std::size_t(i)]);
      if (i > 0)
        for (std::size_t k = 0; k < f->rgb.data.size(); ++k) f->rgb.data[k] = std::uint8_t((k * 2654435761u) >> 24);
      h.push("frame", f);
      h.tick();
      valid[thresh] += h.output<perspecta::ObjectTrack>("track")->valid ? '1' : '0';
    }
  }
  EXPECT_EQ(valid[0.0], "11111");
  EXPECT_EQ(valid[0.5], "11111");
  EXPECT_EQ(valid[1.0], "11000");
}
