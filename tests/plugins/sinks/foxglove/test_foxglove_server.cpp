// The Foxglove WebSocket server of sink.foxglove against a Beast client: the handshake with
// the subprotocol, serverInfo, advertise, subscribe / unsubscribe, the binary message-data
// frame, malformed client JSON, a port in use, and a client that never reads.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "perspecta/sinks/foxglove_server.hpp"
#include "ws_test_client.hpp"

using perspecta::sinks::FoxgloveServer;
using perspecta::testing::WsTestClient;
using nlohmann::json;

namespace {

FoxgloveServer::Options local(std::size_t queue = 8) {
  FoxgloveServer::Options o;
  o.address = "127.0.0.1";
  o.port = 0;
  o.queue_limit = queue;
  o.name = "test";
  return o;
}

std::shared_ptr<const std::string> text(std::string s) { return std::make_shared<const std::string>(std::move(s)); }

bool log_has(FoxgloveServer& server, const std::string& needle, std::vector<std::string>& seen) {
  for (auto& line : server.take_log()) seen.push_back(line);
  for (const auto& line : seen) {
    if (line.find(needle) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST(FoxgloveServer, HandshakeServerInfoAdvertiseSubscribeAndMessageData) {
  FoxgloveServer server(local());
  ASSERT_GT(server.port(), 0);
  const auto image = server.add_channel("/camera/rgb", "json", "foxglove.RawImage", "{\"type\":\"object\"}", "jsonschema");
  WsTestClient client(server.port());
  EXPECT_EQ(client.subprotocol(), "foxglove.websocket.v1");
  const json info = client.read_json();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "test");
  EXPECT_TRUE(info["capabilities"].is_array());
  const json advertise = client.read_json();
  ASSERT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 1u);
  const json& c = advertise["channels"][0];
  EXPECT_EQ(c["id"], image);
  EXPECT_EQ(c["topic"], "/camera/rgb");
  EXPECT_EQ(c["encoding"], "json");
  EXPECT_EQ(c["schemaName"], "foxglove.RawImage");
  EXPECT_EQ(c["schemaEncoding"], "jsonschema");
  EXPECT_EQ(c["schema"], "{\"type\":\"object\"}");

  EXPECT_FALSE(server.subscribed(image));
  client.send(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 7}, {"channelId", image}}}}});
  ASSERT_TRUE(server.wait_for_subscriptions({image}, std::chrono::seconds(10)));
  EXPECT_TRUE(server.subscribed(image));
  server.publish(image, 1234567890123ULL, text("{\"x\":1}"));
  const auto d = client.read_data();
  EXPECT_EQ(d.opcode, 0x01);
  EXPECT_EQ(d.subscription, 7u);
  EXPECT_EQ(d.log_time, 1234567890123ULL);
  EXPECT_EQ(d.payload, "{\"x\":1}");

  // A channel added later is advertised to the connected client.
  const auto scene = server.add_channel("/scene", "json", "foxglove.SceneUpdate", "{}", "jsonschema");
  const auto channels = client.read_advertised({"/scene"});
  EXPECT_EQ(channels.at("/scene"), scene);
  client.send(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 8}, {"channelId", scene}}}}});
  ASSERT_TRUE(server.wait_for_subscriptions({image, scene}, std::chrono::seconds(10)));
  client.send(json{{"op", "unsubscribe"}, {"subscriptionIds", {7}}});
  for (int i = 0; i < 200 && server.subscribed(image); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(server.subscribed(image));
  server.publish(image, 1, text("not sent"));
  server.publish(scene, 2, text("{\"entities\":[]}"));
  const auto s = client.read_data();
  EXPECT_EQ(s.subscription, 8u);
  EXPECT_EQ(s.payload, "{\"entities\":[]}");

  server.stop();
  const auto stats = server.clients();
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].sent, 2u);
  EXPECT_EQ(stats[0].dropped, 0u);
  EXPECT_FALSE(stats[0].connected);
}

TEST(FoxgloveServer, MalformedClientJsonIsLoggedAnsweredAndTheConnectionKept) {
  FoxgloveServer server(local());
  const auto channel = server.add_channel("/a", "json", "perspecta.Metrics", "{}", "jsonschema");
  WsTestClient client(server.port());
  client.read_advertised({"/a"});
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"this is not json", "malformed client message"},
      {"[1, 2]", "malformed client message"},
      {"{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": \"seven\", \"channelId\": 1}]}", "malformed client message"},
      {"{\"op\": \"subscribe\"}", "malformed client message"},
      {"{\"op\": \"subscribe\", \"subscriptions\": [{\"id\": 1, \"channelId\": 99}]}", "no channel 99"},
      {"{\"op\": \"unsubscribe\", \"subscriptionIds\": [5]}", "no subscription 5"},
      {"{\"op\": \"setParameters\", \"parameters\": []}", "op 'setParameters' is not supported"},
  };
  std::vector<std::string> seen;
  for (const auto& [message, expected] : bad) {
    SCOPED_TRACE(message);
    client.send(message);
    const json status = client.read_json();
    EXPECT_EQ(status["op"], "status");
    EXPECT_NE(status["message"].get<std::string>().find(expected), std::string::npos) << status.dump();
    EXPECT_GE(status["level"].get<int>(), 1);
    for (int i = 0; i < 200 && !log_has(server, expected, seen); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(log_has(server, expected, seen)) << expected;
  }
  // The connection is still good: a valid subscription receives data.
  client.send(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 3}, {"channelId", channel}}}}});
  ASSERT_TRUE(server.wait_for_subscriptions({channel}, std::chrono::seconds(10)));
  server.publish(channel, 5, text("{}"));
  EXPECT_EQ(client.read_data().subscription, 3u);
}

TEST(FoxgloveServer, APortInUseIsAnErrorNamingThePort) {
  FoxgloveServer first(local());
  FoxgloveServer::Options o = local();
  o.port = first.port();
  try {
    FoxgloveServer second(o);
    FAIL() << "a second server on port " << o.port << " started";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("127.0.0.1:" + std::to_string(o.port)), std::string::npos) << what;
    EXPECT_NE(what.find("in use"), std::string::npos) << what;
  }
  o.address = "not-an-address";
  EXPECT_THROW(FoxgloveServer{o}, std::runtime_error);
}

TEST(FoxgloveServer, AClientWithoutTheSubprotocolIsRefused) {
  FoxgloveServer server(local());
  EXPECT_THROW(WsTestClient(server.port(), false), boost::system::system_error);
  std::vector<std::string> seen;
  for (int i = 0; i < 200 && !log_has(server, "refused", seen); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(log_has(server, "refused", seen));
  EXPECT_TRUE(server.clients().empty());
}

// A client that never reads loses frames (oldest first) for itself alone: a client that keeps
// up receives every frame, publish() never blocks, and stop() does not wait for the stalled one.
TEST(FoxgloveServer, AClientThatNeverReadsLosesFramesAloneAndDoesNotHoldTheStop) {
  constexpr int kFrames = 60;
  FoxgloveServer server(local(4));
  const auto channel = server.add_channel("/camera/rgb", "json", "foxglove.RawImage", "{}", "jsonschema");
  WsTestClient fast(server.port());
  WsTestClient stalled(server.port(), true, 4096);
  for (auto* c : {&fast, &stalled}) {
    c->read_advertised({"/camera/rgb"});
    c->send(json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", channel}}}}});
  }
  auto both_subscribed = [&] {
    const auto clients = server.clients();
    return clients.size() == 2 && clients[0].subscriptions == 1 && clients[1].subscriptions == 1;
  };
  for (int i = 0; i < 2000 && !both_subscribed(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(both_subscribed());
  const std::string frame(1 << 20, 'x');  // 1 MiB a frame: more than the socket buffers hold
  for (int i = 0; i < kFrames; ++i) {
    server.publish(channel, std::uint64_t(i), text(std::to_string(i) + frame));
    const auto d = fast.read_data();  // the fast client reads each frame before the next one
    EXPECT_EQ(d.log_time, std::uint64_t(i));
  }
  const auto t0 = std::chrono::steady_clock::now();
  server.stop();
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(stop_s, 10.0) << "stop() waited for the stalled client";
  const auto stats = server.clients();
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].sent, std::uint64_t(kFrames));
  EXPECT_EQ(stats[0].dropped, 0u);
  EXPECT_GT(stats[1].dropped, 0u);
  EXPECT_LT(stats[1].sent, std::uint64_t(kFrames));
  EXPECT_LE(stats[1].sent + stats[1].dropped, std::uint64_t(kFrames));
  std::cout << "stalled client: " << stats[1].sent << " sent, " << stats[1].dropped << " dropped of " << kFrames
            << "; stop took " << stop_s << " s\n";
}
// stop() with a client that still reads: the client gets a close frame (1001 going away).
TEST(FoxgloveServer, StopSendsACloseFrameToAClientThatReads) {
  FoxgloveServer server(local());
  WsTestClient client(server.port());
  EXPECT_EQ(client.read_json()["op"], "serverInfo");
  std::thread reader([&] {
    try {
      for (;;) client.read();
    } catch (const boost::system::system_error& e) {
      EXPECT_EQ(e.code(), boost::beast::websocket::error::closed) << e.what();
    }
  });
  server.stop();
  reader.join();
  EXPECT_EQ(client.close_code(), 1001);
  ASSERT_EQ(server.clients().size(), 1u);
  EXPECT_FALSE(server.clients()[0].connected);
}
