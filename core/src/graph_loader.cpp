// Loading a YAML graph and validating it in named passes (DESIGN.md §3).
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>

#include "perspecta/core/graph.hpp"
#include "perspecta/core/variant_merge.hpp"
#include "perspecta/data_text.hpp"
#include "perspecta/yaml_syntax.hpp"
#include "perspecta/core/yaml_lint.hpp"
#include "perspecta/data.hpp"
#include "yaml_support.hpp"

namespace perspecta::core {

namespace fs = std::filesystem;

namespace {

using detail::Collector;
using detail::list;
using detail::node_kind;
using detail::suggest;
using detail::where;

const std::vector<std::string> kTopKeys = {"perspecta", "description", "nodes", "variants",
                                           "sweep",     "plugin_path", "seed",  "frames"};
const std::vector<std::string> kNodeKeys = {"plugin", "inputs", "params", "description", "process"};
const std::vector<std::string> kVariantNodeKeys = {"plugin", "inputs", "params", "description", kParamsMergeKey};
const std::vector<std::string> kSweepKeys = {"node", "param", "values", "cross"};

// Configs are written by hand: a larger file is a mistake or an attack, and parsing it
// would take seconds.
constexpr std::size_t kMaxConfigBytes = 1 << 20;
// More variants than this would make validation slow and the report unreadable.
constexpr std::size_t kMaxVariants = 256;

// A key's text; "" for a key that is not a name (lint_yaml reports those).
std::string key_text(const YAML::Node& k) { return k.IsScalar() ? k.Scalar() : std::string(); }

void check_keys(Collector& c, const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& path) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = key_text(it->first);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      c.add(it->first, path.empty() ? key : path + "." + key,
            "unknown key '" + key + "'" + suggest(key, allowed) + "; allowed: " + list(allowed));
  }
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string file_label(const fs::path& file) { return file.empty() ? std::string("<config>") : file.string(); }

}  // namespace

namespace detail {

std::string node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + printable_utf8(n.Scalar().substr(0, 80)) + (n.Scalar().size() > 80 ? "...'" : "'");
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string c = closest_name(word, candidates);
  return c.empty() ? std::string() : " (did you mean '" + c + "'?)";
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s.empty() ? "none" : s;
}

void Collector::add(Where w, std::string path, std::string message) {
  Diagnostic d{w.origin.empty() ? file : w.origin, w.origin.empty() ? w.line : 0, w.origin.empty() ? w.column : 0,
               std::move(path), std::move(message)};
  d.variant = variant;
  out.push_back(std::move(d));
}

void Collector::throw_if_any() {
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
  if (!out.empty()) throw ConfigErrors(out);
}

}  // namespace detail

namespace {
// Expands ${VAR} and ${VAR:-default}; `unset` collects the variables that are neither set
// nor have a default (they expand to "").
std::string expand(const std::string& s, std::vector<std::string>* unset) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t end = s.find('}', i + 2);
      if (end != std::string::npos) {
        std::string var = s.substr(i + 2, end - i - 2);
        std::optional<std::string> fallback;
        if (const std::size_t d = var.find(":-"); d != std::string::npos) {
          fallback = var.substr(d + 2);
          var.resize(d);
        }
        const char* v = std::getenv(var.c_str());
        if (v && *v)
          out += v;
        else if (fallback)
          out += *fallback;
        else if (var == "PERSPECTA_DATA")
          out += data_root().string();
        else if (unset)
          unset->push_back(var);
        i = end;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}
}  // namespace

std::string expand_variables(const std::string& s) { return expand(s, nullptr); }

std::optional<std::string> expand_variables(const std::string& s, std::string* error) {
  std::vector<std::string> unset;
  std::string out = expand(s, &unset);
  if (unset.empty()) return out;
  *error = "${" + unset.front() + "} is not set (set it, or write ${" + unset.front() + ":-default})";
  return std::nullopt;
}

std::size_t Graph::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return i;
  return npos;
}

namespace {

void parse_node(Collector& c, const YAML::Node& key, const YAML::Node& body, GraphConfig& g) {
  NodeConfig n;
  n.name = key_text(key);
  n.at = where(key);
  const std::string path = "nodes." + n.name;
  if (n.name.empty() && key.IsScalar()) c.add(key, "nodes", "a node name cannot be empty");
  if (n.name.find('.') != std::string::npos) c.add(key, path, "node names cannot contain '.' (inputs are written node.port)");
  if (!body.IsMap()) {
    c.add(body.IsNull() ? key : body, path, "expected a map with 'plugin', got " + node_kind(body));
    return;
  }
  check_keys(c, body, kNodeKeys, path);
  if (auto p = body["plugin"]; !p) {
    c.add(key, path + ".plugin", "missing 'plugin:' (the kind of node, e.g. sensor.synthetic_world)");
  } else if (!p.IsScalar() || p.Scalar().empty()) {
    c.add(p, path + ".plugin", "expected a plugin kind, got " + node_kind(p));
  } else if (p.Scalar().size() > kMaxNameBytes) {
    c.add(p, path + ".plugin", "a plugin kind of " + std::to_string(p.Scalar().size()) + " bytes; kinds are at most " +
                                   std::to_string(kMaxNameBytes) + " bytes");
  } else {
    n.plugin = p.Scalar();
    n.plugin_at = where(p);
  }
  if (auto pr = body["process"]) {   // split graphs: core/src/process_split.cpp
    if (pr.IsScalar() && !pr.Scalar().empty()) n.process = pr.Scalar();
    else c.add(pr, path + ".process", "expected the name of a process, got " + node_kind(pr));
  }
  if (auto in = body["inputs"]) {
    if (!in.IsMap()) {
      c.add(in, path + ".inputs", "expected a map of port -> node.port, got " + node_kind(in));
    } else {
      for (auto jt = in.begin(); jt != in.end(); ++jt) {
        InputRef r;
        r.port = key_text(jt->first);
        r.at = where(jt->second);
        const std::string ipath = path + ".inputs." + r.port;
        if (!jt->second.IsScalar()) {
          c.add(jt->second, ipath, "expected node.port, got " + node_kind(jt->second));
          continue;
        }
        const std::string ref = jt->second.Scalar();
        const std::size_t dot = ref.find('.');
        if (ref.size() > 2 * kMaxNameBytes + 1) {
          c.add(jt->second, ipath, "expected node.port, got a value of " + std::to_string(ref.size()) + " bytes");
          continue;
        }
        if (dot == std::string::npos || dot == 0 || dot + 1 == ref.size()) {
          c.add(jt->second, ipath, "expected node.port (e.g. camera.frame), got " + node_kind(jt->second));
          continue;
        }
        r.node = ref.substr(0, dot);
        r.output = ref.substr(dot + 1);
        n.inputs.push_back(r);
      }
    }
  }
  if (auto ps = body["params"]) {
    if (!ps.IsMap()) {
      if (!ps.IsNull()) c.add(ps, path + ".params", "expected a map of parameter -> value, got " + node_kind(ps));
    } else {
      for (auto jt = ps.begin(); jt != ps.end(); ++jt) {
        const std::string k = key_text(jt->first);
        n.params[k] = jt->second;
        n.param_at[k] = where(jt->first);
      }
    }
  }
  g.nodes.push_back(std::move(n));
}

void parse_variants(Collector& c, const YAML::Node& v, const std::vector<std::string>& names, std::size_t* count) {
  if (!v.IsMap()) {
    c.add(v, "variants", "expected a map of variant name -> patch, got " + node_kind(v));
    return;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    ++*count;
    const std::string vn = key_text(it->first);
    if (vn.empty() && it->first.IsScalar()) c.add(it->first, "variants", "a variant name cannot be empty");
    if (!it->second.IsMap()) {
      if (!it->second.IsNull())
        c.add(it->second, "variants." + vn, "expected a map of node -> patch, got " + node_kind(it->second));
      continue;
    }
    for (auto jt = it->second.begin(); jt != it->second.end(); ++jt) {
      const std::string nn = key_text(jt->first), path = "variants." + vn + "." + nn;
      if (std::find(names.begin(), names.end(), nn) == names.end() && !(jt->second.IsMap() && jt->second["plugin"])) {
        c.add(jt->first, path, "patches unknown node '" + nn + "'" + suggest(nn, names) + " (a new node needs 'plugin:')");
        continue;
      }
      if (!jt->second.IsMap()) continue;
      check_keys(c, jt->second, kVariantNodeKeys, path);
      if (const YAML::Node pm = jt->second[kParamsMergeKey]) {
        bool b;
        if (!pm.IsScalar() || !YAML::convert<bool>::decode(pm, b))
          c.add(pm, path + "." + kParamsMergeKey, "expected true or false, got " + node_kind(pm));
      }
    }
  }
}

void parse_sweep(Collector& c, const YAML::Node& s, const std::vector<std::string>& names, const YAML::Node& root_variants,
                 const std::vector<NodeConfig>& nodes, std::size_t* count) {
  if (!s.IsMap()) {
    c.add(s, "sweep", "expected {node, param, values}, got " + node_kind(s));
    return;
  }
  check_keys(c, s, kSweepKeys, "sweep");
  for (const char* k : {"node", "param"}) {
    const YAML::Node v = s[k];
    if (!v) c.add(s, std::string("sweep.") + k, std::string("missing '") + k + "'");
    else if (!v.IsScalar() || v.Scalar().empty() || v.Scalar().size() > kMaxNameBytes)
      c.add(v, std::string("sweep.") + k, std::string("expected a ") + (k[0] == 'n' ? "node" : "parameter") + " name, got " + node_kind(v));
  }
  if (!s["values"]) c.add(s, "sweep.values", "missing 'values'");
  else if (!s["values"].IsSequence() || s["values"].size() == 0)
    c.add(s["values"], "sweep.values", "expected a non-empty list of values");
  else
    *count += s["values"].size();
  if (s["node"] && s["node"].IsScalar()) {
    const std::string nn = s["node"].Scalar();
    if (std::find(names.begin(), names.end(), nn) == names.end())
      c.add(s["node"], "sweep.node", "unknown node '" + nn + "'" + suggest(nn, names));
  }
  // `cross: true`: every variant of `variants:` at every value (named "<variant>/<param>=<value>"),
  // for a sweep over a node with inputs; a sweep over a source is crossed with the variants already.
  if (const YAML::Node x = s["cross"]) {
    bool b = false;
    if (!x.IsScalar() || !YAML::convert<bool>::decode(x, b)) {
      c.add(x, "sweep.cross", "expected true or false, got " + node_kind(x));
    } else if (b) {
      const YAML::Node v = root_variants;
      if (!v || !v.IsMap() || v.size() == 0)
        c.add(x, "sweep.cross", "a crossed sweep needs 'variants:' to cross with (without them, leave 'cross' out)");
      else if (s["values"] && s["values"].IsSequence())
        *count += v.size() * s["values"].size() - v.size() - s["values"].size();   // the product replaces the sum
      if (s["node"] && s["node"].IsScalar())
        for (const NodeConfig& n : nodes)
          if (n.name == s["node"].Scalar() && n.inputs.empty())
            c.add(x, "sweep.cross",
                  "node '" + n.name + "' is a source: a sweep over a source is run once per value with every "
                  "variant already (leave 'cross' out)");
    }
  }
}

// The checks of one graph document: the base config, or a variant's merged document.
GraphConfig parse_document(const YAML::Node& root, const fs::path& file, const std::string& variant) {
  Collector c{file_label(file), variant, {}};
  GraphConfig g;
  g.file = file;
  g.variant = variant;
  g.base_dir = file.empty() ? fs::current_path() : fs::absolute(file).parent_path();
  g.root = root;
  if (!root.IsMap()) {
    c.add(root, "", "expected a map with keys 'perspecta' and 'nodes', got " + node_kind(root));
    c.throw_if_any();
  }
  check_keys(c, root, kTopKeys, "");
  if (!root["perspecta"]) {
    c.add(Where{1, 1}, "perspecta", "missing schema version: add 'perspecta: 1' at the top");
  } else {
    const YAML::Node v = root["perspecta"];
    if (!v.IsScalar() || v.Scalar() != "1")
      c.add(v, "perspecta", "unsupported schema version " + node_kind(v) + "; this perspecta reads version 1");
  }
  if (auto s = root["seed"]) {
    std::uint64_t seed;
    if (s.IsScalar() && YAML::convert<std::uint64_t>::decode(s, seed) && s.Scalar()[0] != '-') g.seed = seed;
    else c.add(s, "seed", "expected a non-negative integer, got " + node_kind(s));
  }
  if (auto f = root["frames"]) {
    std::int64_t frames;
    if (f.IsScalar() && YAML::convert<std::int64_t>::decode(f, frames) && frames >= 0) g.frames = frames;
    else c.add(f, "frames", "expected a non-negative integer, got " + node_kind(f));
  }
  if (auto pp = root["plugin_path"]) {
    auto add_folder = [&](const YAML::Node& n, const std::string& path) {
      std::string err;
      const auto folder = expand_variables(n.Scalar(), &err);
      if (!folder) return c.add(n, path, err);
      const fs::path p = *folder;
      g.plugin_path.push_back(p.is_absolute() ? p : g.base_dir / p);
    };
    if (pp.IsScalar()) {
      add_folder(pp, "plugin_path");
    } else if (pp.IsSequence()) {
      for (std::size_t i = 0; i < pp.size(); ++i) {
        if (!pp[i].IsScalar()) {
          c.add(pp[i], "plugin_path[" + std::to_string(i) + "]", "expected a folder, got " + node_kind(pp[i]));
          continue;
        }
        add_folder(pp[i], "plugin_path[" + std::to_string(i) + "]");
      }
    } else {
      c.add(pp, "plugin_path", "expected a folder or a list of folders, got " + node_kind(pp));
    }
  }
  const YAML::Node nodes = root["nodes"];
  if (!nodes) {
    c.add(Where{1, 1}, "nodes", "missing 'nodes:' (a map of node name -> {plugin, inputs, params})");
  } else if (!nodes.IsMap()) {
    c.add(nodes, "nodes", "expected a map of node name -> {plugin, inputs, params}, got " + node_kind(nodes));
  } else {
    for (auto it = nodes.begin(); it != nodes.end(); ++it) parse_node(c, it->first, it->second, g);
  }
  std::vector<std::string> names;
  for (const auto& n : g.nodes) names.push_back(n.name);
  std::size_t variants = 0;
  if (auto v = root["variants"]) parse_variants(c, v, names, &variants);
  if (auto s = root["sweep"]) parse_sweep(c, s, names, root["variants"], g.nodes, &variants);
  if (variants > kMaxVariants)
    c.add(root["variants"] ? root["variants"] : root["sweep"], root["variants"] ? "variants" : "sweep",
          std::to_string(variants) + " variants; a config defines at most " + std::to_string(kMaxVariants) +
              " (split the comparison into several configs)");
  c.throw_if_any();
  return g;
}

}  // namespace

GraphConfig parse_graph(const std::string& text, const fs::path& file) {
  if (text.size() > kMaxConfigBytes)
    throw ConfigErrors({Diagnostic{file_label(file), 0, 0, "",
                                   "the config is " + std::to_string(text.size()) + " bytes; a config is at most " +
                                       std::to_string(kMaxConfigBytes) + " bytes (1 MiB)"}});
  if (auto lint = lint_yaml(text, file_label(file)); !lint.empty()) throw ConfigErrors(std::move(lint));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const YamlSyntaxError y = yaml_syntax_error(e);
    throw ConfigErrors({Diagnostic{file_label(file), y.line, y.column, "", y.message}});
  }
  return parse_document(root, file, "");
}

GraphConfig load_graph_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const std::string why = fs::exists(file, ec) ? "cannot be read" : "does not exist";
    throw ConfigErrors({Diagnostic{file.string(), 0, 0, "", "config file " + why}});
  }
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (!ec && size > kMaxConfigBytes)
    throw ConfigErrors({Diagnostic{file.string(), 0, 0, "",
                                   "config file of " + std::to_string(size) + " bytes; a config is at most " +
                                       std::to_string(kMaxConfigBytes) + " bytes (1 MiB)"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_graph(ss.str(), file);
}

namespace {

// A sweep value's patch {node: {params: {param: value}}}, made of the sweep's own nodes
// so that a diagnostic about the parameter points at `sweep.param` and its value.
YAML::Node sweep_patch(const YAML::Node& sweep, const YAML::Node& value) {
  YAML::Node params(YAML::NodeType::Map), body(YAML::NodeType::Map), patch(YAML::NodeType::Map);
  params.force_insert(sweep["param"], value);
  body.force_insert(std::string("params"), params);
  patch.force_insert(sweep["node"], body);
  return patch;
}


// The sweep's node, param and values, or nullopt when the config has no well-formed sweep
// (parse_document has reported what is wrong with it).
std::optional<YAML::Node> sweep_of(const GraphConfig& g) {
  const YAML::Node s = g.root["sweep"];
  if (!s || !s.IsMap() || !s["node"] || !s["node"].IsScalar() || !s["param"] || !s["param"].IsScalar() ||
      !s["values"] || !s["values"].IsSequence())
    return std::nullopt;
  return s;
}

std::string sweep_value_name(const YAML::Node& s, std::size_t i) {
  return s["param"].Scalar() + "=" + scalar_text(s["values"][i]);
}

// The document with `patch` merged into its nodes, without `sweep:` (and without `variants:`
// unless keep_variants), checked as `label`. The merged document shares the original nodes
// (and so their marks): no text is regenerated.
GraphConfig patched_document(const GraphConfig& g, const YAML::Node& patch, const std::string& label,
                             bool keep_variants) {
  YAML::Node root(YAML::NodeType::Map);
  for (auto it = g.root.begin(); it != g.root.end(); ++it) {
    const std::string k = key_text(it->first);
    if (k == "sweep" || (k == "variants" && !keep_variants)) continue;
    root.force_insert(it->first, k == "nodes" ? merge_variant_nodes(it->second, patch) : it->second);
  }
  GraphConfig out = parse_document(root, g.file, label);
  out.base_dir = g.base_dir;
  out.plugin_path = g.plugin_path;
  return out;
}

}  // namespace

std::vector<std::string> sweep_names(const GraphConfig& g) {
  std::vector<std::string> out;
  if (const auto s = sweep_of(g))
    for (std::size_t i = 0; i < (*s)["values"].size(); ++i) out.push_back(sweep_value_name(*s, i));
  return out;
}

bool sweep_is_crossed(const GraphConfig& g) {
  const auto s = sweep_of(g);
  bool b = false;
  return s && (*s)["cross"] && (*s)["cross"].IsScalar() && YAML::convert<bool>::decode((*s)["cross"], b) && b &&
         !sweep_changes_source(g);
}

std::vector<std::string> variant_names(const GraphConfig& g) {
  std::vector<std::string> out, own;
  if (auto v = g.root["variants"]; v && v.IsMap())
    for (auto it = v.begin(); it != v.end(); ++it) own.push_back(key_text(it->first));
  if (sweep_is_crossed(g)) {
    for (const std::string& v : own)
      for (const std::string& value : sweep_names(g)) out.push_back(v + "/" + value);
    return out;
  }
  out = own;
  for (auto& name : sweep_names(g)) out.push_back(std::move(name));
  return out;
}

bool sweep_changes_source(const GraphConfig& g) {
  const auto s = sweep_of(g);
  if (!s) return false;
  for (const NodeConfig& n : g.nodes)
    if (n.name == (*s)["node"].Scalar()) return n.inputs.empty();
  return false;
}

GraphConfig apply_sweep_value(const GraphConfig& g, const std::string& name) {
  if (const auto s = sweep_of(g))
    for (std::size_t i = 0; i < (*s)["values"].size(); ++i)
      if (sweep_value_name(*s, i) == name) return patched_document(g, sweep_patch(*s, (*s)["values"][i]), name, true);
  const std::vector<std::string> names = sweep_names(g);
  throw ConfigErrors({Diagnostic{file_label(g.file), 0, 0, "sweep",
                                 "unknown sweep value '" + printable_utf8(name) + "'" + suggest(name, names) +
                                     "; defined: " + list(names)}});
}

GraphConfig apply_variant(const GraphConfig& g, const std::string& variant) {
  YAML::Node patch;
  bool found = false;
  // A crossed sweep's "<variant>/<param>=<value>": the value's patch, then the variant's; a
  // bare variant or value is not one of its variants.
  if (sweep_is_crossed(g)) {
    if (const auto slash = variant.find('/'); slash != std::string::npos) {
      const std::string own = variant.substr(0, slash), value = variant.substr(slash + 1);
      const std::vector<std::string> values = sweep_names(g);
      const YAML::Node v = g.root["variants"][own];
      if (v && std::find(values.begin(), values.end(), value) != values.end())
        return patched_document(apply_sweep_value(g, value), v, variant, false);
    }
    const std::vector<std::string> names = variant_names(g);
    throw ConfigErrors({Diagnostic{file_label(g.file), 0, 0, "variants",
                                   "unknown variant '" + printable_utf8(variant) + "'" + suggest(variant, names) +
                                       "; defined: " + list(names) + " (the sweep is crossed with the variants)"}});
  }
  if (auto v = g.root["variants"]; v && v.IsMap())
    for (auto it = v.begin(); it != v.end() && !found; ++it)
      if (key_text(it->first) == variant) {
        patch = it->second;
        found = true;
      }
  if (const auto s = sweep_of(g); !found && s)
    for (std::size_t i = 0; i < (*s)["values"].size() && !found; ++i)
      if (sweep_value_name(*s, i) == variant) {
        patch = sweep_patch(*s, (*s)["values"][i]);
        found = true;
      }
  if (!found) {
    const std::vector<std::string> names = variant_names(g);
    throw ConfigErrors({Diagnostic{file_label(g.file), 0, 0, "variants",
                                   "unknown variant '" + printable_utf8(variant) + "'" + suggest(variant, names) +
                                       "; defined: " + list(names)}});
  }
  return patched_document(g, patch, variant, false);
}

void load_plugins_for(const GraphConfig& g, PluginRegistry& registry) {
  for (const auto& p : g.plugin_path) registry.add_path(p);
  for (const auto& p : PluginRegistry::default_search_path()) registry.add_path(p);
}

namespace {

ParamMark mark_of(const YAML::Node& n) {
  const Where w = where(n);
  return ParamMark{"", w.line, w.column};
}

// A YAML value as the parameter binder reads it, every part with its mark (or all with
// `forced`, for a value given on the command line).
ParamSource to_source(const YAML::Node& n, const ParamMark* forced) {
  const ParamMark m = forced ? *forced : mark_of(n);
  if (n.IsScalar()) return ParamSource::scalar(n.Scalar(), m, node_kind(n));
  if (n.IsSequence()) {
    std::vector<ParamSource> items;
    for (const auto& e : n) items.push_back(to_source(e, forced));
    ParamSource s = ParamSource::list(std::move(items), m);
    return s;
  }
  if (n.IsMap()) {
    std::vector<ParamSource::Entry> entries;
    for (auto it = n.begin(); it != n.end(); ++it)
      entries.push_back({key_text(it->first), forced ? *forced : mark_of(it->first), to_source(it->second, forced)});
    return ParamSource::table(std::move(entries), m);
  }
  ParamSource s;
  s.mark = m;
  s.shown = node_kind(n);
  return s;
}

Where where_of(const ParamMark& m, const Where& fallback) {
  if (!m.origin.empty()) return Where{0, 0, m.origin};
  if (m.line > 0) return Where{m.line, m.column};
  return fallback;
}

// Unknown plugins: the nearest installed kinds and where plugins are looked for.
std::string unknown_plugin_message(const std::string& kind, const std::vector<std::string>& kinds) {
  std::string msg = "unknown plugin '" + kind + "'" + suggest(kind, kinds);
  // Kinds of the same area (the part before the '.') first: they are what was meant.
  const std::string area = kind.substr(0, kind.find('.') + 1);
  std::vector<std::string> same_area;
  for (const auto& k : kinds)
    if (!area.empty() && k.compare(0, area.size(), area) == 0) same_area.push_back(k);
  const std::vector<std::string> near = nearest_names(kind, same_area.empty() ? kinds : same_area, 5);
  msg += near.empty() ? "; no plugins are installed" : "; nearest installed: " + list(near);
  return msg + " (see `perspecta plugins`; add a folder with --plugin-path or the config's plugin_path)";
}

}  // namespace

std::optional<std::string> RegistryPlugins::role_of(const std::string& kind, std::string* why) const {
  if (registry_.has(kind)) return registry_.info(kind).role;
  if (why) *why = unknown_plugin_message(kind, registry_.kinds());
  return std::nullopt;
}

std::unique_ptr<NodeInstance> RegistryPlugins::probe(const std::string& kind) const {
  return registry_.has(kind) ? registry_.create(kind, kind) : nullptr;
}

Graph build_graph(const GraphConfig& cfg, PluginRegistry& registry, const std::vector<ParamOverride>& overrides) {
  Collector c{file_label(cfg.file), cfg.variant, {}};
  Graph g;
  g.file = cfg.file;
  g.seed = cfg.seed;
  g.frames = cfg.frames;
  g.base_dir = cfg.base_dir;
  g.registry = &registry;
  if (!cfg.file.empty()) {
    std::ifstream in(cfg.file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    g.config_text = ss.str();
  }
  if (g.config_text.empty()) {
    YAML::Emitter e;
    e << cfg.root;
    g.config_text = e.c_str();
  }

  // Pass 1: plugins.
  std::vector<std::string> node_names;
  for (const auto& n : cfg.nodes) node_names.push_back(n.name);
  const std::vector<std::string> kinds = registry.kinds();
  for (const auto& n : cfg.nodes) {
    Graph::Node node;
    node.name = n.name;
    if (!n.plugin.empty()) {
      if (!registry.has(n.plugin)) {
        std::string why;
        for (const auto& r : registry.refused())
          if (r.library.stem().string().find(n.plugin.substr(n.plugin.find('.') + 1)) != std::string::npos)
            why = "; a library that may provide it was refused: " + r.reason;
        c.add(n.plugin_at, "nodes." + n.name + ".plugin", unknown_plugin_message(n.plugin, kinds) + why);
      } else {
        try {
          node.plugin = registry.info(n.plugin);
          node.instance = registry.create(n.plugin, n.name);
        } catch (const std::exception& e) {
          c.add(n.plugin_at, "nodes." + n.name + ".plugin", "plugin '" + n.plugin + "' failed in setup: " + e.what());
        }
      }
    }
    g.nodes.push_back(std::move(node));
  }

  // Overrides from the command line: their diagnostics name the --set argument.
  std::map<std::string, std::map<std::string, YAML::Node>> extra;
  for (const auto& o : overrides) {
    const Where arg{0, 0, "--set " + o.node + "." + o.param + "=" + o.value};
    const std::string path = "nodes." + o.node + ".params." + o.param;
    if (std::find(node_names.begin(), node_names.end(), o.node) == node_names.end()) {
      c.add(arg, path, "unknown node '" + o.node + "'" + suggest(o.node, node_names));
      continue;
    }
    if (auto lint = lint_yaml(o.value, arg.origin); !lint.empty()) {
      c.add(arg, path, "cannot read the value: " + lint.front().message);
      continue;
    }
    try {
      extra[o.node][o.param] = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      c.add(arg, path, "cannot read the value: " + e.msg);
    }
  }

  // Pass 2: parameters, through the SDK's ParamBinder (type, range, choices, required, files,
  // nested nodes and their tables). What binds is assigned even when another parameter of
  // the node has a problem, so one problem gives one diagnostic.
  const RegistryPlugins plugins(registry);
  // Nodes whose input ports named by a parameter (ParamSpec::input_ports) are unknown.
  std::vector<bool> ports_unknown(cfg.nodes.size(), false);
  for (std::size_t k = 0; k < cfg.nodes.size(); ++k) {
    const NodeConfig& n = cfg.nodes[k];
    NodeInstance* inst = g.nodes[k].instance.get();
    if (!inst) continue;
    BindOptions options;
    options.owner = n.plugin;
    options.plugins = &plugins;
    options.file = c.file;
    options.resolve_path = [&](const std::string& text, std::string* err) -> std::optional<std::string> {
      auto expanded = expand_variables(text, err);
      if (!expanded) return std::nullopt;
      if (!expanded->empty() && fs::path(*expanded).is_relative())
        return (cfg.base_dir / *expanded).lexically_normal().string();
      return expanded;
    };
    ParamBinder binder(inst->spec(), options);
    for (const auto& [key, val] : n.params) {
      auto at = n.param_at.find(key);
      binder.set(key, to_source(val, nullptr),
                 at == n.param_at.end() ? ParamMark{} : ParamMark{"", at->second.line, at->second.column});
    }
    for (const auto& [key, val] : extra[n.name]) {
      const ParamMark arg{"--set " + n.name + "." + key + "=" + scalar_text(val)};
      binder.set(key, to_source(val, &arg), arg);
    }
    const BindResult bound = binder.bind();
    for (const auto& p : inst->assign(bound))
      c.add(where_of(p.mark, n.at), "nodes." + n.name + ".params." + p.key, p.message);
    for (const auto& key : bound.failed)
      if (const ParamSpec* ps = inst->spec().find_param(key); ps && ps->names_input_ports()) ports_unknown[k] = true;
  }

  // Pass 3: ports (inputs exist, upstream exists, types match, required inputs connected).
  for (std::size_t k = 0; k < cfg.nodes.size(); ++k) {
    const NodeConfig& n = cfg.nodes[k];
    NodeInstance* inst = g.nodes[k].instance.get();
    std::set<std::string> connected;
    for (const auto& r : n.inputs) {
      const std::string path = "nodes." + n.name + ".inputs." + r.port;
      const PortSpec* in = nullptr;
      std::size_t to_slot = 0;
      if (inst) {
        const auto& ins = inst->spec().inputs();
        for (std::size_t s = 0; s < ins.size(); ++s)
          if (ins[s].name == r.port) {
            in = &ins[s];
            to_slot = s;
          }
        if (!in && ports_unknown[k]) {   // the parameter naming its ports has a problem (reported)
          connected.insert(r.port);
          continue;
        }
        if (!in) {
          std::vector<std::string> pn;
          for (const auto& p : ins) pn.push_back(p.name);
          c.add(r.at, path, "node '" + n.name + "' (" + n.plugin + ") has no input port '" + r.port + "'" +
                                suggest(r.port, pn) + "; inputs: " + list(pn));
          continue;
        }
      }
      connected.insert(r.port);
      auto up = std::find(node_names.begin(), node_names.end(), r.node);
      if (up == node_names.end()) {
        c.add(r.at, path, "unknown node '" + r.node + "'" + suggest(r.node, node_names));
        continue;
      }
      const std::size_t ui = std::size_t(up - node_names.begin());
      NodeInstance* uinst = g.nodes[ui].instance.get();
      if (!uinst || !inst) continue;
      const auto& outs = uinst->spec().outputs();
      const PortSpec* out = nullptr;
      std::size_t from_slot = 0;
      for (std::size_t s = 0; s < outs.size(); ++s)
        if (outs[s].name == r.output) {
          out = &outs[s];
          from_slot = s;
        }
      if (!out) {
        std::vector<std::string> pn;
        for (const auto& p : outs) pn.push_back(p.name);
        c.add(r.at, path, "node '" + r.node + "' (" + cfg.nodes[ui].plugin + ") has no output port '" + r.output +
                              "'" + suggest(r.output, pn) + "; outputs: " + list(pn));
        continue;
      }
      if (in->type != "*" && out->type != "*" && in->type != out->type) {
        c.add(r.at, path, "type mismatch: " + r.node + "." + r.output + " carries " + out->type + ", input '" +
                              r.port + "' of " + n.name + " expects " + in->type);
        continue;
      }
      g.nodes[k].inputs.push_back(Graph::Edge{ui, from_slot, to_slot});
    }
    if (!inst) continue;
    const auto& ins = inst->spec().inputs();
    for (const auto& p : ins)
      if (p.required && !connected.count(p.name))
        c.add(n.at, "nodes." + n.name + ".inputs." + p.name,
              "required input '" + p.name + "' (" + p.type + ") of " + n.plugin + " is not connected");
    if (!ins.empty() && connected.empty()) {
      std::vector<std::string> pn;
      for (const auto& p : ins) pn.push_back(p.name);
      bool any_required = false;
      for (const auto& p : ins) any_required = any_required || p.required;
      if (!any_required)
        c.add(n.at, "nodes." + n.name + ".inputs",
              "nothing is connected to " + n.name + " (" + n.plugin + "); connect at least one of: " + list(pn));
    }
    g.nodes[k].source = n.inputs.empty() && ins.empty();
  }

  // Pass 4: cycles.
  {
    const std::size_t N = cfg.nodes.size();
    std::vector<int> state(N, 0);   // 0 new, 1 on stack, 2 done
    std::vector<std::size_t> stack;
    std::vector<std::vector<std::size_t>> ups(N);
    for (std::size_t k = 0; k < N; ++k)
      for (const auto& r : cfg.nodes[k].inputs) {
        auto up = std::find(node_names.begin(), node_names.end(), r.node);
        if (up != node_names.end()) ups[k].push_back(std::size_t(up - node_names.begin()));
      }
    bool reported = false;
    std::function<void(std::size_t)> dfs = [&](std::size_t v) {
      state[v] = 1;
      stack.push_back(v);
      for (std::size_t u : ups[v]) {
        if (state[u] == 1 && !reported) {
          std::string cyc;
          auto it = std::find(stack.begin(), stack.end(), u);
          for (; it != stack.end(); ++it) cyc += cfg.nodes[*it].name + " -> ";
          cyc += cfg.nodes[u].name;
          c.add(cfg.nodes[u].at, "nodes." + cfg.nodes[u].name, "cycle: " + cyc + " (a graph must be acyclic)");
          reported = true;
        } else if (state[u] == 0) {
          dfs(u);
        }
      }
      stack.pop_back();
      state[v] = 2;
      g.order.push_back(v);   // post-order on upstream edges = topological
    };
    for (std::size_t k = 0; k < N; ++k)
      if (state[k] == 0) dfs(k);
  }
  if (cfg.nodes.empty()) c.add(Where{1, 1}, "nodes", "the graph has no nodes");
  c.throw_if_any();
  return g;
}

}  // namespace perspecta::core
