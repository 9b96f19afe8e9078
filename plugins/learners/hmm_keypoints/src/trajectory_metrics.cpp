#include "perspecta/learning/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "perspecta/errors.hpp"

namespace perspecta::learning {

Eigen::MatrixXd resample_normalised(const Demonstration& d, int n) {
  const Eigen::Index T = d.x.rows();
  if (T == 0 || n < 1) throw InvalidInput("resample_normalised: empty trajectory");
  Eigen::VectorXd t = d.t.size() == T ? d.t : Eigen::VectorXd::LinSpaced(T, 0.0, double(T - 1));
  Eigen::MatrixXd out(n, d.x.cols());
  if (T == 1) {
    out.rowwise() = d.x.row(0);
    return out;
  }
  const double t0 = t(0), t1 = t(T - 1);
  Eigen::Index k = 0;
  for (int i = 0; i < n; ++i) {
    const double ti = n > 1 ? t0 + (t1 - t0) * double(i) / (n - 1) : t0;
    while (k + 2 < T && t(k + 1) < ti) ++k;
    const double span = t(k + 1) - t(k);
    const double f = span > 0 ? std::clamp((ti - t(k)) / span, 0.0, 1.0) : 0.0;
    out.row(i) = (1 - f) * d.x.row(k) + f * d.x.row(k + 1);
  }
  return out;
}

TrajectoryComparison compare_trajectories(const Demonstration& a, const Demonstration& b, int first, int count,
                                          const DtwOptions& dtw_options) {
  if (a.x.rows() == 0 || b.x.rows() == 0) throw InvalidInput("compare_trajectories: empty trajectory");
  if (a.x.cols() != b.x.cols())
    throw InvalidInput("compare_trajectories: trajectories have " + std::to_string(a.x.cols()) + " and " +
                       std::to_string(b.x.cols()) + " columns");
  const int cols = count < 0 ? int(a.x.cols()) - first : count;
  if (first < 0 || cols < 1 || first + cols > a.x.cols())
    throw InvalidInput("compare_trajectories: columns [" + std::to_string(first) + ", " + std::to_string(first + cols) +
                       ") outside the " + std::to_string(a.x.cols()) + " columns");
  const Eigen::MatrixXd pa = a.x.middleCols(first, cols), pb = b.x.middleCols(first, cols);
  TrajectoryComparison c;
  const DtwResult r = dtw(pa, pb, dtw_options);
  double sq = 0;
  for (const auto& [i, j] : r.path) sq += (pa.row(i) - pb.row(j)).squaredNorm();
  c.rmse_aligned = std::sqrt(sq / double(r.path.size()));
  c.dtw_distance = r.mean_distance();
  const int n = int(std::max(a.x.rows(), b.x.rows()));
  Demonstration sa{a.name, a.t, pa}, sb{b.name, b.t, pb};
  const Eigen::MatrixXd ra = resample_normalised(sa, n), rb = resample_normalised(sb, n);
  c.rmse_time_normalised = std::sqrt((ra - rb).rowwise().squaredNorm().mean());
  return c;
}

int nearest_start(const std::vector<Demonstration>& candidates, const Eigen::RowVectorXd& start) {
  if (candidates.empty()) throw InvalidInput("nearest_start: no candidate trajectories");
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto& c = candidates[k];
    if (c.x.rows() == 0 || c.x.cols() != start.size())
      throw InvalidInput("nearest_start: candidate '" + c.name + "' is empty or has " + std::to_string(c.x.cols()) +
                         " columns for a start of " + std::to_string(start.size()));
    const double d = (c.x.row(0) - start).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = int(k);
    }
  }
  return best;
}

}  // namespace perspecta::learning
