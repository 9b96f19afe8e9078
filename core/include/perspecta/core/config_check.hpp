// Validating a config together with its variants before anything runs (`validate`, `run`,
// `ab`): every failing graph is reported, with its diagnostics, in one go.
#pragma once

#include <string>
#include <vector>

#include "perspecta/core/graph.hpp"

namespace perspecta::core {

struct CheckedConfig {
  Graph base;                          // the config without variants, `overrides` applied
  std::vector<std::string> names;      // the variants checked, in order
  std::vector<GraphConfig> configs;    // each variant's merged document
  std::vector<Graph> graphs;           // each variant's validated graph
};

struct CheckOptions {
  std::vector<ParamOverride> overrides;   // --set, applied to the base graph
  std::vector<std::string> variants;      // variants to check; empty = every variant of the config
  // `ab`: sources are recorded once and replayed into every variant, so a variant may not change one.
  bool sources_shared = false;
};

// Builds the base graph and every variant's graph. Collects the diagnostics of all of
// them (base first, then each variant in order, each naming its variant; a variant's
// diagnostic that repeats one of the base graph's is not repeated) and throws one
// ConfigErrors with all of them.
CheckedConfig check_config(const GraphConfig& cfg, PluginRegistry& registry, const CheckOptions& options);

}  // namespace perspecta::core
