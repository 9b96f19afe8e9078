// eval.trajectory: distances of a generalised trajectory to references (held-out
// demonstrations, or the true trajectory), emitted as Metrics at the end of the stream:
//   rmse_aligned          root mean square point distance along the DTW alignment path
//   dtw_distance          mean point distance along the DTW path (DTW distance / path length)
//   rmse_time_normalised  root mean square point distance after linear time normalisation
// each averaged over the references (a set of `candidates`: each reference against the one
// starting nearest it), and per reference as "<metric>/<reference name>".
// Distances are Euclidean over the compared columns, in their units (metres for positions).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta/roles/evaluator.hpp"

namespace perspecta::eval {

// The metrics of `trajectory` against each reference, columns by name (empty: all).
Metrics trajectory_metrics(const Trajectory& trajectory, const std::vector<Trajectory>& references,
                           const std::vector<std::string>& columns, double dtw_band);
// Each reference against the candidate whose first sample is nearest the reference's
// (the index is reported as "candidate/<reference name>" when there are several), or with
// in_order candidate i against reference i (one candidate per reference, e.g. a learner's
// reproductions from the references' starts; throws InvalidInput when the counts differ).
Metrics trajectory_metrics(const std::vector<Trajectory>& candidates, const std::vector<Trajectory>& references,
                           const std::vector<std::string>& columns, double dtw_band, bool in_order = false);

class TrajectoryEvaluator : public Evaluator {
 public:
  TrajectoryEvaluator() : Evaluator("the distances (in the units of the compared columns)") {}

 protected:
  void configure(Spec& s) override;
  // Collects the latest trajectory and references; the figures come at the end.
  std::optional<Metrics> evaluate(Context& c) override;
  std::optional<Metrics> final_metrics(Context& c) override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  std::vector<std::string> columns_;
  std::string pairing_;
  double dtw_band_{};
  std::shared_ptr<const Trajectory> trajectory_, reference_one_;
  std::shared_ptr<const TrajectorySet> references_, candidates_;
  std::int64_t index_ = 0;
};

}  // namespace perspecta::eval
