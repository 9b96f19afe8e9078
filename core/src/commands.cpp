#include "perspecta/core/commands.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <yaml-cpp/exceptions.h>

#include "perspecta/ab/report_writer.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/core/ab_runner.hpp"
#include "perspecta/core/config_check.hpp"
#include "perspecta/core/describe.hpp"
#include "perspecta/core/distributed.hpp"
#include "perspecta/core/executor.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/version.hpp"
#include "cli/bag_command.hpp"

namespace perspecta::core {

namespace fs = std::filesystem;

namespace {

constexpr int kOk = 0, kFailed = 1, kInvalid = 2;

void load_registry(PluginRegistry& reg, const std::vector<std::string>& extra, const GraphConfig* cfg) {
  for (const auto& p : extra) reg.add_path(p);
  if (cfg)
    load_plugins_for(*cfg, reg);
  else
    for (const auto& p : PluginRegistry::default_search_path()) reg.add_path(p);
}

std::vector<ParamOverride> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<ParamOverride> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    const auto dot = s.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw ConfigErrors({Diagnostic{"--set", 0, 0, s, "expected node.param=value"}});
    out.push_back({s.substr(0, dot), s.substr(dot + 1, eq - dot - 1), s.substr(eq + 1)});
  }
  return out;
}

fs::path default_run_dir(const fs::path& config) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return fs::path("runs") / (config.stem().string() + "-" + stamp);
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"perspecta: run graphs of perception plugins (perspective taking, head pose, tracking, learning)"};
  app.set_version_flag("--version", std::string("perspecta ") + PERSPECTA_SDK_VERSION + " (SDK ABI " +
                                        std::to_string(PERSPECTA_SDK_ABI_VERSION) + ")");
  app.require_subcommand(1);
  std::vector<std::string> plugin_paths;
  app.add_option("--plugin-path", plugin_paths, "extra folder or library to load plugins from (repeatable)");

  auto* plugins = app.add_subcommand("plugins", "list the plugins found (kind, role, version, library)");
  bool show_refused = false;
  plugins->add_flag("--refused", show_refused, "also list libraries that were refused, with the reason");

  auto* describe = app.add_subcommand("describe", "show a plugin's ports and parameters");
  std::string describe_kind;
  bool markdown = false;
  describe->add_option("kind", describe_kind, "plugin kind, e.g. spatial.left_right");
  describe->add_flag("--markdown", markdown, "every plugin as Markdown (docs/plugins.md)");

  auto* validate = app.add_subcommand("validate", "check a graph config without running it");
  std::string config;
  validate->add_option("config", config, "graph config (YAML)")->required();
  std::string variant;
  validate->add_option("--variant", variant, "validate this variant's graph");
  std::vector<std::string> sets;
  validate->add_option("--set", sets, "override a parameter: node.param=value (repeatable)");

  auto* graph = app.add_subcommand("graph", "print a graph config as Graphviz dot");
  graph->add_option("config", config, "graph config (YAML)")->required();
  graph->add_option("--variant", variant, "draw this variant's graph");

  auto* run = app.add_subcommand("run", "run a graph config");
  run->add_option("config", config, "graph config (YAML)")->required();
  std::string out_dir;
  std::int64_t frames = -1;
  std::uint64_t seed = 0;
  bool seed_given = false, serial = false, quiet = false;
  int threads = 0;
  run->add_option("--set", sets, "override a parameter: node.param=value (repeatable)");
  run->add_option("--out", out_dir, "run directory (default runs/<config>-<time>)");
  run->add_option("--frames", frames, "stop after this many ticks")->check(CLI::NonNegativeNumber);
  auto* seed_opt = run->add_option("--seed", seed, "random seed (default: the config's, else 0)");
  run->add_option("--variant", variant, "run this variant of the config");
  run->add_flag("--serial", serial, "run nodes one after another (default: independent nodes in parallel)");
  run->add_option("--threads", threads, "threads for the parallel executor (0 = all cores)");
  run->add_flag("--quiet", quiet, "no progress line");

  auto* ab = app.add_subcommand("ab", "run variants of a config on identical recorded input and compare them");
  ab->add_option("config", config, "graph config with variants: or sweep:")->required();
  std::vector<std::string> ab_variants;
  std::string baseline;
  ab->add_option("--variants", ab_variants,
                 "variants to run (comma-separated; default all); with a sweep over a source also the sweep values "
                 "to run (param=value; default all)")
      ->delimiter(',');
  ab->add_option("--baseline", baseline, "variant the others are compared with (default the first)");
  ab->add_option("--out", out_dir, "output folder (default runs/<config>-ab-<time>)");
  ab->add_option("--frames", frames, "record at most this many ticks")->check(CLI::NonNegativeNumber);
  auto* ab_seed_opt = ab->add_option("--seed", seed, "random seed (default: the config's, else 0)");
  ab->add_flag("--serial", serial, "run nodes one after another");
  ab->add_flag("--quiet", quiet, "no progress lines");

  auto* compare = app.add_subcommand("compare", "compare two existing run directories (paired by frame)");
  std::string run_a, run_b;
  compare->add_option("run_a", run_a, "baseline run directory")->required()->check(CLI::ExistingDirectory);
  compare->add_option("run_b", run_b, "other run directory")->required()->check(CLI::ExistingDirectory);
  compare->add_option("--out", out_dir, "report folder (default <run_b>/compare)");
  DistributedOptions dist;   // run --process, launch, ab --jobs (core/src/distributed.cpp)
  add_distributed_options(app, run, ab, config, dist);

  BagCommand bag_command;
  add_bag_command(app, bag_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kInvalid;
  }
  seed_given = seed_opt->count() > 0 || ab_seed_opt->count() > 0;
  if (bag_command.info->parsed()) return run_bag_command(bag_command);

  try {
    if (plugins->parsed()) {
      PluginRegistry reg;
      load_registry(reg, plugin_paths, nullptr);
      std::size_t w = 4;
      for (const auto& p : reg.plugins()) w = std::max(w, p.kind.size());
      std::cout << std::left;
      for (const auto& p : reg.plugins()) {
        std::cout << p.kind << std::string(w + 2 - p.kind.size(), ' ') << p.role
                  << std::string(p.role.size() < 10 ? 10 - p.role.size() : 1, ' ') << p.version << "  "
                  << p.library.string() << "\n";
      }
      if (show_refused)
        for (const auto& r : reg.refused()) std::cout << "refused: " << r.library.string() << ": " << r.reason << "\n";
      else if (!reg.refused().empty())
        std::cerr << reg.refused().size() << " libraries refused (see perspecta plugins --refused)\n";
      return kOk;
    }
    if (describe->parsed()) {
      PluginRegistry reg;
      load_registry(reg, plugin_paths, nullptr);
      if (markdown) {
        std::cout << describe_markdown(reg);
        return kOk;
      }
      if (describe_kind.empty()) {
        std::cerr << "perspecta describe: name a plugin kind (see perspecta plugins) or use --markdown\n";
        return kInvalid;
      }
      if (!reg.has(describe_kind)) {
        std::string hint = closest_name(describe_kind, reg.kinds());
        std::cerr << "perspecta describe: unknown plugin '" << describe_kind << "'"
                  << (hint.empty() ? "" : " (did you mean '" + hint + "'?)") << "\n";
        return kInvalid;
      }
      std::cout << describe_text(reg, describe_kind);
      return kOk;
    }

    if (compare->parsed()) {
      ab::RunMetrics m = ab::load_compare(run_a, run_b);
      ab::ReportOptions ro;
      ro.out_dir = out_dir.empty() ? (fs::path(run_b) / "compare").string() : out_dir;
      ro.title = "Comparison: " + run_a + " vs " + run_b;
      ab::ReportFiles files = ab::write_report(m, ro);
      std::cout << "perspecta compare: report " << files.markdown << "\n";
      return kOk;
    }

    GraphConfig cfg = load_graph_file(config);
    PluginRegistry reg;
    load_registry(reg, plugin_paths, &cfg);
    if (!variant.empty()) cfg = apply_variant(cfg, variant);
    const std::vector<ParamOverride> overrides = parse_overrides(sets);

    if (dist.launch->parsed()) return run_launch(config, cfg, dist, plugin_paths);
    if (validate->parsed()) {
      // With --variant, `cfg` is that variant's graph and has no variants of its own.
      const CheckedConfig checked = check_config(cfg, reg, CheckOptions{overrides, {}, false});
      std::cout << config << ": valid (" << checked.base.nodes.size() << " nodes";
      if (sweep_changes_source(cfg)) {
        // A source sweep is an outer loop (ab_runner.hpp): every variant runs on every value's
        // recording, so the runs are the product, not the sum of the names `ab --list` prints.
        const std::size_t values = sweep_names(cfg).size(), variants = checked.names.size() - values;
        std::cout << ", " << variants << " variants x " << values << " values of a source sweep: " << variants * values
                  << " runs";
      } else if (!checked.names.empty()) {
        std::cout << ", " << checked.names.size() << " variants";
      }
      std::cout << ")\n";
      return kOk;
    }
    if (graph->parsed()) {
      Graph g = build_graph(cfg, reg, overrides);
      std::cout << graph_dot(cfg, g);
      return kOk;
    }
    if (ab->parsed()) {
      AbOptions o;
      o.out_dir = out_dir.empty() ? fs::path("runs") / (fs::path(config).stem().string() + "-ab-" +
                                                         default_run_dir(config).filename().string().substr(
                                                             fs::path(config).stem().string().size() + 1))
                                  : fs::path(out_dir);
      o.variants = ab_variants;
      o.baseline = baseline;
      if (frames >= 0) o.frames = frames;
      else if (cfg.frames) o.frames = cfg.frames;
      o.seed = seed_given ? seed : cfg.seed.value_or(0);
      o.parallel = !serial;
      o.progress = !quiet && isatty(STDERR_FILENO);
      for (int i = 0; i < argc; ++i) o.argv.push_back(argv[i]);
      if (dist.list_variants) {
        for (const auto& v : variant_names(cfg)) std::cout << v << "\n";
        return kOk;
      }
      if (!dist.merge.empty()) o.out_dir = dist.merge;
      AbResult res = !dist.merge.empty() ? merge_ab_runs(cfg, o)
                     : dist.jobs > 1     ? run_ab_jobs(config, cfg, reg, o, dist.jobs, plugin_paths)
                                         : run_ab(cfg, reg, o);
      std::cout << "perspecta ab: " << res.variants.size() << " variants";
      if (!res.sweep.empty()) std::cout << " x " << res.sweep.size() << " values of a source sweep";
      std::cout << " on " << res.frames << " recorded frames ("
                << (res.inputs_identical ? "identical input in every variant" : "INPUT DIFFERED between variants")
                << "); report " << res.report_markdown.string() << "\n";
      return kOk;
    }
    if (run->parsed()) {
      // The whole config must be valid, variants included, before anything runs.
      CheckedConfig checked = check_config(cfg, reg, CheckOptions{overrides, {}, false});
      ProcessPlan plan;
      Graph split;
      if (!dist.process.empty()) split = build_process_graph(cfg, reg, overrides, dist, &plan);
      Graph& g = dist.process.empty() ? checked.base : split;
      RunOptions opt;
      opt.out_dir = out_dir.empty() ? default_run_dir(config) / dist.process : fs::path(out_dir);
      if (frames >= 0) opt.frames = frames;
      else if (g.frames) opt.frames = g.frames;
      opt.seed = seed_given ? seed : g.seed.value_or(0);
      opt.parallel = !serial;
      opt.threads = threads;
      opt.progress = !quiet && isatty(STDERR_FILENO);
      opt.variant = variant;
      for (int i = 0; i < argc; ++i) opt.argv.push_back(argv[i]);
      Executor ex(g, opt);
      RunResult r = ex.run();
      if (!dist.process.empty()) record_peers(r.out_dir / "run.json", plan, dist.bridges);
      if (!r.ok) {
        std::cerr << "perspecta run: " << (r.failed_node.empty() ? "" : "node '" + r.failed_node + "' failed: ")
                  << r.error << "\n  (what completed is in " << (r.out_dir / "run.json").string() << ")\n";
        return r.invalid_input ? kInvalid : kFailed;
      }
      std::cout << "perspecta run: " << r.ticks << " ticks, run directory " << r.out_dir.string() << "\n";
      return kOk;
    }
  } catch (const ConfigErrors& e) {
    for (const auto& d : e.diagnostics) std::cerr << d.str() << "\n";
    std::cerr << e.diagnostics.size() << (e.diagnostics.size() == 1 ? " error" : " errors") << "; nothing was run\n";
    return kInvalid;
  } catch (const InvalidInput& e) {
    std::cerr << "perspecta: " << e.what() << "\n";
    return kInvalid;
  } catch (const YAML::Exception& e) {
    // A shape of YAML the loader did not expect: still the config's problem, located.
    std::cerr << config << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
              << ": this part of the config has an unexpected form; nothing was run\n";
    return kInvalid;
  } catch (const std::exception& e) {
    std::cerr << "perspecta: " << e.what() << "\n";
    return kFailed;
  }
  return kOk;
}

}  // namespace perspecta::core
