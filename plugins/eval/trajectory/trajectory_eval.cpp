#include "perspecta/eval/trajectory_eval.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/learning/trajectory_metrics.hpp"

namespace perspecta::eval {

namespace {
// Columns of t in the order of `names` (all columns if empty).
Trajectory select(const Trajectory& t, const std::vector<std::string>& names, const std::string& role) {
  if (names.empty()) return t;
  Trajectory out = t;
  out.dims = names;
  out.samples.resize(t.samples.rows(), Eigen::Index(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    auto it = std::find(t.dims.begin(), t.dims.end(), names[k]);
    if (it == t.dims.end())
      throw InvalidInput("eval.trajectory: column '" + names[k] + "' is not a column of the " + role + " '" + t.name +
                         "'");
    out.samples.col(Eigen::Index(k)) = t.samples.col(it - t.dims.begin());
  }
  return out;
}
}  // namespace

Metrics trajectory_metrics(const Trajectory& trajectory, const std::vector<Trajectory>& references,
                           const std::vector<std::string>& columns, double dtw_band) {
  return trajectory_metrics(std::vector<Trajectory>{trajectory}, references, columns, dtw_band);
}

Metrics trajectory_metrics(const std::vector<Trajectory>& candidates, const std::vector<Trajectory>& references,
                           const std::vector<std::string>& columns, double dtw_band, bool in_order) {
  if (references.empty()) throw InvalidInput("eval.trajectory: no reference trajectory to compare with");
  if (candidates.empty()) throw InvalidInput("eval.trajectory: no trajectory to evaluate");
  if (in_order && candidates.size() != references.size())
    throw InvalidInput("eval.trajectory: pairing in_order needs one candidate per reference, got " +
                       std::to_string(candidates.size()) + " candidates for " + std::to_string(references.size()) +
                       " references");
  std::vector<learning::Demonstration> gs;
  for (const auto& t : candidates) gs.push_back(learning::to_demonstration(select(t, columns, "trajectory")));
  Metrics m;
  double sum_rmse = 0, sum_dtw = 0, sum_tn = 0;
  std::vector<std::pair<std::string, double>> per;
  for (std::size_t i = 0; i < references.size(); ++i) {
    const learning::Demonstration r = learning::to_demonstration(select(references[i], columns, "reference"));
    if (r.x.rows() == 0) throw InvalidInput("eval.trajectory: reference '" + references[i].name + "' is empty");
    const int chosen = in_order ? int(i)
                       : gs.size() == 1 || r.x.cols() != gs[0].x.cols() ? 0
                                                                       : learning::nearest_start(gs, r.x.row(0));
    const learning::Demonstration& g = gs[std::size_t(chosen)];
    if (r.x.cols() != g.x.cols())
      throw InvalidInput("eval.trajectory: reference '" + references[i].name + "' has " + std::to_string(r.x.cols()) +
                         " columns, the trajectory " + std::to_string(g.x.cols()) + " (set `columns`)");
    learning::DtwOptions o;
    o.band = dtw_band < 0 ? -1 : int(std::ceil(dtw_band * double(std::max(g.x.rows(), r.x.rows()))));
    const learning::TrajectoryComparison c = learning::compare_trajectories(g, r, 0, -1, o);
    const std::string name = references[i].name.empty() ? std::to_string(i) : references[i].name;
    per.emplace_back("rmse_aligned/" + name, c.rmse_aligned);
    per.emplace_back("dtw_distance/" + name, c.dtw_distance);
    per.emplace_back("rmse_time_normalised/" + name, c.rmse_time_normalised);
    if (gs.size() > 1) per.emplace_back("candidate/" + name, double(chosen));
    sum_rmse += c.rmse_aligned;
    sum_dtw += c.dtw_distance;
    sum_tn += c.rmse_time_normalised;
  }
  const double n = double(references.size());
  m.set("rmse_aligned", sum_rmse / n);
  m.set("dtw_distance", sum_dtw / n);
  m.set("rmse_time_normalised", sum_tn / n);
  for (auto& p : per) m.values.push_back(std::move(p));
  return m;
}

void TrajectoryEvaluator::configure(Spec& s) {
  s.describe(
      "Distances of a trajectory to references at the end of the stream: RMSE along the DTW alignment "
      "(rmse_aligned), mean DTW point distance (dtw_distance) and RMSE after linear time normalisation "
      "(rmse_time_normalised), averaged over the references and per reference.");
  s.optional_input<Trajectory>("trajectory", "the trajectory to evaluate (e.g. a learner's `generalised`)");
  s.optional_input<TrajectorySet>("reference", "references, e.g. held-out demonstrations");
  s.optional_input<Trajectory>("reference_trajectory", "one reference, e.g. the true trajectory");
  s.optional_input<TrajectorySet>("candidates",
                                  "several trajectories (a multi-modal learner's modes or reproductions), used instead of `trajectory`; "
                                  "each reference is compared with the one starting nearest its first sample (or, with "
                                  "pairing in_order, candidate i with reference i)");
  s.param(columns_, "columns", "columns compared, by name (empty: all)", std::vector<std::string>{});
  s.param(pairing_, "pairing",
          "candidates: nearest_start (each reference against the candidate starting nearest it: modes) or in_order "
          "(candidate i against reference i: reproductions made from the references' starts, in their order)",
          "nearest_start")
      .choices({"nearest_start", "in_order"});
  s.param(dtw_band_, "dtw_band", "Sakoe-Chiba band as a fraction of the longer sequence (-1: none)", -1.0)
      .range(-1, 1);
}

std::optional<Metrics> TrajectoryEvaluator::evaluate(Context& c) {
  index_ = c.tick();
  if (auto t = c.get_if<Trajectory>("trajectory")) trajectory_ = t;
  if (auto r = c.get_if<TrajectorySet>("reference")) references_ = r;
  if (auto r = c.get_if<Trajectory>("reference_trajectory")) reference_one_ = r;
  if (auto k = c.get_if<TrajectorySet>("candidates")) candidates_ = k;
  return std::nullopt;
}

std::optional<Metrics> TrajectoryEvaluator::final_metrics(Context& c) {
  if (!trajectory_ && !candidates_)
    throw InvalidInput(c.node_name() + ": no trajectory reached the evaluator (connect `trajectory` or `candidates`)");
  if (candidates_ && candidates_->trajectories.empty())
    throw InvalidInput(c.node_name() + ": `candidates` arrived empty");
  std::vector<Trajectory> refs;
  if (references_) refs = references_->trajectories;
  if (reference_one_) refs.push_back(*reference_one_);
  if (refs.empty())
    throw InvalidInput(c.node_name() + ": no reference reached the evaluator (connect `reference` or "
                                       "`reference_trajectory`)");
  Metrics m = candidates_ ? trajectory_metrics(candidates_->trajectories, refs, columns_, dtw_band_,
                                               pairing_ == "in_order")
                          : trajectory_metrics(*trajectory_, refs, columns_, dtw_band_);
  m.index = index_;
  return m;
}

}  // namespace perspecta::eval
