// The commands of graphs across processes: `run --process`, `launch`, `ab --jobs`,
// `ab --list`, `ab --merge` (docs/distributed.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "perspecta/core/ab_runner.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/core/process_split.hpp"

namespace perspecta::core {

struct DistributedOptions {
  std::string process;         // run --process
  BridgeOptions bridges;       // run --domain --interface --peer --no-multicast --bridge-wait
  int jobs = 1;                // ab --jobs
  bool list_variants = false;  // ab --list
  std::string merge;           // ab --merge DIR
  std::string launch_out;      // launch --out
  CLI::App* launch = nullptr;
};

// Adds the options to `run` and `ab` and the `launch` subcommand (whose unknown options
// are handed to every part's `run`). `config` is the positional config shared by all.
void add_distributed_options(CLI::App& app, CLI::App* run, CLI::App* ab, std::string& config, DistributedOptions& d);

// run --process: validates the whole graph, then builds the part with its bridges.
// Overrides of nodes in other parts are checked against the whole graph and dropped.
Graph build_process_graph(const GraphConfig& cfg, PluginRegistry& registry, const std::vector<ParamOverride>& overrides,
                          const DistributedOptions& d, ProcessPlan* plan);

// launch: every part as `perspecta run <config> --process P --out <out>/P`, stopped
// together when one fails. Returns the first failing part's exit code, else 0.
int run_launch(const std::string& config, const GraphConfig& cfg, const DistributedOptions& d,
               const std::vector<std::string>& plugin_paths);

// ab --jobs N: every variant as its own `perspecta run --variant` process, N at a time,
// then one report. Input identity is checked from each run's inputs.jsonl, as in run_ab.
AbResult run_ab_jobs(const std::string& config, const GraphConfig& cfg, PluginRegistry& registry, const AbOptions& o,
                     int jobs, const std::vector<std::string>& plugin_paths);

// ab --merge DIR: the report over DIR/variants/*/ (runs made by GNU parallel, Slurm, ...).
AbResult merge_ab_runs(const GraphConfig& cfg, const AbOptions& o);

}  // namespace perspecta::core
