// One path from a written parameter value to a node's member (DESIGN.md §2): the graph
// loader (YAML and --set), nested nodes (ParamSpec::nested_params) and the test harness
// all bind through ParamBinder, so a value is converted, checked and reported the same way
// wherever it comes from.
//
//   ParamBinder b(inst.spec(), {"test.add"});
//   b.set("offset", ParamSource::scalar("abc", {"", 10, 15}, "'abc'"));
//   BindResult r = b.bind();         // r.problems[0].str(): "10:15: offset: expected a number, got 'abc'"
//   inst.assign(r);                  // assigns what bound; adds ports named by parameters
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/params.hpp"
#include "perspecta/spec.hpp"

namespace perspecta {

class NodeInstance;

// A parameter value as written, before it has a type: a scalar's text, a list or a table
// (YAML's scalars, sequences and maps; or a --set text), every part with its mark.
struct ParamSource {
  enum class Kind { null, scalar, list, table };
  struct Entry;

  Kind kind = Kind::null;
  std::string text;               // scalar
  std::vector<ParamSource> items; // list
  std::vector<Entry> entries;     // table, in written order
  ParamMark mark;
  std::string shown;              // the value in words for messages: "'abc'", "a list", "nothing"

  static ParamSource scalar(std::string text, ParamMark mark = {}, std::string shown = {});
  static ParamSource list(std::vector<ParamSource> items, ParamMark mark = {});
  static ParamSource table(std::vector<Entry> entries, ParamMark mark = {});
  // A --set or nested-table text: "[a, b]" is a list of scalars, anything else one scalar
  // (surrounding quotes removed); every part gets `mark`.
  static ParamSource from_text(const std::string& text, ParamMark mark = {});
  // The value as written, as text ("[1, 2]", "{a: 1}").
  std::string to_text() const;
};

struct ParamSource::Entry {
  std::string key;
  ParamMark key_mark;
  ParamSource value;
};

// One problem with one parameter, located.
struct ParamProblem {
  ParamMark mark;          // where the value (or, when it has no place, its key) was written
  std::string key;         // "theta_deg"; "inner_params.forest" inside a nested table
  std::string value;       // the value as written ("" when it is missing)
  std::string message;     // what is wrong and what was expected
  // "origin:line:column: key: message", without the parts that are unknown.
  std::string str() const;
};

// What the host knows about other plugins, for parameters naming one (ParamSpec::nested_node)
// and for the parameter tables of such a plugin (ParamSpec::nested_params).
class NestedPlugins {
 public:
  virtual ~NestedPlugins() = default;
  // The role of `kind` ("" when the host does not know roles), or nullopt with `why` saying
  // what is wrong (unknown kind, nearest kinds).
  virtual std::optional<std::string> role_of(const std::string& kind, std::string* why) const = 0;
  // A fresh node of `kind` whose spec the nested table is bound against (null if unknown).
  virtual std::unique_ptr<NodeInstance> probe(const std::string& kind) const = 0;
};

struct BindOptions {
  std::string owner;   // the plugin kind, for messages ("unknown parameter 'x' of test.add")
  // Input file/folder parameters: expands variables and makes relative paths absolute;
  // returns nullopt and sets the error for a value it refuses. Unset: paths stay as given.
  std::function<std::optional<std::string>(const std::string& path, std::string* error)> resolve_path;
  // Checks nested plugin kinds and binds nested tables; unset: they are taken as given.
  const NestedPlugins* plugins = nullptr;
  // The file being read: the values of a bound nested table carry it in their marks (origin),
  // so a problem the nested node's host finds later (NodeHost::create_node) names file:line:col.
  std::string file;
};

struct BindResult {
  std::map<std::string, ParamValue> values;   // every parameter that bound (given or default)
  std::vector<ParamProblem> problems;         // in the order of the spec's parameters
  std::set<std::string> failed;               // top-level keys with a problem
  std::map<std::string, ParamMark> marks;     // where each given key was written
  bool ok() const { return problems.empty(); }
};

class ParamBinder {
 public:
  explicit ParamBinder(const Spec& spec, BindOptions options = {});

  // A value as written (YAML, --set). `key_mark` locates unknown keys and values without a place.
  ParamBinder& set(const std::string& key, ParamSource value, ParamMark key_mark = {});
  // A value that already has a type (the harness, a nested table): only coerced and checked.
  ParamBinder& set(const std::string& key, ParamValue value, ParamMark mark = {});

  // Converts and checks every given value, takes defaults for the rest, and reports
  // every problem: unknown keys, types, range, choices, size, required, paths, nested
  // plugins and their tables. Values that bind are in the result even when others fail.
  BindResult bind() const;

 private:
  struct Given {
    std::optional<ParamSource> source;
    std::optional<ParamValue> typed;
    ParamMark key_mark;
  };
  const Spec& spec_;
  BindOptions options_;
  std::vector<std::pair<std::string, Given>> given_;   // in order; a later set of a key replaces it
};

// Converts a written value to the spec's type. Returns nullopt and sets `error` to what was
// expected ("expected an integer, got '2.5'").
std::optional<ParamValue> convert_param(const ParamSpec& spec, const ParamSource& value, std::string* error);

// Binds a nested node's table (NodeHost::create_node) through ParamBinder, from its typed
// values; throws InvalidInput naming `who` and listing every problem, each at its value's mark.
void bind_table(NodeInstance& inst, const std::string& kind, const ParamTable& table, const std::string& who,
                const NestedPlugins* plugins = nullptr);

}  // namespace perspecta
