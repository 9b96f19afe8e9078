// Cross-vendor interop: a Fast DDS program (ROS 2's default middleware's DDS) receives
// perspecta's sensor_msgs/msg/Image and sends it back; dds.subscribe gets it bit-exact.
#include <gtest/gtest.h>

#include <iomanip>
#include <sstream>

#include "peer_process.hpp"
#include "perspecta/dds/publish_node.hpp"
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/messages/image_message.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"
#include "loopback_params.hpp"
#include "private_network.hpp"

using namespace perspecta;
using perspecta::testing::Harness;

namespace {

std::string fnv1a_hex(const std::vector<std::uint8_t>& d) {
  std::uint64_t h = 14695981039346656037ULL;
  for (std::uint8_t b : d) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

}  // namespace

// A ROS 2 node on Fast DDS subscribes to the image topic alone, never to perspecta's optional
// extras (frame_info): the publisher counts subscribers on the parts a subscriber must take. Until
// 2026-12-22 it waited for readers on every part, so this test timed out with discovery complete
// (a packet capture showed SEDP finishing within 1.2 s; `PERSPECTA_DDS_NETNS_READY=1` under
// `unshare -n` lets tcpdump on that namespace's lo see the test's traffic).
TEST(DdsInterop, FastDdsReceivesPerspectasImageAndSendsOneBackBitExact) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const auto dir = perspecta::testing::fresh_test_dir("dds", "interop");
  dds::testing::PeerProcess fast({FASTDDS_PEER_PATH, "/interop/to_fastdds", "/interop/from_fastdds", "20"}, dir, "fastdds");
  ASSERT_TRUE(fast.wait_for_output("ready", 10)) << fast.out() << fast.err();

  auto img = std::make_shared<ImageMessage>();
  img->index = 3;
  img->name = "camera_optical_frame";
  img->image = ColorImage(64, 48);
  for (std::size_t i = 0; i < img->image.data.size(); ++i) img->image.data[i] = std::uint8_t((i * 31) ^ (i >> 5));

  Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  dds::testing::on_loopback(sub, "/interop/from_fastdds", "perspecta.Image").param("wait_for_publisher_s", 15.0).open();
  Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  dds::testing::on_loopback(pub, "/interop/to_fastdds", "perspecta.Image").param("wait_for_subscribers", 1).param("wait_for_subscribers_s", 15.0).open();
  pub.push("in", img);
  pub.tick();

  ASSERT_TRUE(fast.wait_for_output("\"event\":\"received\"", 15)) << fast.out() << fast.err();
  ASSERT_TRUE(sub.tick()) << fast.out() << fast.err();
  const auto back = sub.output<ImageMessage>("out");
  ASSERT_TRUE(back);
  EXPECT_EQ(fast.wait(10), 0) << fast.out() << fast.err();
  pub.finish();

  // What Fast DDS decoded from perspecta's CDR: the ROS 2 fields and the very bytes.
  nlohmann::json got;
  std::istringstream lines(fast.out());
  for (std::string line; std::getline(lines, line);)
    if (line.find("\"received\"") != std::string::npos) got = nlohmann::json::parse(line);
  EXPECT_EQ(got["width"], 64);
  EXPECT_EQ(got["height"], 48);
  EXPECT_EQ(got["encoding"], "bgr8");
  EXPECT_EQ(got["step"], 64 * 3);
  EXPECT_EQ(got["frame_id"], "camera_optical_frame");
  EXPECT_EQ(got["hash"], fnv1a_hex(img->image.data));
  // What dds.subscribe decoded from Fast DDS's CDR.
  EXPECT_EQ(back->name, "fastdds_echo");
  EXPECT_EQ(back->image.width, 64);
  EXPECT_EQ(back->image.height, 48);
  EXPECT_EQ(back->image.data, img->image.data);
}
