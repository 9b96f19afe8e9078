// A graph of nodes as written in YAML (DESIGN.md §3), and its validated, runnable form.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "perspecta/core/diagnostics.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/host/node_instance.hpp"

namespace perspecta::core {

struct Where {
  int line = 0, column = 0;   // 1-based
  std::string origin{};       // set when the value is not from the file (e.g. "--set cam.size=[1]")
};

struct InputRef {
  std::string port;           // this node's input port
  std::string node, output;   // upstream node and its output port
  Where at;
};

struct NodeConfig {
  std::string name;
  std::string plugin;
  Where at, plugin_at;
  std::vector<InputRef> inputs;
  std::map<std::string, YAML::Node> params;   // raw values, typed against the spec later
  std::map<std::string, Where> param_at;
  std::string process;        // the part of a split graph it runs in ("" = the default part)
};

struct GraphConfig {
  std::filesystem::path file;       // the config file ("" for a string)
  std::string variant;              // the variant this graph is ("" for the base graph)
  std::filesystem::path base_dir;   // relative file parameters resolve against this
  YAML::Node root;                  // the whole document (variants are patches of it)
  std::vector<NodeConfig> nodes;    // in file order
  std::vector<std::filesystem::path> plugin_path;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> frames;
};

// A parameter override from the command line: node.param=value.
struct ParamOverride {
  std::string node, param, value;
};

// A validated graph: every node created, its parameters bound, its inputs wired.
struct Graph {
  struct Edge {
    std::size_t from_node, from_slot;   // upstream node index, output slot index
    std::size_t to_slot;                // this node's input slot index
  };
  struct Node {
    std::string name;
    PluginInfo plugin;
    std::unique_ptr<NodeInstance> instance;
    std::vector<Edge> inputs;
    bool source = false;                // no connected inputs
  };
  std::filesystem::path file;
  std::string config_text;              // the file's bytes (for the config hash)
  std::vector<Node> nodes;
  std::vector<std::size_t> order;       // topological
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> frames;
  std::filesystem::path base_dir;
  PluginRegistry* registry = nullptr;   // for nested nodes (NodeHost::create_node)

  static constexpr std::size_t npos = std::size_t(-1);
  std::size_t index_of(const std::string& name) const;   // npos if absent
};

// Parses YAML text (with `file` for messages) into a GraphConfig; throws ConfigErrors.
GraphConfig parse_graph(const std::string& text, const std::filesystem::path& file);
GraphConfig load_graph_file(const std::filesystem::path& file);

// Applies a variant's patch (a map node name -> {plugin, inputs, params, params_merge}) to
// the document (rule: variant_merge.hpp) and checks the result; every diagnostic names the
// variant and points into the original file.
GraphConfig apply_variant(const GraphConfig& g, const std::string& variant);
// Variant names (from `variants:` and `sweep:`), in file order; with a crossed sweep
// (sweep_is_crossed) "<variant>/<param>=<value>" for every variant and value.
std::vector<std::string> variant_names(const GraphConfig& g);
// The sweep's value names ("param=value"), in file order; empty without `sweep:`.
std::vector<std::string> sweep_names(const GraphConfig& g);
// True when `sweep:` changes a parameter of a source node (one without inputs). Sources are
// recorded once per `perspecta ab` run, so such a sweep is an outer loop: each value is its
// own run of the graph (the source re-created with that value), with `variants:` compared
// inside it (docs/ab_report.md, "Sweeping a source").
bool sweep_changes_source(const GraphConfig& g);
// True for `sweep: {..., cross: true}` over a node with inputs: the variants are then every
// variant of `variants:` at every value, "<variant>/<param>=<value>" (variant_names), the
// value's patch applied first and the variant's on top (apply_variant), all paired by frame
// on one recording; without `cross` the values are more variants beside `variants:`.
bool sweep_is_crossed(const GraphConfig& g);
// The config with sweep value `name` (one of sweep_names) applied to its node and `sweep:`
// removed; `variants:` are kept. Throws ConfigErrors for an unknown name.
GraphConfig apply_sweep_value(const GraphConfig& g, const std::string& name);

// The registry as the parameter binder sees it (param_binder.hpp): plugin kinds, their
// roles, and a fresh node of a kind to bind a nested parameter table against.
class RegistryPlugins : public NestedPlugins {
 public:
  explicit RegistryPlugins(const PluginRegistry& registry) : registry_(registry) {}
  std::optional<std::string> role_of(const std::string& kind, std::string* why) const override;
  std::unique_ptr<NodeInstance> probe(const std::string& kind) const override;

 private:
  const PluginRegistry& registry_;
};

// Validates every rule of DESIGN.md §3 in passes and builds the runnable graph.
// Throws ConfigErrors listing every problem found.
Graph build_graph(const GraphConfig& g, PluginRegistry& registry, const std::vector<ParamOverride>& overrides = {});

// Loads the registry from the default path and the config's plugin_path.
void load_plugins_for(const GraphConfig& g, PluginRegistry& registry);

// Expands ${VAR} and ${VAR:-default} in a path (PERSPECTA_DATA defaults to the data
// root). A variable that is unset (or empty) and has no default is an error: nullopt,
// with `error` naming it.
std::optional<std::string> expand_variables(const std::string& s, std::string* error);
// The same, an unset variable expanding to "" (kept for existing callers).
std::string expand_variables(const std::string& s);

}  // namespace perspecta::core
