// Errors found while loading and validating a graph, each with its place in the file.
#pragma once

#include <string>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/names.hpp"

namespace perspecta::core {

struct Diagnostic {
  std::string file;
  int line = 0;     // 1-based, 0 = unknown
  int column = 0;   // 1-based
  std::string path; // key path, e.g. nodes.heads.params.theta_deg
  std::string message;
  std::string variant{};  // the variant whose graph has the problem ("" for the base graph)

  // "file:line:column: variant 'v': key.path: message"
  std::string str() const;
};

// Thrown with every problem a validation pass found.
struct ConfigErrors : InvalidInput {
  explicit ConfigErrors(std::vector<Diagnostic> d);
  std::vector<Diagnostic> diagnostics;
};

// Suggestions for misspelt names live in the SDK (perspecta/names.hpp), shared with the
// parameter binder.
using perspecta::closest_name;
using perspecta::kMaxSuggestedBytes;
using perspecta::kMaxSuggestionCandidates;
using perspecta::nearest_names;

}  // namespace perspecta::core
