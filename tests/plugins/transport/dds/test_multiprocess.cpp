// Several processes in a network namespace of the test's own (loopback, Cyclone bound to
// lo, multicast off, peer 127.0.0.1): 640x480 RGB-D frames at 30 Hz between dds_peer
// processes, with a subscriber killed and restarted, a publisher killed, and packet loss.
#include <gtest/gtest.h>

#include <cstdlib>

#include "peer_process.hpp"
#include "perspecta/testing/temp_dir.hpp"
#include "private_network.hpp"

using perspecta::dds::testing::PeerProcess;

namespace {

std::vector<std::string> peer(std::vector<std::string> args) {
  args.insert(args.begin(), DDS_PEER_PATH);
  return args;
}

std::filesystem::path dir_for(const std::string& name) { return perspecta::testing::fresh_test_dir("dds", name); }

std::string describe(const PeerProcess& p) { return "stdout:\n" + p.out() + "\nstderr:\n" + p.err(); }

// Drops `per_mille` of the UDP packets arriving at any socket of this namespace (silently,
// as a lossy network does: see HalfAPercentPacketLossBestEffortCountsGaps).
bool drop_packets(int per_mille) {
  const std::string cmd =
      "nft add table inet perspecta_loss && "
      "nft add chain inet perspecta_loss input '{ type filter hook input priority 0; }' && "
      "nft add rule inet perspecta_loss input meta l4proto udp numgen random mod 1000 lt " +
      std::to_string(per_mille) + " counter drop";
  return std::system(cmd.c_str()) == 0;
}

long dropped_by_nft() {
  FILE* p = popen("nft list table inet perspecta_loss", "r");
  if (!p) return -1;
  char buf[512];
  std::string out;
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  const auto at = out.find("packets ");
  return at == std::string::npos ? -1 : std::atol(out.c_str() + at + 8);
}

}  // namespace

TEST(DdsMultiProcess, ThreeHundredFramesAt30HzReliableLoseNothing) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const auto dir = dir_for("reliable300");
  PeerProcess sub(peer({"subscribe", "--topic", "/cam", "--qos", "lossless"}), dir, "sub");
  PeerProcess pub(peer({"publish", "--topic", "/cam", "--qos", "lossless", "--frames", "300", "--rate", "30",
                        "--subscribers", "1"}),
                  dir, "pub");
  ASSERT_EQ(pub.wait(60), 0) << describe(pub);
  ASSERT_EQ(sub.wait(20), 0) << describe(sub);
  const auto r = sub.result();
  ASSERT_FALSE(r.is_null()) << describe(sub);
  EXPECT_EQ(r["received"], 300) << describe(sub);
  EXPECT_EQ(r["exact"], 300);
  EXPECT_EQ(r["dds_lost"], 0);
  EXPECT_EQ(r["first_index"], 0);
  // 300 frames at 30 Hz take 10 s at least; more only if this (shared, 2-core) machine
  // cannot keep up, which reliable keep-all turns into a slower publisher, not into loss.
  const double duration = pub.result()["duration_s"].get<double>();
  EXPECT_GE(duration, 9.9) << describe(pub);
  std::cerr << "300 frames in " << duration << " s, first frame after " << r["first_ms"] << " ms\n";
}

TEST(DdsMultiProcess, KilledSubscriberIsReplacedWithoutStallingThePublisher) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const auto dir = dir_for("kill_sub");
  auto first = std::make_unique<PeerProcess>(peer({"subscribe", "--topic", "/cam"}), dir, "sub1");
  PeerProcess pub(peer({"publish", "--topic", "/cam", "--frames", "180", "--rate", "30", "--subscribers", "1"}), dir, "pub");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  first->kill9();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  PeerProcess second(peer({"subscribe", "--topic", "/cam"}), dir, "sub2");
  ASSERT_EQ(pub.wait(30), 0) << describe(pub);
  ASSERT_EQ(second.wait(20), 0) << describe(second);
  const auto p = pub.result(), s = second.result();
  // No write held up by the dead reader until its lease ends (1 s) or Cyclone's blocking
  // limit (10 s): the longest pause between two frames stays below a second.
  EXPECT_LT(p["max_gap_ms"].get<double>(), 1000.0) << describe(pub);
  std::cerr << "publisher: 180 frames in " << p["duration_s"] << " s, longest pause " << p["max_gap_ms"]
            << " ms; new subscriber's first frame after " << s["first_ms"] << " ms (process start-up "
            << s["startup_ms"] << " ms before)\n";
  // The new subscriber's first frame within 1 s of its reader's creation (its process
  // start-up before that is reported as startup_ms), and every frame after it exact.
  // Keep-last 10 (ROS 2's default profile) lets a reader slower than 30 Hz skip frames;
  // it stays with the stream to its last frame.
  EXPECT_GT(s["received"].get<int>(), 10) << describe(second);
  EXPECT_EQ(s["last_index"], 179) << describe(second);
  EXPECT_LT(s["first_ms"].get<double>(), 1000.0) << describe(second);
  EXPECT_EQ(s["received"], s["exact"]);
}

TEST(DdsMultiProcess, KilledPublisherEndsTheSubscribersStreamAfterTheLease) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const auto dir = dir_for("kill_pub");
  PeerProcess sub(peer({"subscribe", "--topic", "/cam", "--liveliness", "1"}), dir, "sub");
  PeerProcess pub(peer({"publish", "--topic", "/cam", "--frames", "100000", "--rate", "30", "--liveliness", "1",
                        "--subscribers", "1"}),
                  dir, "pub");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto killed = std::chrono::steady_clock::now();
  pub.kill9();
  ASSERT_EQ(sub.wait(10), 0) << describe(sub);
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LT(after, 4.0) << "the subscriber took " << after << " s to notice";
  EXPECT_GT(sub.result()["received"].get<int>(), 5) << describe(sub);
  EXPECT_NE(sub.out().find("the publisher of topic '/cam' is gone (no liveliness within"), std::string::npos)
      << describe(sub);
  std::cerr << "subscriber ended " << after << " s after the publisher was killed\n";
}

TEST(DdsMultiProcess, HalfAPercentPacketLossReliableLosesNothing) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  ASSERT_TRUE(drop_packets(5)) << "nft could not add the loss rule";
  const auto dir = dir_for("loss");
  {
    PeerProcess sub(peer({"subscribe", "--topic", "/reliable", "--qos", "lossless"}), dir, "sub_rel");
    PeerProcess pub(peer({"publish", "--topic", "/reliable", "--qos", "lossless", "--frames", "150", "--rate", "30",
                          "--subscribers", "1"}),
                    dir, "pub_rel");
    ASSERT_EQ(pub.wait(60), 0) << describe(pub);
    ASSERT_EQ(sub.wait(20), 0) << describe(sub);
    const auto r = sub.result();
    EXPECT_EQ(r["received"], 150) << describe(sub);
    EXPECT_EQ(r["exact"], 150);
    EXPECT_EQ(r["dds_lost"], 0);
  }
  const long dropped_reliable = dropped_by_nft();
  EXPECT_GT(dropped_reliable, 0) << "the rule dropped nothing: the test proved nothing";
}

// The loss is injected at the receiving end (nft's input hook): a drop in the output hook
// makes the sender's sendmsg fail with EPERM, and Cyclone then sends the datagram again, so
// nothing was ever lost on the wire (the first version of this test dropped there and saw 149
// of 150 frames with no gap). Measured on 2026-12-22 with the input hook, 2-core machine under
// load: 42 datagrams dropped, 93 frames received, 55 counted lost (a datagram can carry parts of
// two frames, and the loaded receiver also loses datagrams in its socket buffer).
TEST(DdsMultiProcess, HalfAPercentPacketLossBestEffortCountsGaps) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  ASSERT_TRUE(drop_packets(5)) << "nft could not add the loss rule";
  const auto dir = dir_for("loss_be");
  const long dropped_reliable = dropped_by_nft();
  {
    PeerProcess sub(peer({"subscribe", "--topic", "/besteffort", "--qos", "sensor_data"}), dir, "sub_be");
    PeerProcess pub(peer({"publish", "--topic", "/besteffort", "--qos", "sensor_data", "--frames", "150", "--rate", "30",
                          "--subscribers", "1"}),
                    dir, "pub_be");
    ASSERT_EQ(pub.wait(60), 0) << describe(pub);
    ASSERT_EQ(sub.wait(20), 0) << describe(sub);
    const auto r = sub.result();
    const double received = r["received"].get<double>();
    const double lost = r["dds_lost"].get<double>();
    // Every frame is either received (and exact) or counted as a gap in the index; a
    // frame of ~26 UDP datagrams survives 0.5% loss with probability ~0.88.
    EXPECT_EQ(r["received"], r["exact"]);
    const long dropped_best_effort = dropped_by_nft() - dropped_reliable;
    std::cerr << "nft dropped " << dropped_best_effort << " packets during the best-effort run\n";
    // Where the rule dropped datagrams of this run, the frames they belonged to are gaps.
    if (dropped_best_effort > 0) EXPECT_GT(lost, 0) << describe(sub);
    // Gaps are counted between the first and the last frame received (not at the ends).
    EXPECT_EQ(received + lost, r["last_index"].get<double>() - r["first_index"].get<double>() + 1) << describe(sub);
    EXPECT_GT(received, 30) << describe(sub);
    std::cerr << "best effort under 0.5% loss: " << received << " received, " << lost << " lost\n";
  }
}
