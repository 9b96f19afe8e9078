#include "perspecta/params.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "perspecta/errors.hpp"
#include "perspecta/param_binder.hpp"

namespace perspecta {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "boolean";
    case ParamType::integer: return "integer";
    case ParamType::real: return "number";
    case ParamType::string: return "string";
    case ParamType::real_list: return "list of numbers";
    case ParamType::string_list: return "list of strings";
    case ParamType::table: return "table";
    case ParamType::enumeration: return "enum";
    case ParamType::duration: return "duration";
  }
  return "?";
}

// ---- ParamTable ----

ParamTable::ParamTable(std::initializer_list<ParamTableEntry> entries) {
  for (const auto& e : entries) detail::table_put(entries_, e);
}

void detail::table_put(std::vector<ParamTableEntry>& entries, ParamTableEntry e) {
  auto it = std::lower_bound(entries.begin(), entries.end(), e.key,
                             [](const ParamTableEntry& a, const std::string& k) { return a.key < k; });
  if (it != entries.end() && it->key == e.key) *it = std::move(e);
  else entries.insert(it, std::move(e));
}

const ParamTableEntry* ParamTable::find(const std::string& key) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                             [](const ParamTableEntry& a, const std::string& k) { return a.key < k; });
  return it != entries_.end() && it->key == key ? &*it : nullptr;
}

std::vector<ParamTableEntry>::const_iterator ParamTable::begin() const { return entries_.begin(); }
std::vector<ParamTableEntry>::const_iterator ParamTable::end() const { return entries_.end(); }

bool ParamTable::operator==(const ParamTable& o) const {
  if (entries_.size() != o.entries_.size()) return false;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].key != o.entries_[i].key || !(entries_[i].value == o.entries_[i].value)) return false;
  return true;
}

// ---- ParamSpec ----

ParamSpec::ParamSpec(std::string name, ParamType type, std::string doc)
    : name_(std::move(name)), type_(type), doc_(std::move(doc)) {}

ParamSpec& ParamSpec::range(double lo, double hi) {
  min_ = lo;
  max_ = hi;
  return *this;
}
ParamSpec& ParamSpec::range(std::chrono::nanoseconds lo, std::chrono::nanoseconds hi) {
  min_ = double(lo.count());
  max_ = double(hi.count());
  return *this;
}
ParamSpec& ParamSpec::choices(std::vector<std::string> c) {
  choices_ = std::move(c);
  return *this;
}
ParamSpec& ParamSpec::required() {
  required_ = true;
  default_.reset();
  return *this;
}
ParamSpec& ParamSpec::input_file() { path_ = PathKind::input_file; return *this; }
ParamSpec& ParamSpec::input_dir() { path_ = PathKind::input_dir; return *this; }
ParamSpec& ParamSpec::input_path() { path_ = PathKind::input_path; return *this; }
ParamSpec& ParamSpec::output_path() { path_ = PathKind::output_path; return *this; }
ParamSpec& ParamSpec::size(std::size_t n) { size_ = n; return *this; }
ParamSpec& ParamSpec::size_or_empty(std::size_t n) {
  size_ = n;
  size_or_empty_ = true;
  return *this;
}
ParamSpec& ParamSpec::nested_node(std::string role) { plugin_role_ = std::move(role); return *this; }
ParamSpec& ParamSpec::nested_params(std::string kind_param) { params_of_ = std::move(kind_param); return *this; }
ParamSpec& ParamSpec::input_ports() {
  if (type_ != ParamType::string_list)
    throw RuntimeFailure("parameter '" + name_ + "': input_ports() needs a string list, not a " + to_string(type_));
  input_ports_ = true;
  return *this;
}

namespace {

// A port name: letters, digits and '_', not empty, not starting with a digit.
bool is_port_name(const std::string& name) {
  return !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
         std::all_of(name.begin(), name.end(),
                     [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; });
}

std::string fmt_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

std::string check_number(const ParamSpec& s, double v) {
  if (!std::isfinite(v)) return fmt_number(v) + " is not a finite number";
  if (s.min() && v < *s.min())
    return fmt_number(v) + " is below the minimum " + fmt_number(*s.min()) + " (range " + fmt_number(*s.min()) +
           " .. " + fmt_number(*s.max()) + ")";
  if (s.max() && v > *s.max())
    return fmt_number(v) + " is above the maximum " + fmt_number(*s.max()) + " (range " + fmt_number(*s.min()) +
           " .. " + fmt_number(*s.max()) + ")";
  return {};
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

// A duration against a range in nanoseconds (ParamSpec::range of durations), in words of durations.
std::string check_duration(const ParamSpec& s, std::chrono::nanoseconds d) {
  const auto as = [](double ns) { return format_duration(std::chrono::nanoseconds(std::int64_t(ns))); };
  const std::string range = s.min() && s.max() ? " (range " + as(*s.min()) + " .. " + as(*s.max()) + ")" : "";
  if (s.min() && double(d.count()) < *s.min()) return format_duration(d) + " is below the minimum " + as(*s.min()) + range;
  if (s.max() && double(d.count()) > *s.max()) return format_duration(d) + " is above the maximum " + as(*s.max()) + range;
  return {};
}

struct DurationUnit {
  const char* name;
  std::int64_t ns;
};
// Largest first (format_duration picks the first that holds a duration whole).
constexpr DurationUnit kDurationUnits[] = {{"h", 3600'000'000'000}, {"min", 60'000'000'000}, {"s", 1'000'000'000},
                                           {"ms", 1'000'000},       {"us", 1'000},           {"ns", 1}};

}  // namespace

std::optional<std::chrono::nanoseconds> parse_duration(const std::string& text) {
  std::size_t unit_at = text.size();
  while (unit_at > 0 && std::isalpha(static_cast<unsigned char>(text[unit_at - 1]))) --unit_at;
  const std::string unit = text.substr(unit_at);
  std::string number = text.substr(0, unit_at);
  while (!number.empty() && number.back() == ' ') number.pop_back();
  if (number.empty() || unit.empty() || std::isspace(static_cast<unsigned char>(number[0]))) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(number.c_str(), &end);
  if (!end || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  for (const auto& u : kDurationUnits)
    if (unit == u.name) {
      const double ns = std::round(x * double(u.ns));
      if (std::fabs(ns) > 9.2e18) return std::nullopt;
      return std::chrono::nanoseconds(std::int64_t(ns));
    }
  return std::nullopt;
}

std::string format_duration(std::chrono::nanoseconds d) {
  const std::int64_t ns = d.count();
  for (const auto& u : kDurationUnits)
    if (ns % u.ns == 0) return std::to_string(ns / u.ns) + u.name;
  return std::to_string(ns) + "ns";
}

std::optional<ParamValue> ParamSpec::coerce(const ParamValue& v) const {
  switch (type_) {
    case ParamType::boolean:
      if (std::holds_alternative<bool>(v)) return v;
      return std::nullopt;
    case ParamType::integer:
      if (std::holds_alternative<std::int64_t>(v)) return v;
      if (auto d = std::get_if<double>(&v); d && std::floor(*d) == *d && std::fabs(*d) < 9e15)
        return ParamValue(std::int64_t(*d));
      return std::nullopt;
    case ParamType::real:
      if (std::holds_alternative<double>(v)) return v;
      if (auto i = std::get_if<std::int64_t>(&v)) return ParamValue(double(*i));
      return std::nullopt;
    case ParamType::string:
      if (std::holds_alternative<std::string>(v)) return v;
      return std::nullopt;
    case ParamType::real_list:
      if (std::holds_alternative<std::vector<double>>(v)) return v;
      if (auto l = std::get_if<std::vector<std::string>>(&v); l && l->empty()) return ParamValue(std::vector<double>{});
      return std::nullopt;
    case ParamType::string_list:
      if (std::holds_alternative<std::vector<std::string>>(v)) return v;
      if (auto l = std::get_if<std::vector<double>>(&v); l && l->empty()) return ParamValue(std::vector<std::string>{});
      return std::nullopt;
    case ParamType::table:
      if (std::holds_alternative<ParamTable>(v)) return v;
      return std::nullopt;
    case ParamType::enumeration:
      if (std::holds_alternative<std::string>(v)) return v;
      return std::nullopt;
    case ParamType::duration:
      if (std::holds_alternative<std::chrono::nanoseconds>(v)) return v;
      return std::nullopt;
  }
  return std::nullopt;
}

std::string ParamSpec::check(const ParamValue& v) const {
  if (std::string e = check_declared(v); !e.empty() || !extra_check_) return e;
  return extra_check_(v);
}

std::string ParamSpec::check_declared(const ParamValue& v) const {
  if (auto d = std::get_if<std::chrono::nanoseconds>(&v)) return check_duration(*this, *d);
  if (auto i = std::get_if<std::int64_t>(&v)) return check_number(*this, double(*i));
  if (auto d = std::get_if<double>(&v)) return check_number(*this, *d);
  if (auto s = std::get_if<std::string>(&v)) {
    if (!choices_.empty()) {
      for (const auto& c : choices_)
        if (c == *s) return {};
      return "'" + *s + "' is not one of: " + join(choices_);
    }
    return {};
  }
  if (auto l = std::get_if<std::vector<double>>(&v)) {
    if (size_ && l->size() != *size_ && !(size_or_empty_ && l->empty()))
      return "expected a list of " + std::to_string(*size_) + " numbers" + (size_or_empty_ ? " (or [])" : "") +
             ", got " + std::to_string(l->size());
    for (std::size_t k = 0; k < l->size(); ++k)
      if (auto e = check_number(*this, (*l)[k]); !e.empty()) return "element " + std::to_string(k) + ": " + e;
    return {};
  }
  if (auto l = std::get_if<std::vector<std::string>>(&v)) {
    if (size_ && l->size() != *size_ && !(size_or_empty_ && l->empty()))
      return "expected a list of " + std::to_string(*size_) + " strings" + (size_or_empty_ ? " (or [])" : "") +
             ", got " + std::to_string(l->size());
    if (!choices_.empty())
      for (const auto& s : *l) {
        bool ok = false;
        for (const auto& c : choices_) ok = ok || c == s;
        if (!ok) return "'" + s + "' is not one of: " + join(choices_);
      }
    if (input_ports_)
      for (std::size_t k = 0; k < l->size(); ++k) {
        const std::string& port = (*l)[k];
        if (!is_port_name(port))
          return "element " + std::to_string(k) + ": '" + port +
                 "' is not a port name (letters, digits and '_', not starting with a digit)";
        if (std::find(l->begin(), l->begin() + std::ptrdiff_t(k), port) != l->begin() + std::ptrdiff_t(k))
          return "element " + std::to_string(k) + ": the port '" + port + "' is named twice";
      }
    return {};
  }
  return {};
}

void ParamSpec::assign(const ParamValue& value) const {
  auto v = coerce(value);
  if (!v) throw InvalidInput("parameter '" + name_ + "': expected a " + to_string(type_) + ", got " + format(value));
  if (setter_) {
    setter_(*v);
    return;
  }
  std::visit(
      [&](auto target) {
        using P = decltype(target);
        if constexpr (std::is_same_v<P, std::monostate>) {
        } else if constexpr (std::is_same_v<P, bool*>) {
          *target = std::get<bool>(*v);
        } else if constexpr (std::is_same_v<P, int*>) {
          *target = int(std::get<std::int64_t>(*v));
        } else if constexpr (std::is_same_v<P, std::int64_t*>) {
          *target = std::get<std::int64_t>(*v);
        } else if constexpr (std::is_same_v<P, double*>) {
          *target = std::get<double>(*v);
        } else if constexpr (std::is_same_v<P, std::string*>) {
          *target = std::get<std::string>(*v);
        } else if constexpr (std::is_same_v<P, std::vector<double>*>) {
          *target = std::get<std::vector<double>>(*v);
        } else if constexpr (std::is_same_v<P, std::vector<std::string>*>) {
          *target = std::get<std::vector<std::string>>(*v);
        } else if constexpr (std::is_same_v<P, ParamTable*>) {
          *target = std::get<ParamTable>(*v);
        }
      },
      target_);
}

std::string ParamSpec::format(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          return fmt_number(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return x;
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::string s = "[";
          for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + fmt_number(x[i]);
          return s + "]";
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          return "[" + join(x) + "]";
        } else if constexpr (std::is_same_v<T, std::chrono::nanoseconds>) {
          return format_duration(x);
        } else {
          std::string s = "{";
          bool first = true;
          for (const auto& e : x) {
            s += (first ? "" : ", ") + e.key + ": " + format(e.value);
            first = false;
          }
          return s + "}";
        }
      },
      v);
}

// The text of a --set value or a table entry: read as ParamBinder reads written text.
std::optional<ParamValue> parse_param_text(const ParamSpec& spec, const std::string& text, std::string* error) {
  return convert_param(spec, ParamSource::from_text(text), error);
}

}  // namespace perspecta
