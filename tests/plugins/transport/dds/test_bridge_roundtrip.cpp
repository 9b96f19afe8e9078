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

std::shared_ptr<PerceptionMatrix> perception() {
  auto p = std::make_shared<PerceptionMatrix>();
  p->index = 17;
  p->heads = 2;
  p->objects = 3;
  p->head_ids = {4, 9};
  p->object_ids = {1, 2, 3};
  p->object_labels = {"cup", "cereal box", "ball"};
  for (int k = 0; k < 6; ++k)
    p->entries.push_back(PerceptionEntry{Eigen::Vector3d(0.1 * k, -0.3 + k, 1.0 / 3.0 * k), k % 2 == 0, Side(k % 3)});
  return p;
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
    const std::string topic = std::string("/rt/zero_copy_") + color;
    Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
    on_loopback(pub, topic, "perspecta.RgbdFrame").param("color_encoding", color).param("depth_encoding", depth);
    pub.param("qos", "lossless");
    pub.open();
    Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
    on_loopback(sub, topic, "perspecta.RgbdFrame").param("wait_for_publisher_s", 5.0).param("qos", "lossless");
    sub.param("report_loss", true);
    sub.open();
    constexpr int kFrames = 4;
    for (int i = 0; i < kFrames; ++i) {
      auto f = dds::testing::test_frame(i);
      pub.push("in", f);
      pub.tick();
      ASSERT_TRUE(sub.tick()) << color << " frame " << i;
      const auto g = sub.output<RgbdFrame>("out");
      ASSERT_TRUE(g);
      EXPECT_EQ(g->rgb.data, f->rgb.data) << color << " frame " << i;
      if (std::string(depth) == "32FC1") {
        EXPECT_EQ(g->depth.data, f->depth.data) << "frame " << i;
      } else {
        ASSERT_EQ(g->depth.data.size(), f->depth.data.size());
        for (std::size_t k = 0; k < f->depth.data.size(); ++k)
          ASSERT_NEAR(g->depth.data[k], f->depth.data[k], 0.0005f + 1e-6f) << "pixel " << k << " frame " << i;
      }
    }
    pub.finish();
    sub.finish();
    const auto loss = sub.output<Metrics>("loss");
    ASSERT_TRUE(loss);
    double zero_copy = -1;
    for (const auto& [k, v] : loss->values)
      if (k == "dds_zero_copy_images") zero_copy = v;
    // Colour and depth of every frame but the first (its size is not known before it arrives).
    EXPECT_EQ(zero_copy, 2.0 * (kFrames - 1)) << color << " / " << depth;
  }
}

// A ROS 2 camera marks missing 32FC1 depth with NaN (or infinity); perspecta's convention is
// 0. Both receiving paths (the first frame copied, later ones deserialised into the image's own
// storage) turn NaN, infinities and negative depths into 0 and leave valid ones bit-exact.
TEST(DdsRoundTrip, InvalidDepthArrivesAsZeroOnBothPaths) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const std::string topic = "/rt/invalid_depth";
  Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  on_loopback(pub, topic, "perspecta.RgbdFrame").param("qos", "lossless");
  pub.open();
  Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  on_loopback(sub, topic, "perspecta.RgbdFrame").param("wait_for_publisher_s", 5.0).param("qos", "lossless");
  sub.open();
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), -1.f, -1e-30f};
  for (int i = 0; i < 3; ++i) {
    auto f = dds::testing::test_frame(i);
    std::vector<float> expected = f->depth.data;
    for (std::size_t k = 0; k < f->depth.data.size(); k += 7) {
      f->depth.data[k] = bad[(k / 7) % 5];
      expected[k] = 0.f;
    }
    pub.push("in", f);
    pub.tick();
    ASSERT_TRUE(sub.tick()) << "frame " << i;
    const auto g = sub.output<RgbdFrame>("out");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->depth.data, expected) << "frame " << i;
  }
  pub.finish();
  sub.finish();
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
  auto p = perception();
  MessagePtr out = round_trip("/rt/perception", p);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->content_hash(), p->content_hash());
}

TEST(DdsRoundTrip, EveryOtherMappedTypeIsBitExact) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  std::vector<MessagePtr> msgs;
  {
    auto h = std::make_shared<HeadPoses>();
    h->index = 4;
    HeadPose a;
    a.id = 7;
    a.centre_K = {2.0, 0.1, 0.3};
    a.T_K_H = pose_from_ypr({1.9, 0.1, 0.35}, 2.9, -0.1, 0.05);
    a.confidence = 0.75;
    h->heads = {a, a};
    h->heads[1].id = 8;
    h->T_R_K = camera_mount(0.575, deg2rad(26.0));
    msgs.push_back(h);
  }
  {
    auto h = std::make_shared<HeadPositions>();
    h->index = 4;
    h->positions_K = {{2.0, 0.3, 0.4}, {2.5, -0.3, 0.45}};
    h->T_R_K = camera_mount(0.5, 0.2);
    msgs.push_back(h);
  }
  {
    auto o = std::make_shared<Objects>();
    o->index = 4;
    o->objects = {Object{1, "cup", {1.0, 0.2, 0.7}, 0.05, 0.9}, Object{2, "box", {1.2, -0.2, 0.8}, 0.12, 1.0}};
    msgs.push_back(o);
  }
  {
    auto s = std::make_shared<VisibilityMatrix>();
    s->index = 2;
    s->heads = 1;
    s->objects = 2;
    s->head_ids = {1};
    s->object_ids = {1, 2};
    s->object_labels = {"a", "b"};
    s->traces = {LineOfSight{true, {1, 2, 3}, {4, 5, 6}, {4, 5, 6}}, LineOfSight{false, {1, 2, 3}, {7, 8, 9}, {5, 6, 7}}};
    msgs.push_back(s);
  }
  {
    auto l = std::make_shared<SideMatrix>();
    l->index = 2;
    l->heads = 1;
    l->objects = 2;
    l->head_ids = {1};
    l->object_ids = {1, 2};
    l->object_labels = {"a", "b"};
    l->sides = {Side::left, Side::right};
    l->azimuth_rad = {0.4, -0.3};
    msgs.push_back(l);
  }
  {
    auto m = std::make_shared<Metrics>();
    m->index = 9;
    m->set("accuracy", 0.875);
    m->set("undefined", std::nan(""));
    msgs.push_back(m);
  }
  {
    auto c = std::make_shared<PointCloud>();
    c->index = 3;
    c->width = 4;
    c->points = {{0.1f, 0.2f, 0.3f}, {1, 2, 3}, {std::nanf(""), 0, 0}, {-1, -2, -3}};
    c->colors = {{{1, 2, 3}}, {{4, 5, 6}}, {{7, 8, 9}}, {{250, 251, 252}}};
    c->T_R_K = camera_mount(0.5, 0.3);
    msgs.push_back(c);
  }
  {
    auto t = std::make_shared<ObjectTrack>();
    t->index = 11;
    t->sequence = 2;
    t->valid = true;
    t->box = Rect{10, 20, 30, 40};
    t->point = {25, 35};
    t->score = 0.93;
    t->depth_m = 0.8;
    msgs.push_back(t);
  }
  {
    auto tr = std::make_shared<Trajectory>();
    tr->name = "demo";
    tr->dims = {"x", "y"};
    tr->t = {0, 0.1, 0.2};
    tr->samples.resize(3, 2);
    tr->samples << 1, 2, 3, 4, 5, 6;
    msgs.push_back(tr);
  }
  {
    auto im = std::make_shared<ImageMessage>();
    im->index = 6;
    im->name = "view_1";
    im->image = ColorImage(8, 4);
    for (std::size_t i = 0; i < im->image.data.size(); ++i) im->image.data[i] = std::uint8_t(i * 7);
    msgs.push_back(im);
  }
  {
    auto s = std::make_shared<SceneTruth>();
    s->index = 5;
    s->heads = *std::static_pointer_cast<const HeadPoses>(msgs[0]);
    s->objects = *std::static_pointer_cast<const Objects>(msgs[2]);
    s->visibility = *std::static_pointer_cast<const VisibilityMatrix>(msgs[3]);
    s->sides = *std::static_pointer_cast<const SideMatrix>(msgs[4]);
    s->skeleton.positions_K = {{1, 2, 3}};
    s->object_poses_K = {camera_mount(1, 0.2), camera_mount(2, 0.1)};
    s->T_W_R = pose_from_ypr({3, 2, 1}, 0.1, 0.2, 0.3);
    msgs.push_back(s);
  }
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
