// `perspecta ab`: record the sources once, replay them into every variant, compare.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/core/executor.hpp"
#include "perspecta/core/graph.hpp"

namespace perspecta::core {

struct AbOptions {
  std::filesystem::path out_dir;
  std::vector<std::string> variants;   // empty = every variant of the config
  std::string baseline;                // empty = the first variant
  std::optional<std::int64_t> frames;
  std::uint64_t seed = 0;
  bool parallel = true;
  bool progress = false;
  std::vector<std::string> argv;
};

struct AbResult {
  std::filesystem::path report_markdown;
  std::vector<std::string> variants;
  std::int64_t frames = 0;              // recorded frames (summed over the sweep's runs)
  bool inputs_identical = false;        // in every run
  std::vector<std::string> sweep;       // the sweep's values when the sweep changes a source
};

// Throws ConfigErrors for an invalid config or variant, InvalidInput when a variant
// patches a source node, RuntimeFailure naming the variant and node when a run fails.
// A `sweep:` over a source's parameter (sweep_changes_source) runs the graph once per value:
// <out>/sweep/<value>/ is an ab run of its own (recording, variants, report) comparing the
// config's `variants:` on that value's recording; <out>/sweep.json indexes them
// (ab::read_sweep_index) and <out>/report/report.md links their reports. There,
// AbOptions::variants may name sweep values (param=value) as well as variants: the values
// named run (default all), with the variants named (default all).
AbResult run_ab(const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& options);

// The pieces of run_ab that `ab --jobs` (core/src/ab_jobs.cpp) shares:
// the variants' configs, each validated, none patching a source (throws as run_ab);
std::vector<GraphConfig> validated_variants(const GraphConfig& cfg, PluginRegistry& registry,
                                            const std::vector<std::string>& variants);
// a variant's folder name under <out>/variants;
std::string variant_folder(const std::string& variant);
// the report over (variant, run directory) pairs, written to <out>/report.
AbResult write_ab_report(const GraphConfig& cfg, const AbOptions& o,
                         const std::vector<std::pair<std::string, std::string>>& dirs, std::int64_t frames);

}  // namespace perspecta::core
