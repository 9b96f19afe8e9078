// sensor.rosbag2 on bags the test writes (MCAP with schemas, .db3 without definitions).
#include <cstdio>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/ros_image.hpp"
#include "perspecta/sensors/rosbag2_player.hpp"
#include "perspecta/testing/conformance/sensor_driver.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"
#include "test_bag_writer.hpp"

namespace fs = std::filesystem;
using perspecta::InvalidInput;
using perspecta::RgbdFrame;
using perspecta::sensors::Rosbag2Player;
using perspecta::testing::TestBag;

namespace {

fs::path bag_file(const std::string& name, const TestBag& b, bool db3 = false) {
  const fs::path dir = perspecta::testing::fresh_test_dir("rosbag2-player", name);
  fs::create_directories(dir);
  const fs::path f = dir / (db3 ? "bag.db3" : "bag.mcap");
  if (db3) {
    perspecta::testing::write_test_bag_db3(f, b);
  } else {
    perspecta::testing::write_test_bag_mcap(f, b);
  }
  return f;
}

void expect_frames(const fs::path& bag, const TestBag& b) {
  SCOPED_TRACE(bag.string() + " depth " + b.depth_encoding + " colour " + b.rgb_encoding);
  perspecta::testing::Harness h(std::make_unique<Rosbag2Player>(), "camera");
  h.param("bag", bag.string()).param("world_frame", "odom").open();
  for (int i = 0; i < b.frames; ++i) {
    ASSERT_TRUE(h.tick());
    const auto f = h.output<RgbdFrame>("frame");
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, i);
    EXPECT_NEAR(f->stamp, 100.0 + 0.1 * (i + 1), 1e-9);
    EXPECT_EQ(f->intrinsics.fx, 4.0);
    EXPECT_EQ(f->intrinsics.fy, 5.0);
    EXPECT_EQ(f->intrinsics.cx, 1.5);
    EXPECT_EQ(f->intrinsics.cy, 1.0);
    ASSERT_EQ(f->depth.width, b.width);
    ASSERT_EQ(f->rgb.width, b.width);
    for (int v = 0; v < b.height; ++v)
      for (int u = 0; u < b.width; ++u) {
        EXPECT_NEAR(f->depth.at(u, v), perspecta::testing::test_depth(i, u, v), 1e-3);
        for (int c = 0; c < 3; ++c) {
          const int source_c = b.rgb_encoding == "mono8" ? 0 : c;
          EXPECT_EQ(f->rgb.at(u, v, c), perspecta::testing::test_colour(i, u, v, source_c));
        }
      }
    // K is the camera body: 1 m above R, looking along R's x (the optical frame rotated back).
    EXPECT_TRUE(f->T_R_K.isApprox(perspecta::camera_mount(1.0, 0.0), 1e-9)) << f->T_R_K.matrix();
    ASSERT_TRUE(f->has_world_pose);
    EXPECT_NEAR(f->T_W_R.translation().x(), 0.5 * i, 1e-12);
  }
  EXPECT_FALSE(h.tick());
}

}  // namespace

TEST(Rosbag2Player, McapBagBecomesTimeMatchedFramesWithTf) {
  for (const std::string depth : {"16UC1", "32FC1"}) {
    for (const std::string colour : {"rgb8", "bgr8", "mono8"}) {
      TestBag b;
      b.depth_encoding = depth;
      b.rgb_encoding = colour;
      expect_frames(bag_file("mcap-" + depth + "-" + colour, b), b);
    }
  }
}

TEST(Rosbag2Player, Db3BagWithoutDefinitionsUsesTheBuiltInOnes) {
  TestBag b;
  b.with_unknown_topic = false;  // a .db3 has no definition for it: see the next test
  expect_frames(bag_file("db3", b, true), b);
}

TEST(Rosbag2Player, UnknownTypesAreListedAndSkipped) {
  TestBag b;
  perspecta::testing::Harness h(std::make_unique<Rosbag2Player>(), "camera");
  h.param("bag", bag_file("unknown-db3", b, true).string()).open();  // /gadget: no definition
  for (int i = 0; i < b.frames; ++i) ASSERT_TRUE(h.tick());
  EXPECT_FALSE(h.tick());
}

TEST(Rosbag2Player, UnmatchedColourIsDroppedNotPaired) {
  TestBag b;
  b.rgb_offset_s = 0.05;  // beyond max_difference_s 0.02
  perspecta::testing::Harness h(std::make_unique<Rosbag2Player>(), "camera");
  h.param("bag", bag_file("unmatched", b).string()).open();
  EXPECT_FALSE(h.tick());
}

TEST(Rosbag2Player, MissingTopicNamesBagAndTopic) {
  TestBag b;
  const fs::path bag = bag_file("missing-topic", b);
  perspecta::testing::Harness h(std::make_unique<Rosbag2Player>(), "camera");
  h.param("bag", bag.string()).param("depth_topic", "/kinect/depth");
  try {
    h.open();
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bag.string()), std::string::npos) << what;
    EXPECT_NE(what.find("'/kinect/depth'"), std::string::npos) << what;
  }
}

TEST(Rosbag2Player, WrongRobotFrameNamesTheFrames) {
  TestBag b;
  perspecta::testing::Harness h(std::make_unique<Rosbag2Player>(), "camera");
  h.param("bag", bag_file("frames", b).string()).param("robot_frame", "base_footprint").open();
  try {
    h.tick();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'base_footprint'"), std::string::npos) << e.what();
  }
}

TEST(RosImage, UnsupportedEncodingsAreNamed) {
  perspecta::cdr::Value img;
  img.kind = perspecta::cdr::Value::Kind::Struct;
  perspecta::cdr::Value enc;
  enc.kind = perspecta::cdr::Value::Kind::String;
  enc.s = "yuv422";
  img.fields.emplace_back("encoding", enc);
  EXPECT_THROW(perspecta::sensors::color_from_ros(img, "t"), InvalidInput);
  EXPECT_THROW(perspecta::sensors::depth_from_ros(img, 0.001, "t"), InvalidInput);
}

PERSPECTA_SENSOR_DRIVER_CONFORMANCE(
    Rosbag2, [] { return std::make_unique<Rosbag2Player>(); },
    (perspecta::testing::SensorParams{{"bag", bag_file("conformance", TestBag{}).string()}}), 3)

// A 128 MB bag of 640x480 frames streams through the reader and the assembler in bounded
// memory. Measured 4.6 MB beyond one frame here and 4.4 MB for 1 GB (bench_bag_streaming,
// docs/benchmarks.md); the test allows 25 MB for allocator noise, the bound is 100 MB.
TEST(Rosbag2Streaming, ResidentMemoryStaysBoundedBeyondOneFrame) {
  const fs::path dir = perspecta::testing::fresh_test_dir("rosbag2-player", "streaming");
  fs::create_directories(dir);
  const fs::path bag = dir / "large.mcap";
  const int written = perspecta::testing::write_large_bag_mcap(bag, 128u << 20);
  const auto r = perspecta::testing::stream_large_bag(bag);
  EXPECT_EQ(r.frames, written);
  EXPECT_LE(r.beyond_one_frame_mb(), 25.0) << "before " << r.resident_before_mb << " MB, peak " << r.peak_resident_mb << " MB";
  std::printf("resident before %.1f MB, peak %.1f MB, beyond one frame %.1f MB (%d frames)\n", r.resident_before_mb,
              r.peak_resident_mb, r.beyond_one_frame_mb(), r.frames);
}
