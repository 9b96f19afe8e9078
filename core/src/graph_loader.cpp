// Loading a YAML graph and validating it in named passes (DESIGN.md §3).
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>

#include "perspecta/core/graph.hpp"
#include "perspecta/data.hpp"

namespace perspecta::core {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTopKeys = {"perspecta", "description", "nodes", "variants",
                                           "sweep",     "plugin_path", "seed",  "frames"};
const std::vector<std::string> kNodeKeys = {"plugin", "inputs", "params", "description", "process"};
const std::vector<std::string> kSweepKeys = {"node", "param", "values"};

Where where(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

struct Collector {
  std::string file;
  std::vector<Diagnostic> out;
  void add(Where w, std::string path, std::string message) {
    out.push_back(Diagnostic{file, w.line, w.column, std::move(path), std::move(message)});
  }
  void add(const YAML::Node& n, std::string path, std::string message) { add(where(n), std::move(path), std::move(message)); }
  void throw_if_any() {
    // In file order: what a user reads top to bottom.
    std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    if (!out.empty()) throw ConfigErrors(out);
  }
};

std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string c = closest_name(word, candidates);
  return c.empty() ? std::string() : " (did you mean '" + c + "'?)";
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s.empty() ? "none" : s;
}

std::string node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

void check_keys(Collector& c, const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& path) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      c.add(it->first, path.empty() ? key : path + "." + key,
            "unknown key '" + key + "'" + suggest(key, allowed) + "; allowed: " + list(allowed));
  }
}

}  // namespace

std::string expand_variables(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '$' && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t end = s.find('}', i + 2);
      if (end != std::string::npos) {
        const std::string var = s.substr(i + 2, end - i - 2);
        const char* v = std::getenv(var.c_str());
        if (v && *v)
          out += v;
        else if (var == "PERSPECTA_DATA")
          out += data_root().string();
        i = end;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

std::size_t Graph::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return i;
  return npos;
}

GraphConfig parse_graph(const std::string& text, const fs::path& file) {
  Collector c{file.empty() ? std::string("<config>") : file.string(), {}};
  GraphConfig g;
  g.file = file;
  g.base_dir = file.empty() ? fs::current_path() : fs::absolute(file).parent_path();
  try {
    g.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    c.add(Where{e.mark.line + 1, e.mark.column + 1}, "", "YAML syntax error: " + e.msg);
    c.throw_if_any();
  }
  const YAML::Node& root = g.root;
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
    try {
      g.seed = s.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      c.add(s, "seed", "expected a non-negative integer, got " + node_kind(s));
    }
  }
  if (auto f = root["frames"]) {
    try {
      g.frames = f.as<std::int64_t>();
      if (*g.frames < 0) c.add(f, "frames", "expected a non-negative integer, got " + node_kind(f));
    } catch (const YAML::Exception&) {
      c.add(f, "frames", "expected a non-negative integer, got " + node_kind(f));
    }
  }
  if (auto pp = root["plugin_path"]) {
    if (pp.IsScalar()) {
      g.plugin_path.push_back(g.base_dir / expand_variables(pp.Scalar()));
    } else if (pp.IsSequence()) {
      for (std::size_t i = 0; i < pp.size(); ++i) {
        if (!pp[i].IsScalar()) {
          c.add(pp[i], "plugin_path[" + std::to_string(i) + "]", "expected a folder, got " + node_kind(pp[i]));
          continue;
        }
        fs::path p = expand_variables(pp[i].Scalar());
        g.plugin_path.push_back(p.is_absolute() ? p : g.base_dir / p);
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
    for (auto it = nodes.begin(); it != nodes.end(); ++it) {
      NodeConfig n;
      n.name = it->first.as<std::string>();
      n.at = where(it->first);
      const std::string path = "nodes." + n.name;
      const YAML::Node body = it->second;
      if (n.name.find('.') != std::string::npos)
        c.add(it->first, path, "node names cannot contain '.' (inputs are written node.port)");
      if (!body.IsMap()) {
        c.add(body.IsNull() ? it->first : body, path, "expected a map with 'plugin', got " + node_kind(body));
        continue;
      }
      check_keys(c, body, kNodeKeys, path);
      if (auto p = body["plugin"]; !p) {
        c.add(it->first, path + ".plugin", "missing 'plugin:' (the kind of node, e.g. sensor.synthetic_world)");
      } else if (!p.IsScalar()) {
        c.add(p, path + ".plugin", "expected a plugin kind, got " + node_kind(p));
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
            r.port = jt->first.as<std::string>();
            r.at = where(jt->second);
            const std::string ipath = path + ".inputs." + r.port;
            if (!jt->second.IsScalar()) {
              c.add(jt->second, ipath, "expected node.port, got " + node_kind(jt->second));
              continue;
            }
            const std::string ref = jt->second.Scalar();
            const std::size_t dot = ref.find('.');
            if (dot == std::string::npos || dot == 0 || dot + 1 == ref.size()) {
              c.add(jt->second, ipath, "expected node.port (e.g. camera.frame), got '" + ref + "'");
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
            const std::string key = jt->first.as<std::string>();
            n.params[key] = jt->second;
            n.param_at[key] = where(jt->first);
          }
        }
      }
      g.nodes.push_back(std::move(n));
    }
  }
  if (auto v = root["variants"]) {
    if (!v.IsMap()) {
      c.add(v, "variants", "expected a map of variant name -> patch, got " + node_kind(v));
    } else {
      std::vector<std::string> names;
      for (const auto& n : g.nodes) names.push_back(n.name);
      for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string vn = it->first.as<std::string>();
        if (!it->second.IsMap()) {
          if (!it->second.IsNull())
            c.add(it->second, "variants." + vn, "expected a map of node -> patch, got " + node_kind(it->second));
          continue;
        }
        for (auto jt = it->second.begin(); jt != it->second.end(); ++jt) {
          const std::string nn = jt->first.as<std::string>();
          if (std::find(names.begin(), names.end(), nn) == names.end() && !(jt->second.IsMap() && jt->second["plugin"]))
            c.add(jt->first, "variants." + vn + "." + nn,
                  "patches unknown node '" + nn + "'" + suggest(nn, names) + " (a new node needs 'plugin:')");
          else if (jt->second.IsMap())
            check_keys(c, jt->second, kNodeKeys, "variants." + vn + "." + nn);
        }
      }
    }
  }
  if (auto s = root["sweep"]) {
    if (!s.IsMap()) {
      c.add(s, "sweep", "expected {node, param, values}, got " + node_kind(s));
    } else {
      check_keys(c, s, kSweepKeys, "sweep");
      for (const char* k : {"node", "param", "values"})
        if (!s[k]) c.add(s, std::string("sweep.") + k, std::string("missing '") + k + "'");
      if (s["values"] && (!s["values"].IsSequence() || s["values"].size() == 0))
        c.add(s["values"], "sweep.values", "expected a non-empty list of values");
      if (s["node"] && s["node"].IsScalar()) {
        std::vector<std::string> names;
        for (const auto& n : g.nodes) names.push_back(n.name);
        const std::string nn = s["node"].Scalar();
        if (std::find(names.begin(), names.end(), nn) == names.end())
          c.add(s["node"], "sweep.node", "unknown node '" + nn + "'" + suggest(nn, names));
      }
    }
  }
  c.throw_if_any();
  return g;
}

GraphConfig load_graph_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const std::string why = fs::exists(file, ec) ? "cannot be read" : "does not exist";
    throw ConfigErrors({Diagnostic{file.string(), 0, 0, "", "config file " + why}});
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_graph(ss.str(), file);
}

namespace {

// Deep merge: maps merge key by key, anything else is replaced.
YAML::Node merged(const YAML::Node& base, const YAML::Node& patch) {
  if (!base.IsMap() || !patch.IsMap()) return YAML::Clone(patch);
  YAML::Node out = YAML::Clone(base);
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (out[key]) {
      out[key] = merged(out[key], it->second);
    } else {
      out[key] = YAML::Clone(it->second);
    }
  }
  return out;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

std::vector<std::string> variant_names(const GraphConfig& g) {
  std::vector<std::string> out;
  if (auto v = g.root["variants"]; v && v.IsMap())
    for (auto it = v.begin(); it != v.end(); ++it) out.push_back(it->first.as<std::string>());
  if (auto s = g.root["sweep"]; s && s.IsMap() && s["values"] && s["values"].IsSequence())
    for (std::size_t i = 0; i < s["values"].size(); ++i)
      out.push_back(s["param"].as<std::string>() + "=" + scalar_text(s["values"][i]));
  return out;
}

GraphConfig apply_variant(const GraphConfig& g, const std::string& variant) {
  YAML::Node patch;
  if (auto v = g.root["variants"]; v && v.IsMap() && v[variant]) patch = v[variant];
  if (!patch) {
    if (auto s = g.root["sweep"]; s && s.IsMap() && s["values"] && s["values"].IsSequence()) {
      const std::string node = s["node"].as<std::string>(), param = s["param"].as<std::string>();
      for (std::size_t i = 0; i < s["values"].size(); ++i)
        if (const YAML::Node val = s["values"][i]; param + "=" + scalar_text(val) == variant) {
          patch = YAML::Node(YAML::NodeType::Map);
          patch[node]["params"][param] = val;
        }
    }
  }
  if (!patch) {
    std::vector<std::string> names = variant_names(g);
    throw ConfigErrors({Diagnostic{g.file.string(), 0, 0, "variants",
                                   "unknown variant '" + variant + "'" + suggest(variant, names) +
                                       "; defined: " + list(names)}});
  }
  YAML::Node root = YAML::Clone(g.root);
  YAML::Node nodes = root["nodes"];
  if (patch.IsMap()) root["nodes"] = merged(nodes, patch);
  root.remove("variants");
  root.remove("sweep");
  YAML::Emitter e;
  e << root;
  // Re-parse so the variant graph goes through every check; the patch keeps its meaning.
  GraphConfig out = parse_graph(e.c_str(), g.file);
  out.base_dir = g.base_dir;
  out.plugin_path = g.plugin_path;
  return out;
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
        s = expand_variables(s);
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
      for (auto it = n.begin(); it != n.end(); ++it) t[it->first.as<std::string>()] = scalar_text(it->second);
      return ParamValue(t);
    }
  }
  return std::nullopt;
}

}  // namespace

Graph build_graph(const GraphConfig& cfg, PluginRegistry& registry, const std::vector<ParamOverride>& overrides) {
  Collector c{cfg.file.empty() ? std::string("<config>") : cfg.file.string(), {}};
  Graph g;
  g.file = cfg.file;
  g.seed = cfg.seed;
  g.frames = cfg.frames;
  g.base_dir = cfg.base_dir;
  g.registry = &registry;
  {
    YAML::Emitter e;
    e << cfg.root;
    g.config_text = e.c_str();
  }
  if (!cfg.file.empty()) {
    std::ifstream in(cfg.file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    if (!ss.str().empty()) g.config_text = ss.str();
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
        c.add(n.plugin_at, "nodes." + n.name + ".plugin",
              "unknown plugin '" + n.plugin + "'" + suggest(n.plugin, kinds) + "; installed: " + list(kinds) + why);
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

  // Overrides from the command line.
  std::map<std::string, std::map<std::string, YAML::Node>> extra;
  for (const auto& o : overrides) {
    if (std::find(node_names.begin(), node_names.end(), o.node) == node_names.end()) {
      c.add(Where{}, "--set " + o.node + "." + o.param, "unknown node '" + o.node + "'" + suggest(o.node, node_names));
      continue;
    }
    try {
      extra[o.node][o.param] = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      c.add(Where{}, "--set " + o.node + "." + o.param, "cannot parse value '" + o.value + "': " + e.msg);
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
    for (const auto& [key, val] : extra[n.name]) {
      raw[key] = val;
      at[key] = Where{};
    }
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
        c.add(where(val).line ? where(val) : at[key], path, err);
        bad = true;
        continue;
      }
      if (std::string e = ps->check(*v); !e.empty()) {
        c.add(where(val).line ? where(val) : at[key], path, e);
        bad = true;
        continue;
      }
      if (ps->path_kind() != PathKind::none)
        if (auto s = std::get_if<std::string>(&*v); s && !s->empty())
          if (std::string e = check_path_param(*ps, *s); !e.empty()) {
            c.add(where(val).line ? where(val) : at[key], path, e);
            bad = true;
            continue;
          }
      if (!ps->plugin_role().empty()) {
        const std::string kind = std::get<std::string>(*v);
        if (!registry.has(kind)) {
          c.add(where(val), path, "unknown plugin '" + kind + "'" + suggest(kind, kinds));
          bad = true;
          continue;
        }
        if (registry.info(kind).role != ps->plugin_role()) {
          c.add(where(val), path,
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
        if (nps->path_kind() != PathKind::none)
          if (auto s = std::get_if<std::string>(&*v); s && !s->empty()) {
            if (std::string e = check_path_param(*nps, *s); !e.empty()) {
              c.add(w, path, e);
              bad = true;
              continue;
            }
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
