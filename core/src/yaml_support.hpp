// Helpers the YAML-reading files of the runtime share: marks as 1-based places, what a
// node is in words, and a collector of located diagnostics.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "perspecta/core/diagnostics.hpp"
#include "perspecta/core/graph.hpp"

namespace perspecta::core::detail {

// A node's place in its file; {} for nodes the loader made (no mark).
inline Where where(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

// "a map", "a list", "'value'", "nothing".
std::string node_kind(const YAML::Node& n);
// " (did you mean 'x'?)" or "".
std::string suggest(const std::string& word, const std::vector<std::string>& candidates);
// "a, b, c" or "none".
std::string list(const std::vector<std::string>& v);

struct Collector {
  std::string file;
  std::string variant;   // names the variant in every diagnostic ("" for the base graph)
  std::vector<Diagnostic> out;

  void add(Where w, std::string path, std::string message);
  void add(const YAML::Node& n, std::string path, std::string message) { add(where(n), std::move(path), std::move(message)); }
  // In file order (what a user reads top to bottom); throws ConfigErrors when any.
  void throw_if_any();
};

}  // namespace perspecta::core::detail
