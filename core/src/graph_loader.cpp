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
const std::vector<std::string> kSweepKeys = {"node", "param", "values"};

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

void parse_sweep(Collector& c, const YAML::Node& s, const std::vector<std::string>& names, std::size_t* count) {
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
  if (auto s = root["sweep"]) parse_sweep(c, s, names, &variants);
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

std::vector<std::string> variant_names(const GraphConfig& g) {
  std::vector<std::string> out;
  if (auto v = g.root["variants"]; v && v.IsMap())
    for (auto it = v.begin(); it != v.end(); ++it) out.push_back(key_text(it->first));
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

std::optional<ParamValue> yaml_to_value(const ParamSpec& spec, const YAML::Node& n, const fs::path& base_dir,
                                        std::string* err) {
  auto fail = [&](const std::string& what) -> std::optional<ParamValue> {
    *err = "expected " + what + ", got " + node_kind(n);
    return std::nullopt;
  };
  switch (spec.type()) {
    case ParamType::boolean: {
      if (!n.IsScalar()) return fail("true or false");
      bool b;
      if (!YAML::convert<bool>::decode(n, b)) return fail("true or false");
      return ParamValue(b);
    }
    case ParamType::integer: {
      if (!n.IsScalar()) return fail("an integer");
      try {
        return ParamValue(n.as<std::int64_t>());
      } catch (const YAML::Exception&) {
        return fail("an integer");
      }
    }
    case ParamType::real: {
      if (!n.IsScalar()) return fail("a number");
      try {
        return ParamValue(n.as<double>());
      } catch (const YAML::Exception&) {
        return fail("a number");
      }
    }
    case ParamType::string: {
      if (!n.IsScalar()) return fail("a string");
      std::string s = n.Scalar();
      const PathKind k = spec.path_kind();
      if (k == PathKind::input_file || k == PathKind::input_dir || k == PathKind::input_path) {
        auto expanded = expand_variables(s, err);
        if (!expanded) return std::nullopt;
        s = *expanded;
        if (!s.empty() && fs::path(s).is_relative()) s = (base_dir / s).lexically_normal().string();
      }
      return ParamValue(s);
    }
    case ParamType::real_list: {
      if (!n.IsSequence()) return fail("a list of numbers like [1, 2.5]");
      std::vector<double> v;
      for (const auto& e : n) {
        try {
          v.push_back(e.as<double>());
        } catch (const YAML::Exception&) {
          return fail("a list of numbers like [1, 2.5]");
        }
      }
      return ParamValue(v);
    }
    case ParamType::string_list: {
      if (!n.IsSequence()) return fail("a list of strings");
      std::vector<std::string> v;
      for (const auto& e : n) {
        if (!e.IsScalar()) return fail("a list of strings");
        v.push_back(e.Scalar());
      }
      return ParamValue(v);
    }
    case ParamType::table: {
      if (!n.IsMap()) return fail("a map of key: value");
      ParamTable t;
      for (auto it = n.begin(); it != n.end(); ++it) t[key_text(it->first)] = scalar_text(it->second);
      return ParamValue(t);
    }
  }
  return std::nullopt;
}

// Longest path a path parameter may hold (Linux's PATH_MAX).
constexpr std::size_t kMaxPathBytes = 4096;

// What is wrong with a path parameter's value, or "". An empty path is refused unless
// the parameter's default is empty too (then it means "not given").
std::string path_problem(const ParamSpec& spec, const ParamValue& v) {
  const auto* s = std::get_if<std::string>(&v);
  if (spec.path_kind() == PathKind::none || !s) return "";
  if (s->size() > kMaxPathBytes)
    return "a path of " + std::to_string(s->size()) + " bytes; paths are at most " + std::to_string(kMaxPathBytes);
  if (s->empty()) {
    const auto& d = spec.default_value();
    const bool empty_default = d && std::holds_alternative<std::string>(*d) && std::get<std::string>(*d).empty();
    if (spec.is_required() || !empty_default)
      return "empty path; expected " + std::string(spec.path_kind() == PathKind::input_dir ? "a folder" : "a file") +
             " (" + spec.doc() + ")";
    return "";
  }
  return check_path_param(spec, *s);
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

  // Pass 2: parameters (type, range, choices, required, files, nested nodes).
  for (std::size_t k = 0; k < cfg.nodes.size(); ++k) {
    const NodeConfig& n = cfg.nodes[k];
    NodeInstance* inst = g.nodes[k].instance.get();
    if (!inst) continue;
    const Spec& spec = inst->spec();
    std::vector<std::string> pnames;
    for (const auto& p : spec.params()) pnames.push_back(p.name());
    std::map<std::string, YAML::Node> raw = n.params;
    std::map<std::string, Where> at = n.param_at;
    std::set<std::string> from_command_line;
    for (const auto& [key, val] : extra[n.name]) {
      raw[key] = val;
      at[key] = Where{0, 0, "--set " + n.name + "." + key + "=" + scalar_text(val)};
      from_command_line.insert(key);
    }
    // A value's own place, or its key's when the value has none (or came from --set).
    auto place = [&](const std::string& key, const YAML::Node& val) {
      return from_command_line.count(key) || !where(val).line ? at[key] : where(val);
    };
    std::map<std::string, ParamValue> values;
    bool bad = false;
    for (const auto& [key, val] : raw) {
      const std::string path = "nodes." + n.name + ".params." + key;
      const ParamSpec* ps = spec.find_param(key);
      if (!ps) {
        c.add(at[key], path,
              "unknown parameter '" + key + "' of " + n.plugin + suggest(key, pnames) + "; parameters: " + list(pnames));
        bad = true;
        continue;
      }
      std::string err;
      auto v = yaml_to_value(*ps, val, cfg.base_dir, &err);
      if (!v) {
        c.add(place(key, val), path, err);
        bad = true;
        continue;
      }
      if (std::string e = ps->check(*v); !e.empty()) {
        c.add(place(key, val), path, e);
        bad = true;
        continue;
      }
      if (std::string e = path_problem(*ps, *v); !e.empty()) {
        c.add(place(key, val), path, e);
        bad = true;
        continue;
      }
      if (!ps->plugin_role().empty()) {
        const std::string kind = std::get<std::string>(*v);
        if (!registry.has(kind)) {
          c.add(place(key, val), path, unknown_plugin_message(kind, kinds));
          bad = true;
          continue;
        }
        if (registry.info(kind).role != ps->plugin_role()) {
          c.add(place(key, val), path,
                "plugin '" + kind + "' has role " + registry.info(kind).role + ", expected " + ps->plugin_role());
          bad = true;
          continue;
        }
      }
      values[key] = *v;
    }
    // Nested parameter tables: validated against the nested plugin's spec.
    for (const auto& p : spec.params()) {
      if (p.params_of().empty()) continue;
      const ParamSpec* kind_spec = spec.find_param(p.params_of());
      std::string kind;
      if (auto it = values.find(p.params_of()); it != values.end())
        kind = std::get<std::string>(it->second);
      else if (kind_spec && kind_spec->default_value())
        kind = std::get<std::string>(*kind_spec->default_value());
      if (kind.empty() || !registry.has(kind)) continue;
      auto probe = registry.create(kind, n.name + "." + p.name());
      ParamTable table;
      if (auto it = values.find(p.name()); it != values.end()) table = std::get<ParamTable>(it->second);
      std::map<std::string, ParamValue> nested;
      const YAML::Node rawtable = raw.count(p.name()) ? raw[p.name()] : YAML::Node();
      for (const auto& [key, text] : table) {
        const std::string path = "nodes." + n.name + ".params." + p.name() + "." + key;
        const YAML::Node valnode = rawtable && rawtable.IsMap() ? rawtable[key] : YAML::Node();
        Where w = valnode ? where(valnode) : at[p.name()];
        const ParamSpec* nps = probe->spec().find_param(key);
        if (!nps) {
          std::vector<std::string> nn;
          for (const auto& q : probe->spec().params()) nn.push_back(q.name());
          c.add(w, path, "unknown parameter '" + key + "' of " + kind + suggest(key, nn));
          bad = true;
          continue;
        }
        std::string err;
        std::optional<ParamValue> v;
        if (valnode) v = yaml_to_value(*nps, valnode, cfg.base_dir, &err);
        else v = parse_param_text(*nps, text, &err);
        if (!v) {
          c.add(w, path, err);
          bad = true;
          continue;
        }
        if (std::string e = nps->check(*v); !e.empty()) {
          c.add(w, path, e);
          bad = true;
          continue;
        }
        if (std::string e = path_problem(*nps, *v); !e.empty()) {
          c.add(w, path, e);
          bad = true;
          continue;
        }
        nested[key] = *v;
        // Hand the nested node resolved text (absolute paths) rather than the raw YAML.
        table[key] = ParamSpec::format(*v);
      }
      for (const auto& q : probe->spec().params())
        if (q.is_required() && !nested.count(q.name())) {
          c.add(at.count(p.name()) ? at[p.name()] : n.at, "nodes." + n.name + ".params." + p.name(),
                "missing required parameter '" + q.name() + "' of " + kind + " (" + q.doc() + ")");
          bad = true;
        }
      values[p.name()] = table;
    }
    if (bad) continue;
    auto errors = inst->bind(values);
    for (const auto& e : errors) {
      const std::string key = e.substr(0, e.find(':'));
      c.add(at.count(key) ? at[key] : n.at, "nodes." + n.name + ".params." + key, e.substr(e.find(':') + 2));
    }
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
