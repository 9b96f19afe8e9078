// What eval.visibility (S) and eval.sides (L) share: an evaluator of one head x object matrix
// of a synthetic scene against the scene's truth (paper A §III-A, row j person j, column i
// object i). The head matching parameters (`match`, `match_radius_m`), the per-frame loop
// (compare, add to the run's totals, report the frame's figures with the truth's frame index)
// and the totals live here; an evaluator keeps what differs: its inputs, its comparison, its
// figures and its summary.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "perspecta/eval/matching.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/roles/evaluator.hpp"

namespace perspecta::eval {

// `Counts` is one comparison's tallies, value-initialised empty and summed with +=.
template <class Counts>
class MatrixEvaluator : public Evaluator {
 public:
  // The input carrying the scene's truth (SceneTruth), which every such evaluator declares.
  static constexpr const char* kTruthPort = "truth";

  void open(Context&) override {
    totals_ = {};
    frames_ = 0;
  }
  // The run's totals so far.
  const Counts& totals() const { return totals_; }
  // The head matching the comparison runs with: what `match` and `match_radius_m` bound.
  const HeadMatching& options() const { return matching_; }

 protected:
  using Evaluator::Evaluator;

  // Declares `match` (id | position) and `match_radius_m`; `estimated_noses` says where
  // position matching finds the estimated nose tips.
  // Both bind into the head matching (their defaults are HeadMatching's).
  void declare_matching(Spec& s, const std::string& estimated_noses) {
    const HeadMatching d;
    s.param(matching_.pairing, "match", "pair heads by id, or by nearest nose tip (" + estimated_noses + ")",
            d.pairing, {{HeadPairing::id, "id"}, {HeadPairing::position, "position"}});
    s.param(matching_.radius_m, "match_radius_m", "largest nose-tip distance for position matching (m)", d.radius_m)
        .range(0.0, 5.0);
  }
  // Frames compared so far.
  std::int64_t frames() const { return frames_; }

  // This frame's comparison of the estimate with `truth`. Throw InvalidInput for inputs that
  // cannot be compared.
  virtual Counts compare(Context& c, const SceneTruth& truth) = 0;
  // The frame's figures from its comparison (into `m`, whose index is set).
  virtual void report(const Counts& k, Metrics& m) const = 0;

  std::optional<Metrics> evaluate(Context& c) final {
    auto truth = c.get<SceneTruth>(kTruthPort);
    const Counts k = compare(c, *truth);
    totals_ += k;
    ++frames_;
    Metrics m;
    m.index = truth->index;
    report(k, m);
    return m;
  }

 private:
  HeadMatching matching_;
  Counts totals_{};
  std::int64_t frames_ = 0;
};

}  // namespace perspecta::eval
