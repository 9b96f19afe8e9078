#include "perspecta/core/config_check.hpp"

#include <tuple>

#include "yaml_support.hpp"

namespace perspecta::core {

namespace {

bool same(const Diagnostic& a, const Diagnostic& b) {
  return std::tie(a.file, a.line, a.column, a.path, a.message) == std::tie(b.file, b.line, b.column, b.path, b.message);
}

// A source's identity: its plugin and resolved parameters.
std::string source_signature(const Graph::Node& n) {
  std::string s = n.plugin.kind;
  if (n.instance)
    for (const auto& [k, v] : n.instance->resolved()) s += "|" + k + "=" + ParamSpec::format(v);
  return s;
}

// Where a variant patches `node`: its key under variants.<name>, else the sweep's node.
Where patch_place(const GraphConfig& cfg, const std::string& variant, const std::string& node) {
  if (const YAML::Node v = cfg.root["variants"]; v && v.IsMap())
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == variant && it->second.IsMap())
        for (auto jt = it->second.begin(); jt != it->second.end(); ++jt)
          if (jt->first.IsScalar() && jt->first.Scalar() == node) return detail::where(jt->first);
  if (const YAML::Node s = cfg.root["sweep"]; s && s.IsMap() && s["node"]) return detail::where(s["node"]);
  return {};
}

}  // namespace

CheckedConfig check_config(const GraphConfig& cfg, PluginRegistry& registry, const CheckOptions& o) {
  CheckedConfig out;
  std::vector<Diagnostic> all, base_errors;
  bool base_ok = false;
  try {
    out.base = build_graph(cfg, registry, o.overrides);
    base_ok = true;
  } catch (const ConfigErrors& e) {
    base_errors = e.diagnostics;
    all = e.diagnostics;
  }
  out.names = o.variants.empty() ? variant_names(cfg) : o.variants;
  for (const auto& name : out.names) {
    std::vector<Diagnostic> found;
    try {
      GraphConfig vc = apply_variant(cfg, name);
      Graph g = build_graph(vc, registry);
      if (o.sources_shared && base_ok)
        for (const auto& n : out.base.nodes) {
          if (!n.source) continue;
          const std::size_t k = g.index_of(n.name);
          if (k != Graph::npos && g.nodes[k].source && source_signature(g.nodes[k]) == source_signature(n)) continue;
          detail::Collector c{cfg.file.empty() ? std::string("<config>") : cfg.file.string(), name, {}};
          c.add(patch_place(cfg, name, n.name), "variants." + name + "." + n.name,
                "variant '" + name + "' changes source node '" + n.name +
                    "': sources are recorded once and replayed into every variant, so a variant may patch only "
                    "the nodes downstream of them");
          found.insert(found.end(), c.out.begin(), c.out.end());
        }
      if (found.empty()) {
        out.configs.push_back(std::move(vc));
        out.graphs.push_back(std::move(g));
      }
    } catch (const ConfigErrors& e) {
      found = e.diagnostics;
    }
    for (const auto& d : found) {
      bool repeated = false;
      for (const auto& b : base_errors) repeated = repeated || same(d, b);
      if (!repeated) all.push_back(d);
    }
  }
  if (!all.empty()) throw ConfigErrors(all);
  return out;
}

}  // namespace perspecta::core
