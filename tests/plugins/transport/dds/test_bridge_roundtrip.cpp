// Every mapped message type through Cyclone DDS and back (CDR serialisation included:
// Cyclone serialises for local readers too), in a private network namespace.
#include <gtest/gtest.h>

#include <limits>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/publish_node.hpp"
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/image_message.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta/testing/harness.hpp"
#include "loopback_params.hpp"
#include "private_network.hpp"
#include "test_messages.hpp"

using namespace perspecta;
using perspecta::testing::Harness;

namespace {

using dds::testing::on_loopback;

// Publishes `m` on `topic` and returns what dds.subscribe emits for it.
MessagePtr round_trip(const std::string& topic, MessagePtr m, const std::map<std::string, ParamValue>& pub_params = {}) {
  Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  on_loopback(pub, topic, std::string(m->type_name()));
  for (const auto& [k, v] : pub_params) pub.param(k, v);
  pub.open();
  Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  on_loopback(sub, topic, std::string(m->type_name()));
  sub.param("wait_for_publisher_s", 5.0);
  sub.open();
  pub.push("in", m);
  pub.tick();
  EXPECT_TRUE(sub.tick());
  MessagePtr out = sub.output_message("out");
  pub.finish();
  sub.finish();
  return out;
}


// A lossless publisher and subscriber of RgbdFrames on `topic`, with the given encodings: send()
// publishes a frame and returns what the subscriber emits for it; zero_copy_images() (after
// finish()) is the subscriber's count of images received without a copy.
class FrameLink {
 public:
  FrameLink(const std::string& topic, const char* color = "bgr8", const char* depth = "32FC1")
      : pub_(std::make_unique<dds::DdsPublish>(), "pub"), sub_(std::make_unique<dds::DdsSubscribe>(), "sub") {
    on_loopback(pub_, topic, "perspecta.RgbdFrame").param("color_encoding", color).param("depth_encoding", depth);
    pub_.param("qos", "lossless").open();
    on_loopback(sub_, topic, "perspecta.RgbdFrame").param("wait_for_publisher_s", 5.0).param("qos", "lossless");
    sub_.param("report_loss", true).open();
  }
  std::shared_ptr<const RgbdFrame> send(const std::shared_ptr<RgbdFrame>& f) {
    pub_.push("in", f);
    pub_.tick();
    if (!sub_.tick()) return nullptr;
    return sub_.output<RgbdFrame>("out");
  }
  void finish() {
    pub_.finish();
    sub_.finish();
  }
  double zero_copy_images() {
    const auto loss = sub_.output<Metrics>("loss");
    if (loss)
      for (const auto& [k, v] : loss->values)
        if (k == "dds_zero_copy_images") return v;
    return -1;
  }

 private:
  Harness pub_, sub_;
};

// The received frame's pixels against the sent ones: colour exact, depth exact for 32FC1 and to
// the rounding to millimetres for 16UC1.
void expect_same_pixels(const RgbdFrame& got, const RgbdFrame& sent, const std::string& depth, const std::string& what) {
  EXPECT_EQ(got.rgb.width, sent.rgb.width) << what;
  EXPECT_EQ(got.rgb.data, sent.rgb.data) << what;
  if (depth == "32FC1") {
    EXPECT_EQ(got.depth.data, sent.depth.data) << what;
    return;
  }
  ASSERT_EQ(got.depth.data.size(), sent.depth.data.size()) << what;
  for (std::size_t k = 0; k < sent.depth.data.size(); ++k)
    ASSERT_NEAR(got.depth.data[k], sent.depth.data[k], 0.0005f + 1e-6f) << "pixel " << k << ", " << what;
}

}  // namespace

TEST(DdsRoundTrip, FrameIsBitExactWithBgr8And32FC1) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  auto f = dds::testing::test_frame(5);
  MessagePtr out = round_trip("/rt/frame", f);
  ASSERT_TRUE(out);
  ASSERT_EQ(out->type_name(), RgbdFrame::kType);
  EXPECT_EQ(out->content_hash(), f->content_hash());
  const auto& g = static_cast<const RgbdFrame&>(*out);
  EXPECT_EQ(g.rgb.data, f->rgb.data);
  EXPECT_EQ(g.depth.data, f->depth.data);
  EXPECT_TRUE(g.T_R_K.matrix() == f->T_R_K.matrix());
  EXPECT_EQ(g.stamp, f->stamp);
}

// Issue 13: no copy of the pixels after Cyclone's deserialisation. From the second frame of a
// stream on, each part's sample is primed with storage sized like the last one, Cyclone
// deserialises the pixels into it, and the image takes it over (rows packed, rgb8 swapped,
// 16UC1 widened in place). Both encodings of each kind, bit-exact as through the copying path.
TEST(DdsRoundTrip, PixelsAreDeserialisedIntoTheImagesOwnStorage) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  for (const auto& [color, depth] : {std::pair<const char*, const char*>{"bgr8", "32FC1"}, {"rgb8", "16UC1"}}) {
    FrameLink link(std::string("/rt/zero_copy_") + color, color, depth);
    constexpr int kFrames = 4;
    for (int i = 0; i < kFrames; ++i) {
      auto f = dds::testing::test_frame(i);
      const auto g = link.send(f);
      ASSERT_TRUE(g) << color << " frame " << i;
      expect_same_pixels(*g, *f, depth, std::string(color) + " frame " + std::to_string(i));
    }
    link.finish();
    // Colour and depth of every frame but the first (its size is not known before it arrives).
    EXPECT_EQ(link.zero_copy_images(), 2.0 * (kFrames - 1)) << color << " / " << depth;
  }
}

// A camera that changes its resolution mid-stream (a ROS 2 driver reconfigured): the storage
// primed for the next take is sized like the last frame's, and Cyclone fills at most a primed
// sequence's maximum. Larger frames must still arrive whole, smaller ones exactly, both
// encodings, and the stream go on afterwards.
TEST(DdsRoundTrip, FramesThatChangeSizeMidStreamArriveWhole) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  for (const auto& [color, depth] : {std::pair<const char*, const char*>{"bgr8", "32FC1"}, {"rgb8", "16UC1"}}) {
    FrameLink link(std::string("/rt/resize_") + color, color, depth);
    const std::pair<int, int> sizes[] = {{64, 48}, {64, 48}, {160, 120}, {160, 120}, {32, 24}, {32, 24}, {160, 120}};
    int i = 0;
    for (const auto& [w, h] : sizes) {
      auto f = dds::testing::test_frame(i, w, h);
      const auto g = link.send(f);
      ASSERT_TRUE(g) << color << " frame " << i << " (" << w << "x" << h << ")";
      expect_same_pixels(*g, *f, depth, std::string(color) + " frame " + std::to_string(i++));
    }
    link.finish();
    // Without a copy: frames 1, 3 (same size as the last), 4, 5 (smaller: they fit). Copied:
    // frame 0 (no size known yet), 2 and 6 (larger than the last: read again, whole), colour
    // and depth each.
    EXPECT_EQ(link.zero_copy_images(), 2.0 * 4) << color << " / " << depth;
  }
}

// A short stream written, acknowledged and its writer gone before the subscriber's first tick
// (the other part of a split graph opened slowly: once under the sanitizers, the perception part
// waited 60 s for a publisher that had come and gone): what was sent is received, then the
// stream ends, instead of "no publisher".
TEST(DdsRoundTrip, AStreamWrittenAndGoneBeforeTheFirstTickIsReceived) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const std::string topic = "/rt/gone_early";
  Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  on_loopback(sub, topic, "perspecta.PerceptionMatrix").param("wait_for_publisher_s", 3.0).param("qos", "lossless");
  sub.open();
  auto p = dds::testing::test_perception();
  {
    Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
    on_loopback(pub, topic, "perspecta.PerceptionMatrix").param("qos", "lossless").param("wait_for_subscribers", 1);
    pub.open();
    for (int i = 0; i < 3; ++i) {
      pub.push("in", p);
      pub.tick();
    }
    pub.finish();   // waits for the reader's acknowledgements
    pub.close();
  }
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(sub.tick()) << "message " << i;
    const auto m = sub.output_message("out");
    ASSERT_TRUE(m) << "message " << i;
    EXPECT_EQ(m->content_hash(), p->content_hash());
  }
  EXPECT_FALSE(sub.tick()) << "the stream of a publisher that left goes on";
  sub.finish();
}

// A ROS 2 camera marks missing 32FC1 depth with NaN (or infinity); perspecta's convention is
// 0. Both receiving paths (the first frame copied, later ones deserialised into the image's own
// storage) turn NaN, infinities and negative depths into 0 and leave valid ones bit-exact.
TEST(DdsRoundTrip, InvalidDepthArrivesAsZeroOnBothPaths) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  FrameLink link("/rt/invalid_depth");
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), -1.f, -1e-30f};
  for (int i = 0; i < 3; ++i) {
    auto f = dds::testing::test_frame(i);
    std::vector<float> expected = f->depth.data;
    for (std::size_t k = 0; k < f->depth.data.size(); k += 7) {
      f->depth.data[k] = bad[(k / 7) % 5];
      expected[k] = 0.f;
    }
    const auto g = link.send(f);
    ASSERT_TRUE(g) << "frame " << i;
    EXPECT_EQ(g->depth.data, expected) << "frame " << i;
  }
  link.finish();
  EXPECT_EQ(link.zero_copy_images(), 2.0 * 2) << "the zero-copy path was not taken";
}

// Once the graph lets go of a received frame, its pixel storage receives a later frame (no
// allocation and zeroing of 2 MB per frame); a frame still held is never written into.
TEST(DdsRoundTrip, ReleasedFramesPixelStorageReceivesLaterFrames) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const std::string topic = "/rt/recycle";
  Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  on_loopback(pub, topic, "perspecta.RgbdFrame").param("qos", "lossless");
  pub.open();
  Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  on_loopback(sub, topic, "perspecta.RgbdFrame").param("wait_for_publisher_s", 5.0).param("qos", "lossless");
  sub.param("report_loss", true);
  sub.open();
  constexpr int kFrames = 8;
  std::shared_ptr<const RgbdFrame> held;   // frame 1, kept while the others arrive
  for (int i = 0; i < kFrames; ++i) {
    auto f = dds::testing::test_frame(i);
    pub.push("in", f);
    pub.tick();
    ASSERT_TRUE(sub.tick()) << "frame " << i;
    const auto g = sub.output<RgbdFrame>("out");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->content_hash(), f->content_hash()) << "frame " << i;
    if (i == 1) held = g;
  }
  pub.finish();
  sub.finish();
  ASSERT_TRUE(held);
  EXPECT_EQ(held->content_hash(), dds::testing::test_frame(1)->content_hash()) << "a held frame was written into";
  const auto loss = sub.output<Metrics>("loss");
  ASSERT_TRUE(loss);
  double recycled = -1;
  for (const auto& [k, v] : loss->values)
    if (k == "dds_recycled_images") recycled = v;
  // Frame 0 is copied (its size is not known before it arrives). The storage for frame k + 1 is
  // primed right after frame k's sample is taken, so frames 1 to 3 get fresh storage (frame 1 is
  // held; frame 2 is decoded after frame 3's storage was primed); from frame 4 on, colour and
  // depth go into the storage of the frame two before.
  EXPECT_EQ(recycled, 2.0 * (kFrames - 4));
}

TEST(DdsRoundTrip, Rgb8And16UC1AreRos2sConventions) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  auto f = dds::testing::test_frame(3);
  MessagePtr out = round_trip("/rt/frame16", f,
                              {{"color_encoding", std::string("rgb8")}, {"depth_encoding", std::string("16UC1")}});
  ASSERT_TRUE(out);
  const auto& g = static_cast<const RgbdFrame&>(*out);
  EXPECT_EQ(g.rgb.data, f->rgb.data);   // swapped on the wire, swapped back
  ASSERT_EQ(g.depth.data.size(), f->depth.data.size());
  double worst = 0;
  for (std::size_t i = 0; i < g.depth.data.size(); ++i) worst = std::max(worst, double(std::abs(g.depth.data[i] - f->depth.data[i])));
  EXPECT_LE(worst, 0.0005 + 1e-6);   // millimetres: rounding to the nearest
}

TEST(DdsRoundTrip, PerceptionMatrixIsBitExact) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  auto p = dds::testing::test_perception();
  MessagePtr out = round_trip("/rt/perception", p);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->content_hash(), p->content_hash());
}

TEST(DdsRoundTrip, EveryOtherMappedTypeIsBitExact) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const std::vector<MessagePtr> msgs = dds::testing::every_other_mapped_message();
  int k = 0;
  for (const MessagePtr& m : msgs) {
    SCOPED_TRACE(std::string(m->type_name()));
    MessagePtr out = round_trip("/rt/type" + std::to_string(k++), m);
    ASSERT_TRUE(out);
    EXPECT_EQ(out->type_name(), m->type_name());
    EXPECT_EQ(out->content_hash(), m->content_hash());
  }
  // Everything perspecta_msgs maps is covered here or above.
  EXPECT_EQ(dds::codec_types().size(), msgs.size() + 2);
}
