// Parameters a node declares: type, default, description, range, choices, files.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace perspecta {

// Where a value was written: line and column (1-based; 0 = unknown) in `origin`. Inside the
// file being read `origin` is "" (the reader names the file) or the file itself, once a value
// leaves the reader (the values of a nested table, ParamTable). Values from elsewhere have
// another origin, such as "--set cam.size=[1]", and no line.
struct ParamMark {
  std::string origin;
  int line = 0, column = 0;
  bool known() const { return line > 0 || !origin.empty(); }
};

struct ParamTableEntry;

// The parameters of a nested node (ParamSpec::nested_params): a typed, recursive value, each
// entry with the mark of where it was written, so the nested node is bound from the values
// themselves (never from text) and its problems are located at their own lines. Keys are
// unique and kept in order; equality compares keys and values, not marks.
class ParamTable {
 public:
  ParamTable() = default;
  //   ParamTable{{"forest", path}, {"head_threshold", std::int64_t{1}}}
  ParamTable(std::initializer_list<ParamTableEntry> entries);

  // Sets (or replaces) `key` to a ParamValue or anything one is made of (ints become integers).
  template <class V>
  ParamTable& set(const std::string& key, V&& value, ParamMark mark = {});
  const ParamTableEntry* find(const std::string& key) const;
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  std::vector<ParamTableEntry>::const_iterator begin() const;
  std::vector<ParamTableEntry>::const_iterator end() const;
  bool operator==(const ParamTable& o) const;
  bool operator!=(const ParamTable& o) const { return !(*this == o); }

 private:
  std::vector<ParamTableEntry> entries_;   // sorted by key
};

// Durations are held in nanoseconds whatever the member's unit (written "33ms", "0.5s", "2min").
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::string>, ParamTable, std::chrono::nanoseconds>;

struct ParamTableEntry {
  ParamTableEntry(std::string k, ParamValue v, ParamMark m = {})
      : key(std::move(k)), value(std::move(v)), mark(std::move(m)) {}
  std::string key;
  ParamValue value;
  ParamMark mark;
};

namespace detail {
void table_put(std::vector<ParamTableEntry>& entries, ParamTableEntry e);
}

template <class V>
ParamTable& ParamTable::set(const std::string& key, V&& value, ParamMark mark) {
  using U = std::decay_t<V>;
  if constexpr (std::is_integral_v<U> && !std::is_same_v<U, bool>)
    detail::table_put(entries_, ParamTableEntry{key, ParamValue(std::int64_t(value)), std::move(mark)});
  else if constexpr (std::is_same_v<U, const char*> || std::is_same_v<U, char*>)
    detail::table_put(entries_, ParamTableEntry{key, ParamValue(std::string(value)), std::move(mark)});
  else
    detail::table_put(entries_, ParamTableEntry{key, ParamValue(std::forward<V>(value)), std::move(mark)});
  return *this;
}

// enumeration: a name of a C++ enum's value (Spec::param with a names table), held as the name;
// duration: a std::chrono::duration member, written with a unit.
enum class ParamType { boolean, integer, real, string, real_list, string_list, table, enumeration, duration };
const char* to_string(ParamType t);

// What a string parameter names on disk; the host checks it before running.
enum class PathKind { none, input_file, input_dir, input_path, output_path };

class ParamSpec {
 public:
  ParamSpec(std::string name, ParamType type, std::string doc);

  // Fluent refinements.
  ParamSpec& range(double lo, double hi);        // inclusive; integers, reals, each list element
  ParamSpec& range(std::chrono::nanoseconds lo, std::chrono::nanoseconds hi);   // durations: range(33ms, 1s)
  ParamSpec& choices(std::vector<std::string> c);
  ParamSpec& required();                          // no default: the config must give it
  ParamSpec& input_file();                        // must be a readable file
  ParamSpec& input_dir();                         // must be a readable folder
  ParamSpec& input_path();                        // file or folder
  ParamSpec& output_path();                       // parent folder must be writable
  ParamSpec& size(std::size_t n);                 // lists: exact length
  ParamSpec& size_or_empty(std::size_t n);        // lists: exact length, or empty (= not given)
  ParamSpec& nested_node(std::string role);       // string names a plugin of this role
  ParamSpec& nested_params(std::string kind_param);  // table: params of the plugin named by kind_param
  // String lists: each entry names one more optional input port of the node, of any message
  // type, added after the ports declared in setup when the parameters are bound (sink.json's
  // `ports`). Entries must be port names (letters, digits, '_', not starting with a digit),
  // each once, and not a declared input.
  ParamSpec& input_ports();

  const std::string& name() const { return name_; }
  ParamType type() const { return type_; }
  const std::string& doc() const { return doc_; }
  const std::optional<ParamValue>& default_value() const { return default_; }
  bool is_required() const { return required_; }
  std::optional<double> min() const { return min_; }
  std::optional<double> max() const { return max_; }
  const std::vector<std::string>& allowed() const { return choices_; }
  PathKind path_kind() const { return path_; }
  std::optional<std::size_t> list_size() const { return size_; }
  bool list_may_be_empty() const { return size_or_empty_; }
  const std::string& plugin_role() const { return plugin_role_; }
  const std::string& params_of() const { return params_of_; }
  bool names_input_ports() const { return input_ports_; }

  // Checks a value (type already converted): range, choices, size. Returns the
  // problem in words ("12 is above the maximum 10") or an empty string.
  std::string check(const ParamValue& v) const;
  // Converts a value of a compatible type (integer for a real) or returns nullopt.
  std::optional<ParamValue> coerce(const ParamValue& v) const;
  // Writes the value into the node's member.
  void assign(const ParamValue& v) const;
  // Human-readable value, e.g. for describe and run.json.
  static std::string format(const ParamValue& v);

  // Internal: set by Spec::param.
  template <class T>
  void bind(T* target, ParamValue def) {
    target_ = target;
    default_ = std::move(def);
  }
  // Internal (Spec::param of enums, durations, fixed-size vectors, intrinsics): the member is
  // written by `setter` from the checked value; `extra_check` refuses values the declared
  // type cannot hold (returns the problem in words or "").
  void bind_with(std::function<void(const ParamValue&)> setter, ParamValue def,
                 std::function<std::string(const ParamValue&)> extra_check = {}) {
    setter_ = std::move(setter);
    extra_check_ = std::move(extra_check);
    default_ = std::move(def);
  }

 private:
  std::string check_declared(const ParamValue& v) const;   // range, choices, size, ports
  using Target = std::variant<std::monostate, bool*, int*, std::int64_t*, double*, std::string*,
                              std::vector<double>*, std::vector<std::string>*, ParamTable*>;
  std::string name_;
  ParamType type_;
  std::string doc_;
  std::optional<ParamValue> default_;
  bool required_ = false;
  std::optional<double> min_, max_;
  std::vector<std::string> choices_;
  PathKind path_ = PathKind::none;
  std::optional<std::size_t> size_;
  bool size_or_empty_ = false;
  std::string plugin_role_;
  std::string params_of_;
  Target target_;
  bool input_ports_ = false;
  std::function<void(const ParamValue&)> setter_;
  std::function<std::string(const ParamValue&)> extra_check_;
};

// "33ms", "0.5s", "2min", "1h", "250us", "10ns" (a number, optional spaces, a unit) to
// nanoseconds (rounded); nullopt when the text is not a duration with one of those units.
std::optional<std::chrono::nanoseconds> parse_duration(const std::string& text);
// The shortest exact text of a duration in the largest unit that holds it whole: "33ms", "2min".
std::string format_duration(std::chrono::nanoseconds d);

// Parses text (a value of a ParamTable, a --set override) as the declared type:
// "true"/"false", integers, reals, "[1, 2, 3]" lists. Returns nullopt and sets `error`.
std::optional<ParamValue> parse_param_text(const ParamSpec& spec, const std::string& text, std::string* error);

}  // namespace perspecta
