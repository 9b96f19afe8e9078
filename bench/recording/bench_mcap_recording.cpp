// The cost of recording the demo with sink.mcap: runs configs/perspective_taking.yaml (without
// its variants) through `perspecta run`, with and without a sink.mcap node, `repeats` times
// each (alternating), and prints the median wall times and the overhead.
//   bench_mcap_recording [repeats = 3] [compression = zstd]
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

namespace fs = std::filesystem;

namespace {

fs::path write_config(const fs::path& dir, bool with_sink, const std::string& compression) {
  const fs::path configs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
  YAML::Node cfg = YAML::LoadFile((configs / "perspective_taking.yaml").string());
  cfg.remove("variants");
  cfg["nodes"]["camera"]["params"]["scene"] = (configs / "scenes" / "two_people_table.yaml").string();
  if (with_sink) {
    YAML::Node sink;
    sink["plugin"] = "sink.mcap";
    for (const auto& [port, from] : std::vector<std::pair<const char*, const char*>>{
             {"frame", "camera.frame"}, {"cloud", "camera.cloud"}, {"heads", "heads.heads"}, {"objects", "objects.objects"},
             {"visibility", "visibility.visibility"}, {"views", "views.views"}, {"perception", "perception.perception"},
             {"metrics", "eval_visibility.metrics"}, {"metrics2", "eval_sides.metrics"}}) {
      sink["inputs"][port] = from;
    }
    sink["params"]["path"] = (dir / "demo.mcap").string();
    sink["params"]["compression"] = compression;
    cfg["nodes"]["mcap"] = sink;
  }
  const fs::path out = dir / (with_sink ? "with_mcap.yaml" : "without.yaml");
  std::ofstream(out) << YAML::Dump(cfg) << "\n";
  return out;
}

double run_seconds(const fs::path& config, const fs::path& out) {
  fs::remove_all(out);
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta run " + config.string() + " --out " +
                          out.string() + " --quiet > /dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "failed: %s\n", cmd.c_str());
    std::exit(2);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const std::string compression = argc > 2 ? argv[2] : "zstd";
  const fs::path dir = fs::temp_directory_path() / ("perspecta-bench-mcap-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path without = write_config(dir, false, compression), with = write_config(dir, true, compression);
  std::vector<double> a, b;
  for (int i = 0; i < repeats; ++i) {
    a.push_back(run_seconds(without, dir / "run-a"));
    b.push_back(run_seconds(with, dir / "run-b"));
  }
  const double ta = median(a), tb = median(b);
  const double mb = double(fs::file_size(dir / "demo.mcap")) / (1024.0 * 1024.0);
  std::printf("| demo run (s, median of %d) | with sink.mcap %s (s) | overhead | demo.mcap (MB) | runs without (s) | runs with (s) |\n",
              repeats, compression.c_str());
  std::printf("|---:|---:|---:|---:|---|---|\n");
  std::string ra, rb;
  for (double x : a) ra += (ra.empty() ? "" : ", ") + std::to_string(x).substr(0, 5);
  for (double x : b) rb += (rb.empty() ? "" : ", ") + std::to_string(x).substr(0, 5);
  std::printf("| %.2f | %.2f | %.1f %% | %.1f | %s | %s |\n", ta, tb, 100.0 * (tb - ta) / ta, mb, ra.c_str(), rb.c_str());
  fs::remove_all(dir);
  return 0;
}
