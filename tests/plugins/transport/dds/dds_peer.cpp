// A publisher or subscriber of test frames for the multi-process DDS tests: drives
// dds.publish / dds.subscribe (the plugin's nodes) and prints one JSON line of results.
//
//   dds_peer publish   --topic /cam --frames 300 --rate 30 [--qos default] [--reliability best_effort]
//   dds_peer subscribe --topic /cam [--frames N] [--qos default] [--liveliness 1]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "perspecta/dds/publish_node.hpp"
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/testing/harness.hpp"
#include "loopback_params.hpp"
#include "test_messages.hpp"

using namespace perspecta;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  std::string mode, topic = "/cam", qos = "default", reliability;
  std::int64_t frames = 300;
  double rate = 30, liveliness = 1.0, wait = 10;
  int subscribers = 0;
};

Args parse(int argc, char** argv) {
  Args a;
  if (argc < 2) throw std::runtime_error("usage: dds_peer publish|subscribe [--topic T] [--frames N] ...");
  a.mode = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--topic") a.topic = v;
    else if (k == "--frames") a.frames = std::stoll(v);
    else if (k == "--rate") a.rate = std::stod(v);
    else if (k == "--qos") a.qos = v;
    else if (k == "--reliability") a.reliability = v;
    else if (k == "--liveliness") a.liveliness = std::stod(v);
    else if (k == "--wait") a.wait = std::stod(v);
    else if (k == "--subscribers") a.subscribers = std::stoi(v);
    else throw std::runtime_error("dds_peer: unknown option " + k);
  }
  return a;
}

void network(testing::Harness& h, const Args& a) {
  dds::testing::on_loopback(h, a.topic, "perspecta.RgbdFrame");
  h.param("qos", a.qos.c_str()).param("reliability", a.reliability.c_str()).param("liveliness_s", a.liveliness);
}

int publish(const Args& a) {
  testing::Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  network(pub, a);
  pub.param("max_rate_hz", a.rate).param("wait_for_subscribers", a.subscribers).param("wait_for_subscribers_s", a.wait);
  pub.open();
  std::cout << nlohmann::json{{"event", "ready"}}.dump() << std::endl;
  double max_gap = 0;
  auto last = Clock::now();
  const auto t0 = last;
  for (std::int64_t i = 0; i < a.frames; ++i) {
    pub.push("in", dds::testing::test_frame(i));
    pub.tick();
    const auto now = Clock::now();
    if (i > 0) max_gap = std::max(max_gap, std::chrono::duration<double>(now - last).count());
    last = now;
  }
  const double duration = std::chrono::duration<double>(Clock::now() - t0).count();
  pub.finish();
  std::cout << nlohmann::json{{"event", "done"}, {"written", a.frames}, {"max_gap_ms", max_gap * 1e3},
                              {"duration_s", duration}}
                   .dump()
            << std::endl;
  return 0;
}

int subscribe(const Args& a) {
  const auto started = Clock::now();
  testing::Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
  network(sub, a);
  sub.param("wait_for_publisher_s", a.wait).param("report_loss", true);
  if (a.frames > 0) sub.param("frames", ParamValue(a.frames));
  sub.open();
  // first_ms counts from the reader's creation (discovery and the first frame), not from
  // the process start (loading libraries on a loaded machine is not the bridge's doing).
  const auto t0 = Clock::now();
  const double startup_ms = std::chrono::duration<double>(t0 - started).count() * 1e3;
  double first_ms = -1;
  std::int64_t exact = 0, received = 0, first_index = -1, last_index = -1;
  while (sub.tick()) {
    MessagePtr m = sub.output_message("out");
    if (!m) continue;
    const auto& f = static_cast<const RgbdFrame&>(*m);
    if (first_ms < 0) {
      first_ms = std::chrono::duration<double>(Clock::now() - t0).count() * 1e3;
      first_index = f.index;
    }
    ++received;
    last_index = f.index;
    if (f.content_hash() == dds::testing::test_frame(f.index)->content_hash()) ++exact;
  }
  std::string log;
  sub.finish();
  const auto loss = sub.output<Metrics>("loss");
  nlohmann::json out{{"event", "done"}, {"received", received}, {"exact", exact}, {"first_ms", first_ms}, {"startup_ms", startup_ms},
                     {"first_index", first_index}, {"last_index", last_index},
                     {"seconds", std::chrono::duration<double>(Clock::now() - t0).count()}};
  if (loss)
    for (const auto& [k, v] : loss->values) out[k] = v;
  std::cout << out.dump() << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    if (a.mode == "publish") return publish(a);
    if (a.mode == "subscribe") return subscribe(a);
    std::cerr << "dds_peer: mode must be publish or subscribe\n";
    return 2;
  } catch (const InvalidInput& e) {
    std::cout << nlohmann::json{{"event", "error"}, {"kind", "invalid_input"}, {"message", e.what()}}.dump() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cout << nlohmann::json{{"event", "error"}, {"kind", "failure"}, {"message", e.what()}}.dump() << std::endl;
    return 1;
  }
}
