#include "perspecta/names.hpp"

#include <algorithm>
#include <utility>

namespace perspecta {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// (distance, candidate) for the candidates compared, nearest first.
std::vector<std::pair<std::size_t, std::string>> ranked(const std::string& word, const std::vector<std::string>& candidates) {
  std::vector<std::pair<std::size_t, std::string>> out;
  if (word.size() > kMaxSuggestedBytes) return out;
  for (std::size_t i = 0; i < candidates.size() && i < kMaxSuggestionCandidates; ++i) {
    const std::string& c = candidates[i];
    if (c.size() > kMaxSuggestedBytes) continue;
    out.emplace_back(edit_distance(word, c), c);
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  const auto r = ranked(word, candidates);
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return !r.empty() && r.front().first <= limit ? r.front().second : std::string();
}

std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& candidates,
                                       std::size_t n) {
  std::vector<std::string> out;
  for (const auto& [d, c] : ranked(word, candidates)) {
    if (out.size() == n) break;
    out.push_back(c);
  }
  return out;
}

}  // namespace perspecta
