#include "perspecta/core/ab_runner.hpp"
#include "perspecta/core/config_check.hpp"

#include <iostream>

#include "perspecta/ab/report_writer.hpp"
#include "perspecta/ab/run_directory.hpp"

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

AbResult run_ab(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o) {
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

}  // namespace perspecta::core
