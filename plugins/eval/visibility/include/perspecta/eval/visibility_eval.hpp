// eval.visibility: level-1 results S against a synthetic scene's exact visibility.
#pragma once

#include <cstdint>

#include "perspecta/eval/matching.hpp"
#include "perspecta/eval/matrix_evaluator.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/scene_truth.hpp"

namespace perspecta::eval {

// Counts of one comparison ("positive" = visible).
struct VisibilityCounts {
  std::int64_t tp = 0, tn = 0, fp = 0, fn = 0;   // estimated visible/occluded vs true visible/occluded
  std::int64_t unmatched = 0;                     // estimated pairs with no true counterpart
  std::int64_t missed = 0;                        // true pairs the estimate lacks

  std::int64_t total() const { return tp + tn + fp + fn; }
  double accuracy() const;   // NaN when nothing was compared
  VisibilityCounts& operator+=(const VisibilityCounts& o);
};

// Compares S with the truth; objects are paired by id.
VisibilityCounts compare_visibility(const VisibilityMatrix& estimate, const VisibilityMatrix& truth,
                                    const HeadMatching& matching = {});

class VisibilityEvaluator : public MatrixEvaluator<VisibilityCounts> {
 public:
  VisibilityEvaluator() : MatrixEvaluator("per-frame accuracy and counts") {}

 protected:
  void configure(Spec& s) override;
  VisibilityCounts compare(Context& c, const SceneTruth& truth) override;
  void report(const VisibilityCounts& k, Metrics& m) const override;
  std::optional<Metrics> final_metrics(Context& c) override;
};

}  // namespace perspecta::eval
