// eval.sides: level-2 results L against a synthetic scene's exact left / central / right.
#pragma once

#include <array>
#include <cstdint>

#include "perspecta/eval/matching.hpp"
#include "perspecta/eval/matrix_evaluator.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/scene_truth.hpp"

namespace perspecta::eval {

struct SideCounts {
  // confusion[true][estimated], indices Side::left, central, right.
  std::array<std::array<std::int64_t, 3>, 3> confusion{};
  double abs_azimuth_error_sum = 0.0;   // radians, over pairs whose azimuths are both known
  std::int64_t azimuth_pairs = 0;
  std::int64_t unmatched = 0, missed = 0;

  std::int64_t total() const;
  std::int64_t correct() const;
  double accuracy() const;                        // NaN when nothing was compared
  double mean_abs_azimuth_error_deg() const;      // NaN when unknown
  SideCounts& operator+=(const SideCounts& o);
};

// Compares L with the truth. Objects are paired by id; heads by id, or (when
// `est_noses` and `true_noses` are given and `by_position`) by nearest nose tip.
SideCounts compare_sides(const SideMatrix& estimate, const SideMatrix& truth, bool by_position = false,
                         const std::vector<Eigen::Vector3d>& est_noses = {},
                         const std::vector<Eigen::Vector3d>& true_noses = {}, double radius_m = 0.3);

class SidesEvaluator : public MatrixEvaluator<SideCounts> {
 public:
  SidesEvaluator() : MatrixEvaluator("per-frame accuracy, wrong judgements, azimuth error") {}

 protected:
  void configure(Spec& s) override;
  SideCounts compare(Context& c, const SceneTruth& truth) override;
  void report(const SideCounts& k, Metrics& m) const override;
  std::optional<Metrics> final_metrics(Context& c) override;
};

}  // namespace perspecta::eval
