#include "perspecta/core/distributed.hpp"

#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "perspecta/core/child_processes.hpp"

namespace perspecta::core {

namespace fs = std::filesystem;

void add_distributed_options(CLI::App& app, CLI::App* run, CLI::App* ab, std::string& config, DistributedOptions& d) {
  run->add_option("--process", d.process, "run only this part of a split graph (nodes' process:), with DDS bridges "
                                          "to the other parts");
  run->add_option("--domain", d.bridges.domain, "DDS domain of the bridges (default 0)")->check(CLI::Range(0, 232));
  run->add_option("--interface", d.bridges.interface, "network interface of the bridges, e.g. lo");
  run->add_option("--peer", d.bridges.peers, "unicast discovery address of another part's machine (repeatable)");
  run->add_flag("!--no-multicast", d.bridges.multicast, "discovery through --peer only");
  run->add_option("--bridge-wait", d.bridges.wait_s, "seconds to wait for the other parts (default 30)");
  ab->add_option("--jobs", d.jobs, "run the variants as this many separate processes at a time")->check(CLI::PositiveNumber);
  ab->add_flag("--list", d.list_variants, "print the variant names, one a line (for GNU parallel, Slurm)");
  ab->add_option("--merge", d.merge, "write the report over the runs in DIR/variants/* (made elsewhere)");
  d.launch = app.add_subcommand("launch", "start every part of a split graph (process:) and stop them together");
  d.launch->add_option("config", config, "graph config (YAML) with process: on its nodes")->required();
  d.launch->add_option("--out", d.launch_out, "run directory; each part writes <out>/<process>");
  d.launch->allow_extras();   // handed to every part's `perspecta run`
}

Graph build_process_graph(const GraphConfig& cfg, PluginRegistry& registry, const std::vector<ParamOverride>& overrides,
                          const DistributedOptions& d, ProcessPlan* plan) {
  Graph whole = build_graph(cfg, registry, overrides);
  GraphConfig part = split_for_process(cfg, whole, d.process, d.bridges, plan);
  std::set<std::string> here;
  for (const auto& n : part.nodes) here.insert(n.name);
  std::vector<ParamOverride> mine;
  for (const auto& o : overrides)
    if (here.count(o.node)) mine.push_back(o);
  return build_graph(part, registry, mine);
}

namespace {

std::vector<std::string> child_prefix(const std::vector<std::string>& plugin_paths) {
  std::vector<std::string> argv = {ChildProcesses::self_executable()};
  for (const auto& p : plugin_paths) {
    argv.push_back("--plugin-path");
    argv.push_back(p);
  }
  return argv;
}

std::string stamp() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char s[32];
  std::strftime(s, sizeof s, "%Y%m%d-%H%M%S", std::localtime(&now));
  return s;
}

}  // namespace

int run_launch(const std::string& config, const GraphConfig& cfg, const DistributedOptions& d,
               const std::vector<std::string>& plugin_paths) {
  const fs::path out = d.launch_out.empty() ? fs::path("runs") / (fs::path(config).stem().string() + "-" + stamp())
                                            : fs::path(d.launch_out);
  const std::vector<std::string> parts = process_names(cfg);
  std::vector<std::string> extras = d.launch->remaining();
  ChildProcesses children;
  for (const auto& part : parts) {
    std::vector<std::string> argv = child_prefix(plugin_paths);
    for (const char* a : {"run"}) argv.push_back(a);
    argv.push_back(config);
    argv.insert(argv.end(), {"--process", part, "--out", (out / part).string(), "--quiet"});
    argv.insert(argv.end(), extras.begin(), extras.end());
    children.start(argv);
    std::cerr << "[perspecta launch] started part '" << part << "' -> " << (out / part).string() << "\n";
  }
  int result = 0;
  while (children.running()) {
    const auto e = children.wait_any();
    const std::string& part = parts[e.id];
    if (e.code != 0 && result == 0) {
      result = e.code;
      std::cerr << "[perspecta launch] part '" << part << "' failed (exit code " << e.code
                << "); stopping the other parts\n";
      children.stop_all(3.0);
    } else if (e.code == 0) {
      std::cerr << "[perspecta launch] part '" << part << "' finished\n";
    }
  }
  if (result == 0) std::cout << "perspecta launch: " << parts.size() << " parts finished; run directory " << out.string() << "\n";
  return result;
}

AbResult run_ab_jobs(const std::string& config, const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o,
                     int jobs, const std::vector<std::string>& plugin_paths) {
  if (sweep_changes_source(cfg))
    throw InvalidInput("ab --jobs: " + config + " sweeps a parameter of source node '" + cfg.root["sweep"]["node"].Scalar() +
                       "' (one recording per value); run it without --jobs");
  const std::vector<std::string> variants = o.variants.empty() ? variant_names(cfg) : o.variants;
  validated_variants(cfg, registry, variants);
  fs::create_directories(o.out_dir);
  ChildProcesses children;
  std::vector<std::pair<std::string, std::string>> dirs;
  std::string failure;
  std::size_t next = 0;
  while ((next < variants.size() && failure.empty()) || children.running()) {
    if (next < variants.size() && failure.empty() && children.running() < std::size_t(jobs)) {
      const std::string& v = variants[next++];
      const fs::path dir = o.out_dir / "variants" / variant_folder(v);
      std::vector<std::string> argv = child_prefix(plugin_paths);
      argv.insert(argv.end(), {"run", config, "--variant", v, "--out", dir.string(), "--quiet", "--seed",
                               std::to_string(o.seed)});
      if (o.frames) argv.insert(argv.end(), {"--frames", std::to_string(*o.frames)});
      if (!o.parallel) argv.push_back("--serial");
      children.start(argv);
      dirs.emplace_back(v, dir.string());
      if (o.progress) std::cerr << "[perspecta ab] started variant " << v << "\n";
      continue;
    }
    const auto e = children.wait_any();
    if (e.code != 0 && failure.empty()) {
      failure = "variant '" + dirs[e.id].first + "' failed (exit code " + std::to_string(e.code) + "; see " +
                dirs[e.id].second + "/run.json)";
      children.stop_all(3.0);
    }
  }
  if (!failure.empty()) throw RuntimeFailure(failure);
  std::int64_t frames = 0;
  {
    std::ifstream in(fs::path(dirs.front().second) / "run.json");
    nlohmann::json run;
    if (in && (in >> run) && run.contains("ticks")) frames = run["ticks"].get<std::int64_t>();
  }
  return write_ab_report(cfg, o, dirs, frames);
}

AbResult merge_ab_runs(const GraphConfig& cfg, const AbOptions& o) {
  if (sweep_changes_source(cfg))
    throw InvalidInput("ab --merge: " + cfg.file.string() + " sweeps a parameter of source node '" +
                       cfg.root["sweep"]["node"].Scalar() + "' (one recording per value); run it without --jobs or --merge");
  const fs::path variants_dir = o.out_dir / "variants";
  std::error_code ec;
  if (!fs::is_directory(variants_dir, ec))
    throw InvalidInput("ab --merge: " + variants_dir.string() + " is not a folder of variant runs");
  std::vector<std::pair<std::string, std::string>> dirs;
  std::int64_t frames = 0;
  const std::vector<std::string> wanted = o.variants.empty() ? variant_names(cfg) : o.variants;
  for (const auto& v : wanted) {
    const fs::path dir = variants_dir / variant_folder(v);
    std::ifstream in(dir / "run.json");
    nlohmann::json run;
    if (!in || !(in >> run))
      throw InvalidInput("ab --merge: variant '" + v + "' has no run in " + dir.string() +
                         " (expected <dir>/variants/" + variant_folder(v) + "/run.json)");
    if (run.value("status", "") != "ok")
      throw InvalidInput("ab --merge: the run of variant '" + v + "' in " + dir.string() + " did not finish (status " +
                         run.value("status", "?") + ")");
    frames = run.value("ticks", std::int64_t(0));
    dirs.emplace_back(v, dir.string());
  }
  return write_ab_report(cfg, o, dirs, frames);
}

}  // namespace perspecta::core
