// What sink.foxglove costs the graph's thread per tick (issue 18, live view): the tick's
// messages (640x480 colour and depth, the frame's full cloud, calibration, TF, a scene with
// two heads, objects and lines of sight) encoded for the channels someone watches and queued
// for the server's I/O thread, as FoxgloveSink::process does. Clients: none (nothing is
// encoded), one that reads every frame, one that subscribed to everything and never reads
// (its frames are dropped; the graph's thread must not pay more than for the reading one).
//   build/bin/bench_foxglove_live
#include <benchmark/benchmark.h>

#include <thread>

#include "demo_like_tick.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"
#include "perspecta/sinks/foxglove_server.hpp"
#include "ws_test_client.hpp"

using namespace perspecta;
using perspecta::sinks::FoxgloveServer;

namespace {

enum Client : int { kNone = 0, kReading = 1, kStalled = 2 };

void BM_FoxgloveLiveTick(benchmark::State& state) {
  const auto mode = static_cast<Client>(state.range(0));
  const sinks::FoxgloveTick tick = perspecta::bench::demo_like_tick();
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
