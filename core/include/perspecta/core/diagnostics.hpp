// Errors found while loading and validating a graph, each with its place in the file.
#pragma once

#include <string>
#include <vector>

#include "perspecta/errors.hpp"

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

// Closest candidate by edit distance, or "" when none is close enough. Bounded work:
// words longer than kMaxSuggestedBytes get no suggestion, and at most
// kMaxSuggestionCandidates candidates are compared.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
// Up to `n` candidates nearest to `word` by edit distance, nearest first (same bounds).
std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& candidates,
                                       std::size_t n);

inline constexpr std::size_t kMaxSuggestedBytes = 256;
inline constexpr std::size_t kMaxSuggestionCandidates = 1000;

}  // namespace perspecta::core
