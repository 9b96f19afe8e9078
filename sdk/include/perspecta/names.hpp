// Suggestions for a misspelt name (a parameter, a plugin kind, a port): the nearest
// candidates by edit distance. Used by the SDK's parameter binder and by the runtime.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace perspecta {

// Closest candidate by edit distance, or "" when none is close enough. Bounded work:
// words longer than kMaxSuggestedBytes get no suggestion, and at most
// kMaxSuggestionCandidates candidates are compared.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
// Up to `n` candidates nearest to `word` by edit distance, nearest first (same bounds).
std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& candidates,
                                       std::size_t n);

inline constexpr std::size_t kMaxSuggestedBytes = 256;
inline constexpr std::size_t kMaxSuggestionCandidates = 1000;

}  // namespace perspecta
