// eval.sides: level-2 results L against a synthetic scene's exact left / central / right.
#pragma once

#include <array>
#include <cstdint>

#include "perspecta/eval/matching.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/roles/evaluator.hpp"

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

class SidesEvaluator : public Evaluator {
 public:
  SidesEvaluator() : Evaluator("per-frame accuracy, wrong judgements, azimuth error") {}
  void open(Context& c) override;
  const SideCounts& totals() const { return totals_; }

 protected:
  void configure(Spec& s) override;
  std::optional<Metrics> evaluate(Context& c) override;
  std::optional<Metrics> final_metrics(Context& c) override;

 private:
  std::string match_ = "id";
  double radius_m_ = 0.3;
  SideCounts totals_;
  std::int64_t frames_ = 0;
};

}  // namespace perspecta::eval
