// One-way latency, throughput, loss and CPU of 640x480 RGB-D frames between two processes
// (dds.publish -> dds.subscribe, reliable keep-all), and Cyclone's ddsperf ping/pong with
// the same payload size and the same Cyclone configuration, in the same run (in its default
// listener mode and in waitset mode). Prints a table.
//
//   bench_dds_latency [--frames 300] [--rate 30] [--burst 150] [--ddsperf-seconds 10]
//                     [--cyclone-config FILE] [--heap-keep-mb N]
//
// --cyclone-config and --heap-keep-mb reproduce the settings before 2026-12-22's fixes:
// bench/transport/cyclone_adaptive_whc.xml (Cyclone's adaptive writer watermark) and
// --heap-keep-mb 0 (glibc's malloc defaults); docs/benchmarks/transport.md has the A/B.
//
// Runs in a network namespace of its own when it can (root): loopback, no multicast.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/publish_node.hpp"
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/testing/harness.hpp"
#include "loopback_params.hpp"
#include "private_network.hpp"
#include "test_messages.hpp"

using namespace perspecta;
using nlohmann::json;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::size_t(q * double(v.size() - 1) + 0.5)];
}

// p50 and min (ms) of each stage of the subscriber's side, measured from the send stamp.
json stages(const std::vector<std::vector<double>>& taken, const std::vector<double>& decoded,
            const std::vector<double>& output) {
  static const char* kParts[] = {"colour taken", "depth taken", "camera info taken", "TF taken", "frame info taken"};
  json out = json::array();
  auto add = [&](const std::string& name, const std::vector<double>& v) {
    if (v.empty()) return;
    out.push_back({{"stage", name}, {"p50_ms", quantile(v, 0.5) * 1e3}, {"min_ms", quantile(v, 0.0) * 1e3}});
  };
  for (std::size_t k = 0; k < taken.size(); ++k) add(kParts[k], taken[k]);
  add("frame decoded", decoded);
  add("node output (one-way latency)", output);
  return out;
}

std::string g_cyclone_config;   // --cyclone-config: a Cyclone XML file for both bridges (and ddsperf)
int g_heap_keep_mb = -1;        // --heap-keep-mb: the bridges' heap_keep_mb (-1: their default)

void network(perspecta::testing::Harness& h, const std::string& topic) {
  dds::testing::on_loopback(h, topic, "perspecta.RgbdFrame").param("qos", "lossless");
  if (!g_cyclone_config.empty()) h.param("cyclone_config", g_cyclone_config.c_str());
  if (g_heap_keep_mb >= 0) h.param("heap_keep_mb", g_heap_keep_mb);
}

constexpr std::size_t kFrameBytes = 640 * 480 * 3 + 640 * 480 * 4;   // bgr8 + 32FC1

// The subscriber process: one phase per topic, results as one JSON line on `fd`.
void subscriber(int fd, const std::vector<std::string>& topics) {
  json out = json::array();
  for (const auto& topic : topics) {
    perspecta::testing::Harness sub(std::make_unique<dds::DdsSubscribe>(), "sub");
    network(sub, topic);
    sub.param("wait_for_publisher_s", 60.0);
    sub.open();
    std::vector<double> latency, decoded;
    std::vector<std::vector<double>> taken(5);   // per part: taken from Cyclone, after the stamp
    double first = 0, last = 0, cpu0 = 0;
    std::int64_t lost = 0;
    while (sub.tick()) {
      MessagePtr m = sub.output_message("out");
      if (!m) continue;
      const double t = now_s();
      if (latency.empty()) {
        first = t;
        cpu0 = cpu_s();
      }
      last = t;
      const double stamp = static_cast<const RgbdFrame&>(*m).stamp;   // the publisher's send time
      latency.push_back(t - stamp);
      const dds::Arrival& a = static_cast<const dds::DdsSubscribe&>(sub.node()).reader()->last_arrival();
      for (std::size_t k = 0; k < taken.size() && k < a.taken_s.size(); ++k)
        if (a.taken_s[k] > 0) taken[k].push_back(a.taken_s[k] - stamp);
      decoded.push_back(a.decoded_s - stamp);
    }
    sub.finish();
    const double cpu = cpu_s() - cpu0;
    out.push_back({{"topic", topic}, {"frames", latency.size()}, {"lost", lost},
                   {"p50_ms", quantile(latency, 0.5) * 1e3}, {"p99_ms", quantile(latency, 0.99) * 1e3},
                   {"max_ms", quantile(latency, 1.0) * 1e3},
                   {"mb_s", latency.size() > 1 ? double(latency.size() - 1) * kFrameBytes / (last - first) / 1e6 : 0},
                   {"cpu_pct", last > first ? 100 * cpu / (last - first) : 0},
                   {"stages", stages(taken, decoded, latency)}});
  }
  const std::string s = out.dump() + "\n";
  if (::write(fd, s.data(), s.size()) < 0) std::perror("write");
}

json publish(const std::string& topic, std::int64_t frames, double rate) {
  perspecta::testing::Harness pub(std::make_unique<dds::DdsPublish>(), "pub");
  network(pub, topic);
  pub.param("wait_for_subscribers", 1).param("wait_for_subscribers_s", 60.0);
  pub.open();
  // Eight frames made once; only the stamp changes (after the previous write returned).
  std::vector<std::shared_ptr<RgbdFrame>> ring;
  for (int i = 0; i < 8; ++i) ring.push_back(dds::testing::test_frame(i));
  const double t0 = now_s(), cpu0 = cpu_s();
  std::vector<double> written;   // stamp -> tick() returned (encode + the five dds_writes)
  const auto& node = static_cast<const dds::DdsPublish&>(pub.node());
  // Paced here, not by the node's max_rate_hz: that sleeps inside tick(), after the stamp was
  // taken, and the sleep (up to a frame period) would count as latency (it did until
  // 2026-12-22: 38 ms at 30 Hz on an idle machine, a 33 ms period plus the transfer).
  double next = t0;
  for (std::int64_t i = 0; i < frames; ++i) {
    if (rate > 0) {
      while (now_s() < next) std::this_thread::sleep_for(std::chrono::duration<double>(next - now_s()));
      next += 1.0 / rate;
    }
    auto& f = ring[std::size_t(i % 8)];
    f->index = i;
    f->stamp = now_s();
    pub.push("in", f);
    pub.tick();
    written.push_back(now_s() - f->stamp);
  }
  const double wall = now_s() - t0, cpu = cpu_s() - cpu0;
  const dds::WriterFlow flow = node.writer()->flow();
  pub.finish();
  return {{"cpu_pct", 100 * cpu / wall}, {"seconds", wall},
          {"write_p50_ms", quantile(written, 0.5) * 1e3}, {"write_min_ms", quantile(written, 0.0) * 1e3},
          {"write_max_ms", quantile(written, 1.0) * 1e3}, {"throttled", flow.throttled},
          {"throttled_ms", flow.throttled_s * 1e3}, {"retransmitted_bytes", flow.retransmitted_bytes}};
}

// ddsperf's per-second lines: "... size S mean Xus min Xus 50% Xus 90% Xus 99% Xus max Xus cnt N".
// `mode`: ddsperf's triggering, "listener" (its default: ping and pong answer on Cyclone's receive
// thread, one thread wake per one-way trip) or "waitset" (an application thread waits on a
// waitset and is woken by the receive thread, as dds.subscribe's tick and a ROS 2 executor are:
// two wakes per one-way trip).
json ddsperf(const std::string& xml_file, std::size_t size, int seconds, const std::string& mode) {
  const std::string env = "CYCLONEDDS_URI=file://" + xml_file + " ";
  const std::string pong = env + "ddsperf -D " + std::to_string(seconds + 2) + " pong " + mode + " > /dev/null 2>&1 &";
  if (std::system(pong.c_str()) != 0) return {};
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string ping = env + "ddsperf -D " + std::to_string(seconds) + " ping 30Hz size " + std::to_string(size) + " " + mode + " 2>&1";
  FILE* p = popen(ping.c_str(), "r");
  if (!p) return {};
  std::vector<double> p50, p99, means;
  double maxv = 0;
  char line[1024];
  while (fgets(line, sizeof line, p)) {
    const std::string s = line;
    auto field = [&](const std::string& key) {
      const auto at = s.find(" " + key + " ");
      return at == std::string::npos ? -1.0 : std::atof(s.c_str() + at + key.size() + 2);
    };
    if (s.find(" mean ") == std::string::npos || s.find(" cnt ") == std::string::npos) continue;
    means.push_back(field("mean"));
    p50.push_back(field("50%"));
    p99.push_back(field("99%"));
    maxv = std::max(maxv, field("max"));
  }
  pclose(p);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  // The median over ddsperf's one-second windows (its own statistic per window).
  return {{"rtt_mean_ms", quantile(means, 0.5) / 1e3}, {"rtt_p50_ms", quantile(p50, 0.5) / 1e3},
          {"rtt_p99_ms", quantile(p99, 0.5) / 1e3},    {"rtt_max_ms", maxv / 1e3},
          {"windows", means.size()}};
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t frames = 300, burst = 150;
  double rate = 30;
  int ddsperf_seconds = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--frames") frames = std::atoll(argv[i + 1]);
    else if (k == "--rate") rate = std::atof(argv[i + 1]);
    else if (k == "--burst") burst = std::atoll(argv[i + 1]);
    else if (k == "--ddsperf-seconds") ddsperf_seconds = std::atoi(argv[i + 1]);
    else if (k == "--cyclone-config") g_cyclone_config = argv[i + 1];
    else if (k == "--heap-keep-mb") g_heap_keep_mb = std::atoi(argv[i + 1]);
    else {
      std::cerr << "bench_dds_latency: unknown option '" << k
                << "' (expected --frames, --rate, --burst, --ddsperf-seconds, --cyclone-config, --heap-keep-mb)\n";
      return 2;
    }
  }
  const std::string why = dds::testing::enter_private_network();
  std::cerr << (why.empty() ? "private network namespace (lo only)" : "shared network: " + why) << "\n";

  int fds[2];
  if (pipe(fds) != 0) return 1;
  const pid_t child = fork();
  if (child == 0) {
    ::close(fds[0]);
    try {
      subscriber(fds[1], {"/bench/paced", "/bench/burst"});
    } catch (const std::exception& e) {
      std::cerr << "bench_dds_latency: the subscriber failed: " << e.what() << "\n";
      ::_exit(1);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  json paced, flat;
  try {
    paced = publish("/bench/paced", frames, rate);
    // Both processes delete the paced phase's participants and create new ones: started at
    // once, the burst phase raced Cyclone's rediscovery of the re-created participants (its first
    // frames were never acknowledged and a dds_write blocked 10 s, in 2 to 4 runs of 6 on
    // 2026-12-22; 0 of 6 with this pause of two participant leases).
    std::this_thread::sleep_for(std::chrono::seconds(2));
    flat = publish("/bench/burst", burst, 0);
  } catch (const std::exception& e) {
    std::cerr << "bench_dds_latency: the publisher failed: " << e.what() << "\n";
    ::kill(child, SIGTERM);
    waitpid(child, nullptr, 0);
    return 1;
  }
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, std::size_t(n));
  int status = 0;
  waitpid(child, &status, 0);
  if (text.empty()) {
    std::cerr << "bench_dds_latency: the subscriber process returned no results (exit status " << status << ")\n";
    return 1;
  }
  const json sub = json::parse(text);

  // ddsperf with the configuration the bridges generate.
  dds::NetworkSettings n;
  n.interface = "lo";
  n.multicast = false;
  n.peers = {"127.0.0.1"};
  n.lease_s = 1.0;
  const std::string xml_file = g_cyclone_config.empty()
                                   ? "/tmp/perspecta-bench-dds-" + std::to_string(getpid()) + ".xml"
                                   : g_cyclone_config;
  if (g_cyclone_config.empty()) std::ofstream(xml_file) << n.cyclone_xml();
  const json perf = ddsperf_seconds > 0 ? ddsperf(xml_file, kFrameBytes, ddsperf_seconds, "listener") : json();
  const json perf_ws = ddsperf_seconds > 0 ? ddsperf(xml_file, kFrameBytes, ddsperf_seconds, "waitset") : json();
  if (g_cyclone_config.empty()) std::remove(xml_file.c_str());

  const json& a = sub[0];
  const json& b = sub[1];
  std::printf("640x480 RGB-D (bgr8 + 32FC1, %zu bytes a frame), reliable keep-all, two processes over lo\n\n", kFrameBytes);
  std::printf("| measurement | frames | lost | p50 ms | p99 ms | max ms | MB/s | CPU pub %% | CPU sub %% |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| perspecta one-way, %.0f Hz | %d | %lld | %.2f | %.2f | %.2f | %.1f | %.0f | %.0f |\n", rate,
              a["frames"].get<int>(), (long long)(frames - a["frames"].get<long long>()), a["p50_ms"].get<double>(),
              a["p99_ms"].get<double>(), a["max_ms"].get<double>(), a["mb_s"].get<double>(),
              paced["cpu_pct"].get<double>(), a["cpu_pct"].get<double>());
  std::printf("| perspecta one-way, as fast as possible | %d | %lld | %.2f | %.2f | %.2f | %.1f | %.0f | %.0f |\n",
              b["frames"].get<int>(), (long long)(burst - b["frames"].get<long long>()), b["p50_ms"].get<double>(),
              b["p99_ms"].get<double>(), b["max_ms"].get<double>(), b["mb_s"].get<double>(),
              flat["cpu_pct"].get<double>(), b["cpu_pct"].get<double>());
  if (!perf.is_null() && perf["windows"].get<int>() > 0) {
    std::printf("| ddsperf round trip / 2, 30 Hz, same size (median of %d 1-s windows) | | | %.2f | %.2f | %.2f | | | |\n",
                perf["windows"].get<int>(), perf["rtt_p50_ms"].get<double>() / 2, perf["rtt_p99_ms"].get<double>() / 2,
                perf["rtt_max_ms"].get<double>() / 2);
    std::printf("| ddsperf round trip, 30 Hz | | | %.2f | %.2f | %.2f | | | |\n", perf["rtt_p50_ms"].get<double>(),
                perf["rtt_p99_ms"].get<double>(), perf["rtt_max_ms"].get<double>());
  }
  if (!perf_ws.is_null() && perf_ws["windows"].get<int>() > 0)
    std::printf("| ddsperf round trip / 2, waitset mode, 30 Hz, same size (median of %d 1-s windows) | | | %.2f | %.2f | %.2f | | | |\n",
                perf_ws["windows"].get<int>(), perf_ws["rtt_p50_ms"].get<double>() / 2,
                perf_ws["rtt_p99_ms"].get<double>() / 2, perf_ws["rtt_max_ms"].get<double>() / 2);
  if (!perf.is_null() && perf["windows"].get<int>() > 0)
    std::printf("\nperspecta one-way p50 / (ddsperf round trip p50 / 2): %.2f\n",
                a["p50_ms"].get<double>() / (perf["rtt_p50_ms"].get<double>() / 2));
  if (!perf_ws.is_null() && perf_ws["windows"].get<int>() > 0)
    std::printf("perspecta one-way p50 / (ddsperf waitset mode round trip p50 / 2): %.2f\n",
                a["p50_ms"].get<double>() / (perf_ws["rtt_p50_ms"].get<double>() / 2));
  // Where the time of a frame goes, from the send stamp (the same steady clock in both processes).
  for (const auto& [name, pubside, subside] :
       {std::make_tuple(std::string("30 Hz"), paced, a), std::make_tuple(std::string("as fast as possible"), flat, b)}) {
    std::printf("\nWhere the time goes, %s (ms after the send stamp):\n\n| stage | p50 ms | min ms |\n|---|---|---|\n",
                name.c_str());
    std::printf("| publisher: the five dds_writes returned | %.2f | %.2f |\n", pubside["write_p50_ms"].get<double>(),
                pubside["write_min_ms"].get<double>());
    for (const auto& st : subside["stages"])
      std::printf("| subscriber: %s | %.2f | %.2f |\n", st["stage"].get<std::string>().c_str(),
                  st["p50_ms"].get<double>(), st["min_ms"].get<double>());
    std::printf("\nwrites that waited for acknowledgements: %llu (%.1f ms in all), bytes retransmitted: %llu\n",
                (unsigned long long)pubside["throttled"].get<std::uint64_t>(), pubside["throttled_ms"].get<double>(),
                (unsigned long long)pubside["retransmitted_bytes"].get<std::uint64_t>());
  }
  json summary{{"paced", a}, {"burst", b}, {"ddsperf", perf}, {"ddsperf_waitset", perf_ws}, {"pub_paced", paced}, {"pub_burst", flat}};
  std::printf("\n%s\n", summary.dump().c_str());
  return 0;
}
