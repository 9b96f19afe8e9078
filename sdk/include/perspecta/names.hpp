// "Did you mean ...?": the candidates nearest to a misspelt word (a key, a plugin kind, a
// port), by edit distance. Shared by the SDK's parameter binder, the host's config checks and plugins that read their own
// files (the synthetic world's scenes).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace perspecta {

// Bounded work: words longer than kMaxSuggestedBytes get no suggestion, and at most
// kMaxSuggestionCandidates candidates are compared.
inline constexpr std::size_t kMaxSuggestedBytes = 256;
inline constexpr std::size_t kMaxSuggestionCandidates = 1000;

// Levenshtein distance (insert, delete, substitute: 1 each).
std::size_t edit_distance(const std::string& a, const std::string& b);
// Closest candidate, or "" when none is close enough (at most max(2, |word| / 3) edits).
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
// Up to `n` candidates nearest to `word`, nearest first (ties in the candidates' order).
std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& candidates,
                                       std::size_t n);

}  // namespace perspecta
