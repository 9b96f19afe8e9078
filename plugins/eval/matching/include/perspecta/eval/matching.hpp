// How the evaluators pair an estimate with the truth, and walk the paired entries of a
// head x object matrix (S, L, P).
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace perspecta::eval {

// How estimated heads are paired with true heads: by id, or each estimated head with the
// nearest true nose tip within `radius_m` (estimators whose ids are arbitrary).
enum class HeadPairing { id, position };
struct HeadMatching {
  HeadPairing pairing = HeadPairing::id;
  double radius_m = 0.3;
  bool by_position() const { return pairing == HeadPairing::position; }
};

// Pairs estimated heads (by id or nose position) with true heads: index into the truth's
// heads for each estimated head, -1 when unmatched.
std::vector<int> match_heads(const std::vector<int>& est_ids, const std::vector<Eigen::Vector3d>& est_noses,
                             const std::vector<int>& true_ids, const std::vector<Eigen::Vector3d>& true_noses,
                             const HeadMatching& matching);

// Nearest one-to-one pairs within `radius` (closest first, ties by index): index into `b` for
// each point of `a`, -1 when unpaired.
std::vector<int> nearest_pairs(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                               double radius);

// Position of each id in `ids`.
std::map<int, int> index_by_id(const std::vector<int>& ids);

// Entries of an estimated matrix (est_heads x est_object_ids.size(), row-major) against a true
// one: `visit(j, i, tj, ti)` for every estimated entry whose head is paired (`head_match[j]`,
// an index into the true heads or -1) and whose object id is among the truth's; the others
// count as `unmatched`. `missed` counts the true entries no estimated entry was paired with.
struct EntryTally {
  std::int64_t unmatched = 0, missed = 0;
};
template <class Visit>
EntryTally pair_entries(const std::vector<int>& head_match, const std::vector<int>& est_object_ids, int true_heads,
                        const std::vector<int>& true_object_ids, Visit&& visit) {
  EntryTally tally;
  const std::map<int, int> true_object = index_by_id(true_object_ids);
  std::vector<bool> head_used(std::size_t(true_heads), false), object_used(true_object_ids.size(), false);
  for (std::size_t j = 0; j < head_match.size(); ++j) {
    const int tj = head_match[j];
    if (tj >= 0) head_used[std::size_t(tj)] = true;
    for (std::size_t i = 0; i < est_object_ids.size(); ++i) {
      auto it = true_object.find(est_object_ids[i]);
      if (tj < 0 || it == true_object.end()) {
        ++tally.unmatched;
        continue;
      }
      object_used[std::size_t(it->second)] = true;
      visit(int(j), int(i), tj, it->second);
    }
  }
  std::int64_t heads = 0, objects = 0;
  for (bool b : head_used) heads += b;
  for (bool b : object_used) objects += b;
  tally.missed = std::int64_t(true_heads) * std::int64_t(true_object_ids.size()) - heads * objects;
  return tally;
}

// Compares an estimated head x object matrix (S or L: heads, head_ids, object_ids) with the
// true one: heads paired by `matching` (match_heads, nose tips `est_noses` / `true_noses`),
// then every paired entry visited as pair_entries does; the tally goes into `counts`'
// `unmatched` and `missed`.
template <class Matrix, class Counts, class Visit>
void compare_entries(const Matrix& est, const std::vector<Eigen::Vector3d>& est_noses, const Matrix& truth,
                     const std::vector<Eigen::Vector3d>& true_noses, const HeadMatching& matching, Counts& counts,
                     Visit&& visit) {
  const std::vector<int> hm = match_heads(est.head_ids, est_noses, truth.head_ids, true_noses, matching);
  const EntryTally tally =
      pair_entries(hm, est.object_ids, truth.heads, truth.object_ids, std::forward<Visit>(visit));
  counts.unmatched = tally.unmatched;
  counts.missed = tally.missed;
}

}  // namespace perspecta::eval
