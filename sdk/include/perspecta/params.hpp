// Parameters a node declares: type, default, description, range, choices, files.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace perspecta {

using ParamTable = std::map<std::string, std::string>;
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                                std::vector<std::string>, ParamTable>;

enum class ParamType { boolean, integer, real, string, real_list, string_list, table };
const char* to_string(ParamType t);

// What a string parameter names on disk; the host checks it before running.
enum class PathKind { none, input_file, input_dir, input_path, output_path };

class ParamSpec {
 public:
  ParamSpec(std::string name, ParamType type, std::string doc);

  // Fluent refinements.
  ParamSpec& range(double lo, double hi);        // inclusive; integers, reals, each list element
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

 private:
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
  bool input_ports_ = false;   // last: the members before it keep their places
};

// Parses text (a value of a ParamTable, a --set override) as the declared type:
// "true"/"false", integers, reals, "[1, 2, 3]" lists. Returns nullopt and sets `error`.
std::optional<ParamValue> parse_param_text(const ParamSpec& spec, const std::string& text, std::string* error);

}  // namespace perspecta
