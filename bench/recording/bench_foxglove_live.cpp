// What sink.foxglove costs the graph's thread per tick (issue 18, live view): the tick's
// messages (640x480 colour and depth, the frame's full cloud, calibration, TF, a scene with
// two heads, objects and lines of sight) encoded for the channels someone watches and queued
// for the server's I/O thread, as FoxgloveSink::process does. Clients: none (nothing is
// encoded), one that reads every frame, one that subscribed to everything and never reads
// (its frames are dropped; the graph's thread must not pay more than for the reading one).
//   build/bin/bench_foxglove_live
#include <benchmark/benchmark.h>

#include <thread>

#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"
#include "perspecta/sinks/foxglove_server.hpp"
#include "ws_test_client.hpp"

using namespace perspecta;
using perspecta::sinks::FoxgloveServer;

namespace {

sinks::FoxgloveTick demo_like_tick() {
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = 1.0;
  f->rgb = ColorImage(640, 480, 0);
  for (std::size_t i = 0; i < f->rgb.data.size(); ++i) f->rgb.data[i] = static_cast<std::uint8_t>(i * 7);
  f->depth = DepthImage(640, 480, 0.0f);
  for (std::size_t i = 0; i < f->depth.data.size(); ++i) f->depth.data[i] = 1.0f + float(i % 640) / 640.0f;
  f->intrinsics = {525, 525, 319.5, 239.5, 640, 480};
  f->T_R_K = camera_mount(0.575, deg2rad(26));
  auto heads = std::make_shared<HeadPoses>();
  for (int id : {0, 1}) {
    HeadPose h;
    h.id = id;
    h.centre_K = {2.0, id ? 0.4 : -0.4, 0.3};
    h.T_K_H = pose_from_ypr(h.centre_K, kPi, 0.1, 0);
    heads->heads.push_back(h);
  }
  auto objects = std::make_shared<Objects>();
  objects->objects = {{1, "cup", {1.0, 0.2, 0.8}, 0.04, 1.0}, {2, "book", {1.2, -0.3, 0.8}, 0.1, 1.0}};
  auto vis = std::make_shared<VisibilityMatrix>();
  vis->heads = 2;
  vis->objects = 2;
  vis->traces = {{true, {1.9, 0.4, 0.3}, {1, 0.2, 0.3}, {1, 0.2, 0.3}}, {false, {1.9, -0.4, 0.3}, {1.2, -0.3, 0.3}, {1.5, 0, 0.1}}};
  sinks::FoxgloveTick t;
  t.frame = f;
  t.cloud = std::make_shared<PointCloud>(cloud_from_frame(*f));
  t.heads = heads;
  t.objects = objects;
  t.visibility = vis;
  return t;
}

enum Client : int { kNone = 0, kReading = 1, kStalled = 2 };

void BM_FoxgloveLiveTick(benchmark::State& state) {
  const auto mode = static_cast<Client>(state.range(0));
  const sinks::FoxgloveTick tick = demo_like_tick();
  FoxgloveServer::Options o;
  o.address = "127.0.0.1";
  o.port = 0;
  o.queue_limit = 8;  // sink.foxglove's default
  FoxgloveServer server(o);
  std::vector<std::uint32_t> ids;
  for (const auto& m : sinks::foxglove_messages(tick, 1.0)) {
    ids.push_back(server.add_channel(m.topic, "json", m.schema, sinks::channel_schema(m.schema), "jsonschema"));
  }
  std::unique_ptr<perspecta::testing::WsTestClient> client;
  std::thread reader;
  if (mode != kNone) {
    client = std::make_unique<perspecta::testing::WsTestClient>(server.port(), true, mode == kStalled ? 4096 : 0);
    nlohmann::json subscriptions = nlohmann::json::array();
    for (const auto id : ids) subscriptions.push_back({{"id", id}, {"channelId", id}});
    client->send(nlohmann::json{{"op", "subscribe"}, {"subscriptions", subscriptions}});
    if (!server.wait_for_subscriptions(ids, std::chrono::seconds(20))) {
      state.SkipWithError("the client did not subscribe");
      return;
    }
    if (mode == kReading) {
      reader = std::thread([&] {
        try {
          for (;;) client->read();
        } catch (const std::exception&) {  // the server's close at the end
        }
      });
    }
  }
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    std::uint64_t ns = 1000000000ULL;
    const auto messages = sinks::foxglove_messages(tick, 1.0);
    for (std::size_t k = 0; k < messages.size(); ++k) {
      if (!server.subscribed(ids[k])) continue;
      auto text = std::make_shared<const std::string>(messages[k].text());
      bytes += text->size();
      server.publish(ids[k], ns, std::move(text));
    }
  }
  server.stop();
  if (reader.joinable()) reader.join();
  const auto clients = server.clients();
  const double ticks = double(state.iterations());
  state.counters["MB_per_tick"] = double(bytes) / ticks / 1e6;
  if (!clients.empty()) {
    state.counters["sent_per_tick"] = double(clients[0].sent) / ticks;
    state.counters["dropped_per_tick"] = double(clients[0].dropped) / ticks;
  }
}

}  // namespace

BENCHMARK(BM_FoxgloveLiveTick)->ArgName("client")->Arg(kNone)->Arg(kReading)->Arg(kStalled)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
