// The sink.foxglove node on hand-made messages (test harness): the channels and schemas of
// sink.mcap, only subscribed channels sent, the stats output, and its errors (a port in use,
// a wait_for topic that is not a channel).
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "../sink_test_messages.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_json.hpp"
#include "perspecta/sinks/foxglove_sink.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"
#include "ws_test_client.hpp"

using namespace perspecta;
using nlohmann::json;

namespace {

void push_tick(perspecta::testing::Harness& h, int i) {
  const auto t = perspecta_test::sink_tick(i, false);
  h.push("frame", t.frame).push("cloud", t.cloud).push("heads", t.heads).push("metrics", t.metrics);
}

double stat(const Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m.values) {
    if (k == name) return v;
  }
  return -1;
}

}  // namespace

TEST(FoxgloveSink, ServesTheChannelsOfSinkMcapAndSendsOnlySubscribedOnes) {
  perspecta::testing::Harness h(std::make_unique<sinks::FoxgloveSink>(), "live");
  h.param("port", 0).param("address", "127.0.0.1").open();
  auto& sink = dynamic_cast<sinks::FoxgloveSink&>(h.node());
  ASSERT_GT(sink.bound_port(), 0);
  perspecta::testing::WsTestClient client(sink.bound_port());
  EXPECT_EQ(client.read_json()["op"], "serverInfo");
  push_tick(h, 0);
  h.tick();
  const auto stats0 = h.output<Metrics>("stats");
  EXPECT_EQ(stat(*stats0, "port"), sink.bound_port());
  EXPECT_EQ(stat(*stats0, "clients"), 1);
  const auto channels =
      client.read_advertised({"/camera/rgb", "/camera/depth", "/camera/calibration", "/tf", "/cloud", "/scene", "/metrics"});
  EXPECT_EQ(channels.size(), 7u);
  // The schemas are sink.mcap's.
  for (const auto& m : client.texts) {
    if (m["op"] != "advertise") continue;
    for (const auto& c : m["channels"]) {
      EXPECT_EQ(c["encoding"], "json");
      EXPECT_EQ(c["schemaEncoding"], "jsonschema");
      if (c["topic"] == "/camera/rgb") {
        EXPECT_EQ(c["schema"], sinks::foxglove_schema("foxglove.RawImage"));
      }
      if (c["topic"] == "/metrics") {
        EXPECT_EQ(c["schemaName"], "perspecta.Metrics");
      }
    }
  }
  client.send(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channels.at("/scene")}},
                                                           {{"id", 2}, {"channelId", channels.at("/metrics")}}}}});
  for (int i = 0; i < 400; ++i) {
    push_tick(h, 1);
    h.tick();
    if (stat(*h.output<Metrics>("stats"), "sent") >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::map<std::uint32_t, json> got;
  std::uint64_t log_time = 0;
  while (got.size() < 2) {
    const auto d = client.read_data();
    got[d.subscription] = json::parse(d.payload);
    log_time = d.log_time;
  }
  EXPECT_EQ(got[1]["entities"][0]["id"], "heads");
  EXPECT_EQ(got[2]["values"].size(), 1u);
  EXPECT_EQ(log_time, std::uint64_t((10.0 + 1.0 / 30.0) * 1e9 + 0.5));  // the frame's stamp in ns, as sink.mcap writes it
  // A channel that first appears later (a person's rendered view) is advertised then.
  auto views = std::make_shared<ImageSet>();
  views->names = {"person_3"};
  views->images = {ColorImage(4, 3, 50)};
  push_tick(h, 2);
  h.push("views", views);
  h.tick();
  EXPECT_GT(client.read_advertised({"/views/person_3"}).count("/views/person_3"), 0u);
  h.finish();
  const auto final_stats = h.output<Metrics>("stats");
  EXPECT_EQ(stat(*final_stats, "clients"), 0);
  EXPECT_GE(stat(*final_stats, "client1.sent"), 2);
  EXPECT_EQ(stat(*final_stats, "client1.dropped"), 0);
}

TEST(FoxgloveSink, APortInUseIsAnInvalidInputNamingThePort) {
  sinks::FoxgloveServer::Options o;
  o.address = "127.0.0.1";
  o.port = 0;
  sinks::FoxgloveServer taken(o);
  perspecta::testing::Harness h(std::make_unique<sinks::FoxgloveSink>(), "live");
  h.param("port", taken.port()).param("address", "127.0.0.1");
  perspecta::testing::expect_invalid([&] { h.open(); },
                                     {"live", "127.0.0.1:" + std::to_string(taken.port()), "in use", "0 for any"});
}

TEST(FoxgloveSink, AWaitForTopicThatIsNoChannelIsAnInvalidInputListingTheChannels) {
  perspecta::testing::Harness h(std::make_unique<sinks::FoxgloveSink>(), "live");
  h.param("port", 0).param("address", "127.0.0.1")
      .param("wait_for", ParamValue(std::vector<std::string>{"/camera/rgb", "/no/such/topic"}))
      .param("wait_timeout_s", 0.5)
      .open();
  push_tick(h, 0);
  perspecta::testing::expect_invalid([&] { h.tick(); }, {"live", "wait_for", "/no/such/topic", "/camera/rgb, "});
}

TEST(FoxgloveSink, WaitForGivesUpAfterItsTimeoutAndTheRunGoesOn) {
  perspecta::testing::Harness h(std::make_unique<sinks::FoxgloveSink>(), "live");
  h.param("port", 0).param("address", "127.0.0.1")
      .param("wait_for", ParamValue(std::vector<std::string>{"/camera/rgb"}))
      .param("wait_timeout_s", 0.2)
      .open();
  push_tick(h, 0);
  EXPECT_TRUE(h.tick());
  EXPECT_EQ(stat(*h.output<Metrics>("stats"), "clients"), 0);
  h.finish();
}
