#include "perspecta/core/ab_runner.hpp"
#include "perspecta/core/config_check.hpp"

#include <algorithm>
#include <iostream>
#include <tuple>

#include "perspecta/ab/report_writer.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/ab/sweep_report.hpp"

namespace perspecta::core {

namespace fs = std::filesystem;


namespace {

// Every variant validated with the base graph (all failures reported together), none
// changing a source: sources are recorded once and replayed into every variant.
CheckedConfig check_variants(const GraphConfig& cfg, PluginRegistry& registry, const std::vector<std::string>& variants) {
  if (variants.empty())
    throw ConfigErrors({Diagnostic{cfg.file.string(), 0, 0, "variants",
                                   "the config defines no variants to compare (add 'variants:' or 'sweep:')"}});
  return check_config(cfg, registry, CheckOptions{{}, variants, true});
}

}  // namespace

std::string variant_folder(const std::string& variant) {
  std::string s;
  for (char c : variant) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '=' || c == '.') ? c : '_';
  return s;
}

std::vector<GraphConfig> validated_variants(const GraphConfig& cfg, PluginRegistry& registry,
                                            const std::vector<std::string>& variants) {
  return check_variants(cfg, registry, variants).configs;
}

AbResult write_ab_report(const GraphConfig& cfg, const AbOptions& o,
                         const std::vector<std::pair<std::string, std::string>>& dirs, std::int64_t frames) {
  ab::RunMetrics metrics = ab::load_run_directories(dirs);
  ab::ReportOptions ro;
  ro.out_dir = (o.out_dir / "report").string();
  ro.title = "A/B comparison: " + (cfg.file.empty() ? std::string("config") : cfg.file.filename().string());
  ro.compare.baseline = o.baseline;
  ab::ReportFiles files = ab::write_report(metrics, ro);
  AbResult res;
  res.report_markdown = files.markdown;
  for (const auto& d : dirs) res.variants.push_back(d.first);
  res.frames = frames;
  res.inputs_identical = ab::check_input_hashes(metrics).identical;
  return res;
}

namespace {

AbResult run_recorded_ab(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o);

// A sweep over a source's parameter: each value is its own recording, into which the
// variants are replayed; units pair across the variants of one value, as without a sweep.
AbResult run_source_sweep(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o) {
  const YAML::Node sweep = cfg.root["sweep"];
  const std::string node = sweep["node"].Scalar(), param = sweep["param"].Scalar();
  const auto v = cfg.root["variants"];
  if (!v || !v.IsMap() || v.size() == 0)
    throw ConfigErrors({Diagnostic{cfg.file.string(), sweep["node"].Mark().line + 1, sweep["node"].Mark().column + 1,
                                   "sweep.node",
                                   "the sweep changes source node '" + node +
                                       "', so each value is its own recording: add 'variants:' to compare on each "
                                       "value's recording (a source sweep alone has nothing to pair)"}});
  // --variants names sweep values (the values to run) and variants (the variants to run in
  // each); either kind left out means all of that kind.
  const std::vector<std::string> all_values = sweep_names(cfg);
  std::vector<std::string> names, chosen_variants;
  for (const std::string& v : o.variants)
    (std::find(all_values.begin(), all_values.end(), v) != all_values.end() ? names : chosen_variants).push_back(v);
  if (names.empty()) names = all_values;
  // Each value gets a folder; two values whose folder names coincide would overwrite each other.
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (variant_folder(names[i]) == variant_folder(names[j]))
        throw ConfigErrors({Diagnostic{cfg.file.string(), sweep["values"].Mark().line + 1,
                                       sweep["values"].Mark().column + 1, "sweep.values",
                                       "values '" + names[j] + "' and '" + names[i] + "' would share the run folder sweep/" +
                                           variant_folder(names[i]) + " (characters other than letters, digits and "
                                           "'-_=.' become '_'); make them differ in those"}});
  AbOptions sub_options = o;
  sub_options.variants = chosen_variants;
  // Validate every value with every variant before running anything; report them all.
  std::vector<GraphConfig> configs;
  std::vector<Diagnostic> errors;
  for (const std::string& name : names) {
    try {
      GraphConfig sub = apply_sweep_value(cfg, name);
      check_variants(sub, registry, chosen_variants.empty() ? variant_names(sub) : chosen_variants);
      configs.push_back(std::move(sub));
    } catch (const ConfigErrors& e) {
      // A problem of the base graph comes once per value: report it once, for no value in
      // particular. A value's own problem points at the value in `sweep.values`
      // (apply_sweep_value keeps the marks).
      for (const Diagnostic& d : e.diagnostics) {
        bool seen = false;
        for (Diagnostic& x : errors)
          if (std::tie(x.file, x.line, x.column, x.path, x.message) == std::tie(d.file, d.line, d.column, d.path, d.message)) {
            if (x.variant != d.variant && x.variant.rfind(param + "=", 0) == 0) x.variant.clear();
            seen = true;
          }
        if (!seen) errors.push_back(d);
      }
    }
  }
  if (!errors.empty()) throw ConfigErrors(errors);
  fs::create_directories(o.out_dir);
  ab::SweepIndex index{node, param, {}};
  AbResult res;
  res.inputs_identical = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string folder = "sweep/" + variant_folder(names[i]);
    AbOptions so = sub_options;
    so.out_dir = o.out_dir / folder;
    if (o.progress) std::cerr << "[perspecta ab] sweep " << names[i] << "\n";
    AbResult r = run_recorded_ab(configs[i], registry, so);
    res.frames += r.frames;
    res.inputs_identical = res.inputs_identical && r.inputs_identical;
    if (res.variants.empty()) res.variants = r.variants;
    res.sweep.push_back(names[i]);
    index.runs.push_back({names[i], names[i].substr(param.size() + 1), folder});
  }
  ab::write_sweep_index(o.out_dir.string(), index);
  std::vector<std::pair<std::string, std::string>> folders;
  for (const std::string& v : res.variants) folders.emplace_back(v, variant_folder(v));
  res.report_markdown = ab::write_sweep_report(o.out_dir.string(), index, folders,
                                               "A/B sweep: " + (cfg.file.empty() ? std::string("config")
                                                                                 : cfg.file.filename().string()))
                            .markdown;
  return res;
}

}  // namespace

AbResult run_ab(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o) {
  if (sweep_changes_source(cfg)) return run_source_sweep(cfg, registry, o);
  return run_recorded_ab(cfg, registry, o);
}

namespace {

AbResult run_recorded_ab(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o) {
  const std::vector<std::string> variants = o.variants.empty() ? variant_names(cfg) : o.variants;
  // Validate everything before running anything, and report every failing variant.
  CheckedConfig checked = check_variants(cfg, registry, variants);
  Graph& base = checked.base;

  fs::create_directories(o.out_dir);
  // 1. Record the sources' output once.
  Recording recording;
  {
    RunOptions opt;
    opt.out_dir = o.out_dir / "recording";
    opt.frames = o.frames;
    opt.seed = o.seed;
    opt.parallel = o.parallel;
    opt.record = &recording;
    opt.sources_only = true;
    opt.variant = "(sources)";
    opt.argv = o.argv;
    opt.progress = o.progress;
    Executor ex(base, opt);
    RunResult r = ex.run();
    if (!r.ok) {
      if (r.invalid_input) throw InvalidInput("recording the sources: node '" + r.failed_node + "': " + r.error);
      throw RuntimeFailure("recording the sources: node '" + r.failed_node + "' failed: " + r.error);
    }
  }
  // 2. Replay into every variant.
  std::vector<std::pair<std::string, std::string>> dirs;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    Graph& g = checked.graphs[i];
    RunOptions opt;
    opt.out_dir = o.out_dir / "variants" / variant_folder(variants[i]);
    opt.seed = o.seed;
    opt.parallel = o.parallel;
    opt.replay = &recording;
    opt.variant = variants[i];
    opt.argv = o.argv;
    opt.progress = o.progress;
    if (o.progress) std::cerr << "[perspecta ab] variant " << variants[i] << "\n";
    Executor ex(g, opt);
    RunResult r = ex.run();
    if (!r.ok) {
      const std::string msg = "variant '" + variants[i] + "': node '" + r.failed_node + "': " + r.error;
      if (r.invalid_input) throw InvalidInput(msg);
      throw RuntimeFailure(msg);
    }
    dirs.emplace_back(variants[i], opt.out_dir.string());
  }
  // 3. Pair by frame, test, plot, write the report.
  return write_ab_report(cfg, o, dirs, std::int64_t(recording.size()));
}

}  // namespace

}  // namespace perspecta::core
