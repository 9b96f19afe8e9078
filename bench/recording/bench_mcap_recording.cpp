// The cost of recording the demo with sink.mcap: runs configs/perspective_taking.yaml (without
// its variants) through `perspecta run`, with and without a sink.mcap node, `repeats` times
// each (alternating), and prints the median CPU and wall times and the overhead.
//   bench_mcap_recording [repeats = 3] [compression = zstd] [encoding = ros2] [threaded = 1] [cloud_stride = 1]
// (sink.mcap's params compression: zstd | lz4 | none, encoding: ros2 | json, threaded: 1 | 0,
// cloud_stride: every n-th point of /cloud)
#include <sys/resource.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// The demo graph and its sink.mcap node, as the sink's tests build them.
#include "../../tests/plugins/sinks/mcap/demo_configs.hpp"

namespace fs = std::filesystem;

namespace {

struct SinkParams {
  std::string compression = "zstd", encoding = "ros2";
  bool threaded = true;
  int cloud_stride = 1;
};

fs::path write_config(const fs::path& dir, bool with_sink, const SinkParams& p) {
  YAML::Node cfg = perspecta::testing::demo_graph(0);  // the demo's 30 frames
  if (with_sink) {
    perspecta::testing::add_mcap_sink(cfg, dir / "demo.mcap", p.encoding);
    cfg["nodes"]["mcap"]["params"]["compression"] = p.compression;
    cfg["nodes"]["mcap"]["params"]["threaded"] = p.threaded;
    cfg["nodes"]["mcap"]["params"]["cloud_stride"] = p.cloud_stride;
  }
  const fs::path out = dir / (with_sink ? "with_mcap.yaml" : "without.yaml");
  std::ofstream(out) << YAML::Dump(cfg) << "\n";
  return out;
}

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Wall seconds of one run; adds the run's CPU seconds (user + system) to `cpu`.
double run_seconds(const fs::path& config, const fs::path& out, std::vector<double>& cpu) {
  const double cpu_before = children_cpu_seconds();
  fs::remove_all(out);
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta run " + config.string() + " --out " +
                          out.string() + " --quiet > /dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", cmd.c_str());
    std::exit(2);
  }
  cpu.push_back(children_cpu_seconds() - cpu_before);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  SinkParams p;
  if (argc > 2) p.compression = argv[2];
  if (argc > 3) p.encoding = argv[3];
  if (argc > 4) p.threaded = std::string(argv[4]) != "0";
  if (argc > 5) p.cloud_stride = std::atoi(argv[5]);
  const fs::path dir = fs::temp_directory_path() / ("perspecta-bench-mcap-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path without = write_config(dir, false, p), with = write_config(dir, true, p);
  std::vector<double> a, b, cpu_a, cpu_b;
  for (int i = 0; i < repeats; ++i) {
    a.push_back(run_seconds(without, dir / "run-a", cpu_a));
    b.push_back(run_seconds(with, dir / "run-b", cpu_b));
  }
  const double ta = median(a), tb = median(b), ca = median(cpu_a), cb = median(cpu_b);
  const double mb = double(fs::file_size(dir / "demo.mcap")) / (1024.0 * 1024.0);
  std::printf("| | demo (median of %d) | with sink.mcap %s, %s%s%s | overhead |\n", repeats, p.encoding.c_str(),
              p.compression.c_str(), p.threaded ? ", threaded" : "",
              p.cloud_stride > 1 ? (", cloud_stride " + std::to_string(p.cloud_stride)).c_str() : "");
  std::printf("|---|---:|---:|---:|\n");
  std::printf("| CPU time, user + system (s) | %.2f | %.2f | %.1f %% |\n", ca, cb, 100.0 * (cb - ca) / ca);
  std::string ra, rb;
  for (double x : a) ra += (ra.empty() ? "" : ", ") + std::to_string(x).substr(0, 5);
  for (double x : b) rb += (rb.empty() ? "" : ", ") + std::to_string(x).substr(0, 5);
  std::printf("| wall time (s) | %.2f | %.2f | %.1f %% |\n\nwall times without: %s; with: %s; demo.mcap %.1f MB\n", ta, tb,
              100.0 * (tb - ta) / ta, ra.c_str(), rb.c_str(), mb);
  fs::remove_all(dir);
  return 0;
}
