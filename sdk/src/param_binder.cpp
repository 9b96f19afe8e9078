#include "perspecta/param_binder.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "perspecta/errors.hpp"
#include "perspecta/names.hpp"
#include "perspecta/host/node_instance.hpp"

namespace perspecta {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string unquote(std::string s) {
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    s = s.substr(1, s.size() - 2);
  return s;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s.empty() ? "none" : s;
}

// The value in words, as the graph loader shows YAML values: "'abc'", "a list", "a map", "nothing".
std::string shown(const ParamSource& v) {
  if (!v.shown.empty()) return v.shown;
  switch (v.kind) {
    case ParamSource::Kind::scalar: return "'" + v.text.substr(0, 80) + (v.text.size() > 80 ? "...'" : "'");
    case ParamSource::Kind::list: return "a list";
    case ParamSource::Kind::table: return "a map";
    case ParamSource::Kind::null: return "nothing";
  }
  return "nothing";
}

// YAML 1.1 booleans, as yaml-cpp reads them.
std::optional<bool> parse_bool(const std::string& t) {
  for (const char* s : {"y", "Y", "yes", "Yes", "YES", "true", "True", "TRUE", "on", "On", "ON"})
    if (t == s) return true;
  for (const char* s : {"n", "N", "no", "No", "NO", "false", "False", "FALSE", "off", "Off", "OFF"})
    if (t == s) return false;
  return std::nullopt;
}

// Decimal integers, 0x hexadecimal and 0o octal (YAML's forms); no fraction, no exponent.
std::optional<std::int64_t> parse_int(const std::string& t) {
  std::size_t at = 0;
  const bool negative = !t.empty() && t[0] == '-';
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) at = 1;
  int base = 10;
  if (t.compare(at, 2, "0x") == 0) base = 16, at += 2;
  else if (t.compare(at, 2, "0o") == 0) base = 8, at += 2;
  if (at >= t.size() || !std::isxdigit(static_cast<unsigned char>(t[at]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long u = std::strtoull(t.c_str() + at, &end, base);
  if (errno == ERANGE || !end || *end != '\0') return std::nullopt;
  const unsigned long long limit = negative ? 1ull << 63 : (1ull << 63) - 1;
  if (u > limit) return std::nullopt;
  return negative ? std::int64_t(-static_cast<long long>(u - 1) - 1) : std::int64_t(u);
}

// Numbers as strtod reads them, plus YAML's .inf and .nan.
std::optional<double> parse_real(const std::string& t) {
  for (const char* s : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
    if (t == s) return std::numeric_limits<double>::infinity();
  for (const char* s : {"-.inf", "-.Inf", "-.INF"})
    if (t == s) return -std::numeric_limits<double>::infinity();
  for (const char* s : {".nan", ".NaN", ".NAN"})
    if (t == s) return std::numeric_limits<double>::quiet_NaN();
  if (t.empty() || std::isspace(static_cast<unsigned char>(t[0]))) return std::nullopt;
  char* end = nullptr;
  const double d = std::strtod(t.c_str(), &end);
  if (!end || *end != '\0') return std::nullopt;
  return d;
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

// A table's value without the spec of what it is for (a table parameter that does not name a
// nested plugin): integers, then numbers, true/false, else the text; lists of numbers or of
// strings; maps are tables. A nested plugin's table is bound from the written values against
// that plugin's spec instead (ParamBinder::bind), where each value gets its declared type.
std::optional<ParamValue> guess_value(const ParamSource& v, std::string* why);

std::optional<ParamTable> guess_table(const ParamSource& v, std::string* why) {
  ParamTable t;
  for (const auto& e : v.entries) {
    auto value = guess_value(e.value, why);
    if (!value) {
      if (why) *why = "entry '" + e.key + "': " + *why;
      return std::nullopt;
    }
    t.set(e.key, std::move(*value), e.value.mark.known() ? e.value.mark : e.key_mark);
  }
  return t;
}

std::optional<ParamValue> guess_value(const ParamSource& v, std::string* why) {
  switch (v.kind) {
    case ParamSource::Kind::scalar:
      if (auto i = parse_int(v.text)) return ParamValue(*i);
      if (auto d = parse_real(v.text)) return ParamValue(*d);
      if (v.text == "true" || v.text == "false") return ParamValue(v.text == "true");
      return ParamValue(v.text);
    case ParamSource::Kind::list: {
      std::vector<double> numbers;
      std::vector<std::string> texts;
      for (const auto& e : v.items) {
        if (e.kind != ParamSource::Kind::scalar) {
          if (why) *why = "expected a list of numbers or of strings, got a list holding " + shown(e);
          return std::nullopt;
        }
        texts.push_back(e.text);
        if (auto d = parse_real(e.text)) numbers.push_back(*d);
      }
      if (numbers.size() == texts.size()) return ParamValue(numbers);
      return ParamValue(texts);
    }
    case ParamSource::Kind::table:
      if (auto t = guess_table(v, why)) return ParamValue(std::move(*t));
      return std::nullopt;
    case ParamSource::Kind::null: break;
  }
  if (why) *why = "expected a value, got " + shown(v);
  return std::nullopt;
}

// `m`, placed in `file` when it is a place in the file being read (origin "").
ParamMark in_file(ParamMark m, const std::string& file) {
  if (m.origin.empty() && m.line > 0) m.origin = file;
  return m;
}

bool is_input_path(PathKind k) {
  return k == PathKind::input_file || k == PathKind::input_dir || k == PathKind::input_path;
}

}  // namespace

// ---- ParamSource ----

ParamSource ParamSource::scalar(std::string text, ParamMark mark, std::string shown) {
  ParamSource s;
  s.kind = Kind::scalar;
  s.text = std::move(text);
  s.mark = std::move(mark);
  s.shown = std::move(shown);
  return s;
}

ParamSource ParamSource::list(std::vector<ParamSource> items, ParamMark mark) {
  ParamSource s = scalar({}, std::move(mark));
  s.kind = Kind::list;
  s.items = std::move(items);
  return s;
}

ParamSource ParamSource::table(std::vector<Entry> entries, ParamMark mark) {
  ParamSource s = scalar({}, std::move(mark));
  s.kind = Kind::table;
  s.entries = std::move(entries);
  return s;
}

ParamSource ParamSource::from_text(const std::string& raw, ParamMark mark) {
  const std::string t = trim(raw);
  if (t.size() >= 2 && t.front() == '[' && t.back() == ']') {
    std::vector<ParamSource> items;
    const std::string inner = trim(t.substr(1, t.size() - 2));
    if (!inner.empty()) {
      std::size_t at = 0;
      for (std::size_t comma; (comma = inner.find(',', at)) != std::string::npos; at = comma + 1)
        items.push_back(scalar(unquote(trim(inner.substr(at, comma - at))), mark));
      items.push_back(scalar(unquote(trim(inner.substr(at))), mark));
    }
    return list(std::move(items), mark);
  }
  if (t.size() >= 2 && t.front() == '{' && t.back() == '}') {   // "{a: 1, b: x}", as ParamSpec::format writes
    std::vector<Entry> entries;
    const std::string inner = trim(t.substr(1, t.size() - 2));
    std::size_t at = 0;
    while (at < inner.size()) {
      // An entry ends at the next ',' outside brackets.
      std::size_t end = at;
      for (int depth = 0; end < inner.size() && (depth > 0 || inner[end] != ','); ++end)
        depth += inner[end] == '[' || inner[end] == '{' ? 1 : inner[end] == ']' || inner[end] == '}' ? -1 : 0;
      const std::string entry = inner.substr(at, end - at);
      const std::size_t colon = entry.find(':');
      if (colon == std::string::npos) return scalar(t, mark);   // not a table: the text as it is
      entries.push_back(Entry{trim(entry.substr(0, colon)), mark, from_text(entry.substr(colon + 1), mark)});
      at = end + 1;
    }
    return table(std::move(entries), mark);
  }
  return scalar(unquote(t), mark);
}

std::string ParamSource::to_text() const {
  switch (kind) {
    case Kind::scalar: return text;
    case Kind::list: {
      std::string s = "[";
      for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i].to_text();
      return s + "]";
    }
    case Kind::table: {
      std::string s = "{";
      for (std::size_t i = 0; i < entries.size(); ++i)
        s += (i ? ", " : "") + entries[i].key + ": " + entries[i].value.to_text();
      return s + "}";
    }
    case Kind::null: return "";
  }
  return "";
}

std::string ParamProblem::str() const {
  std::string s = mark.origin;
  if (mark.line > 0) s += (s.empty() ? "" : ":") + std::to_string(mark.line) + ":" + std::to_string(mark.column);
  if (!s.empty()) s += ": ";
  return s + key + ": " + message;
}

// ---- conversion ----

std::optional<ParamValue> convert_param(const ParamSpec& spec, const ParamSource& v, std::string* error) {
  auto fail = [&](const std::string& what) -> std::optional<ParamValue> {
    if (error) *error = "expected " + what + ", got " + shown(v);
    return std::nullopt;
  };
  const bool scalar = v.kind == ParamSource::Kind::scalar;
  switch (spec.type()) {
    case ParamType::boolean:
      if (auto b = scalar ? parse_bool(v.text) : std::nullopt) return ParamValue(*b);
      return fail("true or false");
    case ParamType::integer:
      if (auto i = scalar ? parse_int(v.text) : std::nullopt) return ParamValue(*i);
      return fail("an integer");
    case ParamType::real:
      if (auto d = scalar ? parse_real(v.text) : std::nullopt) return ParamValue(*d);
      return fail("a number");
    case ParamType::string:
      if (!scalar) return fail("a string");
      return ParamValue(v.text);
    case ParamType::enumeration: {
      std::string names;
      for (const auto& c : spec.allowed()) names += (names.empty() ? "" : ", ") + c;
      if (!scalar) return fail("one of: " + names);
      return ParamValue(v.text);   // the names are checked with the choices
    }
    case ParamType::duration:
      if (auto d = scalar ? parse_duration(v.text) : std::nullopt) return ParamValue(*d);
      return fail("a duration with a unit (ns, us, ms, s, min, h), like 33ms, 0.5s or 2min");
    case ParamType::real_list: {
      if (v.kind != ParamSource::Kind::list) return fail("a list of numbers like [1, 2.5]");
      std::vector<double> out;
      for (const auto& e : v.items) {
        auto d = e.kind == ParamSource::Kind::scalar ? parse_real(e.text) : std::nullopt;
        if (!d) return fail("a list of numbers like [1, 2.5]");
        out.push_back(*d);
      }
      return ParamValue(out);
    }
    case ParamType::string_list: {
      if (v.kind != ParamSource::Kind::list) return fail("a list of strings");
      std::vector<std::string> out;
      for (const auto& e : v.items) {
        if (e.kind != ParamSource::Kind::scalar) return fail("a list of strings");
        out.push_back(e.text);
      }
      return ParamValue(out);
    }
    case ParamType::table: {
      if (v.kind != ParamSource::Kind::table) return fail("a map of key: value");
      std::string why;
      if (auto t = guess_table(v, &why)) return ParamValue(std::move(*t));
      if (error) *error = why;
      return std::nullopt;
    }
  }
  return fail(to_string(spec.type()));
}

// ---- ParamBinder ----

ParamBinder::ParamBinder(const Spec& spec, BindOptions options) : spec_(spec), options_(std::move(options)) {}

namespace {
// Sets `key` in the binder's list of given values: a later value of a key replaces it.
template <class Given>
void put(std::vector<std::pair<std::string, Given>>& given, const std::string& key, Given g) {
  for (auto& [k, old] : given)
    if (k == key) {
      old = std::move(g);
      return;
    }
  given.emplace_back(key, std::move(g));
}
}  // namespace

ParamBinder& ParamBinder::set(const std::string& key, ParamSource value, ParamMark key_mark) {
  Given g;
  g.source = std::move(value);
  g.key_mark = std::move(key_mark);
  put(given_, key, std::move(g));
  return *this;
}

ParamBinder& ParamBinder::set(const std::string& key, ParamValue value, ParamMark mark) {
  Given g;
  g.typed = std::move(value);
  g.key_mark = std::move(mark);
  put(given_, key, std::move(g));
  return *this;
}

BindResult ParamBinder::bind() const {
  BindResult r;
  std::vector<std::string> names;
  for (const auto& p : spec_.params()) names.push_back(p.name());
  const std::string of = options_.owner.empty() ? std::string() : " of " + options_.owner;
  auto text_of = [](const Given& g) { return g.source ? g.source->to_text() : ParamSpec::format(*g.typed); };
  // A value's own place, or its key's when the value has none.
  auto place = [](const Given& g) { return g.source && g.source->mark.known() ? g.source->mark : g.key_mark; };
  auto problem = [&](ParamMark mark, const std::string& key, std::string value, std::string message) {
    r.problems.push_back(ParamProblem{std::move(mark), key, std::move(value), std::move(message)});
    r.failed.insert(key);
  };

  for (const auto& [key, g] : given_) {
    r.marks[key] = g.key_mark;
    if (spec_.find_param(key)) continue;
    const std::string near = closest_name(key, names);
    problem(g.key_mark, key, text_of(g),
            "unknown parameter '" + key + "'" + of + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                "; parameters: " + join(names));
  }

  auto given = [&](const std::string& key) -> const Given* {
    for (const auto& [k, g] : given_)
      if (k == key) return &g;
    return nullptr;
  };

  for (const auto& p : spec_.params()) {
    const Given* g = given(p.name());
    if (!g) {
      if (p.default_value()) r.values[p.name()] = *p.default_value();
      else problem({}, p.name(), "", "required parameter is missing (" + p.doc() + ")");
      continue;
    }
    const ParamMark at = place(*g);
    const std::string text = text_of(*g);
    std::string err;
    std::optional<ParamValue> v;
    if (g->source) {
      v = convert_param(p, *g->source, &err);
      if (v && is_input_path(p.path_kind()) && options_.resolve_path)
        if (auto* s = std::get_if<std::string>(&*v)) {
          auto resolved = options_.resolve_path(*s, &err);
          if (!resolved) v.reset();
          else *s = *resolved;
        }
    } else {
      v = p.coerce(*g->typed);
      if (!v) err = "expected a " + std::string(to_string(p.type())) + ", got " + text;
    }
    if (!v) {
      problem(at, p.name(), text, err);
      continue;
    }
    if (std::string e = p.check(*v); !e.empty()) {
      problem(at, p.name(), text, e);
      continue;
    }
    if (std::string e = path_problem(p, *v); !e.empty()) {
      problem(at, p.name(), text, e);
      continue;
    }
    if (!p.plugin_role().empty() && options_.plugins) {
      const std::string& kind = std::get<std::string>(*v);
      std::string why;
      const auto role = options_.plugins->role_of(kind, &why);
      if (!role) {
        problem(at, p.name(), text, why);
        continue;
      }
      if (!role->empty() && *role != p.plugin_role()) {
        problem(at, p.name(), text, "plugin '" + kind + "' has role " + *role + ", expected " + p.plugin_role());
        continue;
      }
    }
    r.values[p.name()] = *v;
  }

  // Nested parameter tables: bound against the nested plugin's own spec, by this binder.
  if (!options_.plugins) return r;
  for (const auto& p : spec_.params()) {
    if (p.params_of().empty() || r.failed.count(p.name()) || r.failed.count(p.params_of())) continue;
    auto kit = r.values.find(p.params_of());
    if (kit == r.values.end() || !std::holds_alternative<std::string>(kit->second)) continue;
    const std::string kind = std::get<std::string>(kit->second);
    std::string why;
    if (kind.empty() || !options_.plugins->role_of(kind, &why)) continue;
    auto probe = options_.plugins->probe(kind);
    if (!probe) continue;
    BindOptions nested_options = options_;
    nested_options.owner = kind;
    ParamBinder nested(probe->spec(), nested_options);
    const Given* g = given(p.name());
    const ParamMark table_at = g ? place(*g) : ParamMark{};
    // Each given key and where its value was written.
    std::vector<std::pair<std::string, ParamMark>> keys;
    if (g && g->source) {
      for (const auto& e : g->source->entries) {
        nested.set(e.key, e.value, e.key_mark);
        keys.emplace_back(e.key, e.value.mark.known() ? e.value.mark : e.key_mark);
      }
    } else if (g && g->typed) {
      for (const auto& e : std::get<ParamTable>(*g->typed)) {
        const ParamMark at = e.mark.known() ? e.mark : table_at;
        nested.set(e.key, e.value, at);
        keys.emplace_back(e.key, at);
      }
    }
    BindResult nr = nested.bind();
    for (auto& e : nr.problems) {
      if (!e.mark.known()) e.mark = table_at.known() ? table_at : r.marks[p.name()];
      e.key = p.name() + "." + e.key;
      r.problems.push_back(std::move(e));
    }
    if (!nr.ok()) {
      r.failed.insert(p.name());
      r.values.erase(p.name());
      continue;
    }
    // The nested node gets the resolved values (typed, absolute paths) of what was given, each
    // with its place in the file, for the host that binds them again (NodeHost::create_node).
    ParamTable table;
    for (const auto& [k, at] : keys) table.set(k, nr.values.at(k), in_file(at, options_.file));
    r.values[p.name()] = table;
  }
  return r;
}

void bind_table(NodeInstance& inst, const std::string& kind, const ParamTable& table, const std::string& who,
                const NestedPlugins* plugins) {
  BindOptions options;
  options.owner = kind;
  options.plugins = plugins;
  ParamBinder b(inst.spec(), options);
  for (const auto& e : table) b.set(e.key, e.value, e.mark);
  const auto problems = inst.assign(b.bind());
  if (problems.empty()) return;
  std::string msg = who + " (" + kind + "): invalid parameters:";
  for (const auto& e : problems) msg += "\n  " + e.str();
  throw InvalidInput(msg);
}

}  // namespace perspecta
