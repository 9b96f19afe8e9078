// Bad input at the bridges: a clear InvalidInput naming the topic, never a crash or a hang.
#include <gtest/gtest.h>

#include "perspecta/data_text.hpp"
#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/publish_node.hpp"
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/testing/harness.hpp"
#include "loopback_params.hpp"
#include "private_network.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta_msgs.h"
#include "ros2_msgs.h"

using namespace perspecta;
using perspecta::testing::Harness;

using dds::testing::on_loopback;

namespace {

// The InvalidInput's text, or "" if `f` did not throw one.
template <class F>
std::string invalid_input(F f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DdsBadInput, UnknownTypeNameNamesTopicAndListsTypes) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness sub(std::make_unique<dds::DdsSubscribe>());
  on_loopback(sub, "/bad/type", "perspecta.Nope");
  const std::string e = invalid_input([&] { sub.open(); });
  EXPECT_NE(e.find("'/bad/type'"), std::string::npos) << e;
  EXPECT_NE(e.find("perspecta.Nope"), std::string::npos) << e;
  EXPECT_NE(e.find("perspecta.RgbdFrame"), std::string::npos) << e;
}

TEST(DdsBadInput, TopicWithNoPublisherFailsAfterTheWait) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness sub(std::make_unique<dds::DdsSubscribe>());
  on_loopback(sub, "/bad/silent", "perspecta.PerceptionMatrix").param("wait_for_publisher_s", 0.3).open();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = invalid_input([&] { sub.tick(); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_NE(e.find("'/bad/silent'"), std::string::npos) << e;
  EXPECT_NE(e.find("no publisher"), std::string::npos) << e;
}

TEST(DdsBadInput, TypeMismatchBetweenPublisherAndSubscriberNamesBothTypes) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness pub(std::make_unique<dds::DdsPublish>());
  on_loopback(pub, "/bad/mismatch", "perspecta.Metrics").open();
  Harness sub(std::make_unique<dds::DdsSubscribe>());
  on_loopback(sub, "/bad/mismatch", "perspecta.PerceptionMatrix").param("wait_for_publisher_s", 2.0).open();
  const std::string e = invalid_input([&] { sub.tick(); });
  EXPECT_NE(e.find("'/bad/mismatch'"), std::string::npos) << e;
  EXPECT_NE(e.find("perspecta_msgs::msg::dds_::Metrics_"), std::string::npos) << e;
  EXPECT_NE(e.find("perspecta_msgs/msg/PerceptionMatrix"), std::string::npos) << e;
}

TEST(DdsBadInput, BestEffortWriterDoesNotServeAReliableReader) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness pub(std::make_unique<dds::DdsPublish>());
  on_loopback(pub, "/bad/qos", "perspecta.Metrics").param("qos", "sensor_data").open();
  Harness sub(std::make_unique<dds::DdsSubscribe>());
  on_loopback(sub, "/bad/qos", "perspecta.Metrics").param("wait_for_publisher_s", 2.0).open();
  const std::string e = invalid_input([&] { sub.tick(); });
  EXPECT_NE(e.find("'/bad/qos'"), std::string::npos) << e;
  EXPECT_NE(e.find("reliability"), std::string::npos) << e;
}

TEST(DdsBadInput, MalformedImageSampleNamesTopicAndWhatIsWrong) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  dds::NetworkSettings n;
  n.interface = "lo";
  n.multicast = false;
  n.peers = {"127.0.0.1"};
  n.lease_s = 1.0;   // as the node's (liveliness_s 1)
  auto participant = dds::Participant::get(n, nullptr);
  const dds_entity_t topic = dds_create_topic(participant->handle(), &sensor_msgs_msg_dds__Image__desc, "rt/bad/image",
                                              nullptr, nullptr);
  ASSERT_GT(topic, 0);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t writer = dds_create_writer(participant->handle(), topic, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GT(writer, 0);

  Harness sub(std::make_unique<dds::DdsSubscribe>());
  on_loopback(sub, "/bad/image", "perspecta.Image").param("wait_for_publisher_s", 2.0).open();
  std::vector<std::uint8_t> pixels(100, 7);
  sensor_msgs_msg_dds__Image_ img{};
  img.header.frame_id = const_cast<char*>("x");
  img.width = 10;
  img.height = 10;   // 10x10 bgr8 needs 300 bytes
  img.step = 30;
  img.encoding = const_cast<char*>("bgr8");
  img.data._buffer = pixels.data();
  img.data._length = img.data._maximum = 100;
  ASSERT_EQ(dds_write(writer, &img), 0);
  const std::string e = invalid_input([&] { sub.tick(); });
  EXPECT_NE(e.find("'/bad/image'"), std::string::npos) << e;
  EXPECT_NE(e.find("data has 100 bytes, expected step * height = 300"), std::string::npos) << e;

  img.encoding = const_cast<char*>("yuv422");
  ASSERT_EQ(dds_write(writer, &img), 0);
  const std::string e2 = invalid_input([&] { sub.tick(); });
  EXPECT_NE(e2.find("'/bad/image'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("yuv422"), std::string::npos) << e2;

  // A peer's bytes that are not UTF-8 (the dds_sample fuzz target's first finding): escaped in
  // the message, which stays UTF-8 and names the topic.
  img.encoding = const_cast<char*>("b\xE7r8");
  ASSERT_EQ(dds_write(writer, &img), 0);
  const std::string e3 = invalid_input([&] { sub.tick(); });
  EXPECT_NE(e3.find("'/bad/image'"), std::string::npos) << e3;
  EXPECT_NE(e3.find("encoding 'b\\xE7r8' is not supported"), std::string::npos) << e3;
  EXPECT_FALSE(invalid_utf8_at(e3)) << e3;
  dds_delete(writer);
  dds_delete(topic);
}

TEST(DdsBadInput, PublishingAnotherTypeThanDeclaredNamesTheTopic) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness pub(std::make_unique<dds::DdsPublish>());
  on_loopback(pub, "/bad/declared", "perspecta.Metrics").open();
  pub.push("in", std::make_shared<PerceptionMatrix>());
  const std::string e = invalid_input([&] { pub.tick(); });
  EXPECT_NE(e.find("'/bad/declared'"), std::string::npos) << e;
  EXPECT_NE(e.find("perspecta.PerceptionMatrix"), std::string::npos) << e;
}

TEST(DdsBadInput, BadTopicNameIsRefusedAtOpen) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  Harness pub(std::make_unique<dds::DdsPublish>());
  on_loopback(pub, "camera", "perspecta.RgbdFrame");
  const std::string e = invalid_input([&] { pub.open(); });
  EXPECT_NE(e.find("'camera'"), std::string::npos) << e;
  EXPECT_NE(e.find("must start with '/'"), std::string::npos) << e;
}

// Strings a peer sends are kept with the bytes that are not UTF-8 escaped, so that a label or
// a frame id of a remote publisher cannot break a JSON sink or an error message downstream.
TEST(DdsBadInput, ReceivedStringsThatAreNotUtf8AreEscaped) {
  const dds::Codec* codec = dds::find_codec(Objects::kType);
  ASSERT_TRUE(codec);
  perspecta_msgs_msg_dds__Object_ o{};
  o.label = const_cast<char*>("cup\xFF\xC3");
  perspecta_msgs_msg_dds__Objects_ msg{};
  msg.header.frame_id = const_cast<char*>("camera");
  msg.objects._buffer = &o;
  msg.objects._length = msg.objects._maximum = 1;
  const MessagePtr m = codec->decode({&msg}, "/peer/objects");
  ASSERT_TRUE(m);
  const auto& objects = static_cast<const Objects&>(*m);
  ASSERT_EQ(objects.objects.size(), 1u);
  EXPECT_EQ(objects.objects[0].label, "cup\\xFF\\xC3");
}

// Shapes whose product matches an empty payload for any count (the dds_sample fuzz target's
// second finding, 4 billion rows of 0 columns: past its 10 s limit in the decoder, and every consumer would
// loop as long): refused with the topic and the shape named.
TEST(DdsBadInput, EmptyMatricesOfImplausibleShapeAreRefused) {
  const dds::Codec* trajectory = dds::find_codec(Trajectory::kType);
  ASSERT_TRUE(trajectory);
  perspecta_msgs_msg_dds__Trajectory_ t{};
  t.name = const_cast<char*>("demo");
  t.rows = 4000000000u;
  t.cols = 0;
  const std::string e = invalid_input([&] { trajectory->decode({&t}, "/peer/trajectory"); });
  EXPECT_NE(e.find("'/peer/trajectory'"), std::string::npos) << e;
  EXPECT_NE(e.find("4000000000 rows x 0 columns is implausible"), std::string::npos) << e;
  t.rows = 3;   // 3 x 0 with no samples: a legitimate empty shape
  EXPECT_EQ(invalid_input([&] { trajectory->decode({&t}, "/peer/trajectory"); }), "");

  const dds::Codec* visibility = dds::find_codec(VisibilityMatrix::kType);
  ASSERT_TRUE(visibility);
  perspecta_msgs_msg_dds__VisibilityMatrix_ v{};
  v.heads = 2000000000;
  v.objects = 0;
  const std::string e2 = invalid_input([&] { visibility->decode({&v}, "/peer/visibility"); });
  EXPECT_NE(e2.find("'/peer/visibility'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("2000000000 heads x 0 objects is implausible"), std::string::npos) << e2;
}
