#include "perspecta/learning/phase_alignment.hpp"

#include <cmath>

#include <tbb/parallel_for.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/dtw.hpp"

namespace perspecta::learning {

void prepare_demonstrations(std::vector<Demonstration>& demos, const std::vector<int>& angle_columns,
                            const std::string& who) {
  if (demos.empty()) throw InvalidInput(who + ": no demonstrations");
  for (std::size_t k = 0; k < demos.size(); ++k) {
    if (demos[k].name.empty()) demos[k].name = "#" + std::to_string(k);
    check_demonstration(demos[k], 3);
    if (demos[k].x.cols() != demos[0].x.cols())
      throw InvalidInput(who + ": demonstration '" + demos[k].name + "' has " + std::to_string(demos[k].x.cols()) +
                         " columns, '" + demos[0].name + "' has " + std::to_string(demos[0].x.cols()));
    unwrap_angles(demos[k].x, angle_columns);
  }
}

int band_samples(double fraction, Eigen::Index length) {
  return fraction < 0 ? -1 : int(std::ceil(fraction * double(length)));
}

namespace {

std::vector<Eigen::MatrixXd> standardised_poses(const std::vector<Demonstration>& demos) {
  const ObservationEncoder enc = ObservationEncoder::fit(demos, {});
  std::vector<Eigen::MatrixXd> pose;
  for (const auto& d : demos) pose.push_back(enc.encode_pose(d));
  return pose;
}

}  // namespace

Eigen::MatrixXd dtw_distance_matrix(const std::vector<Demonstration>& demos, double dtw_band) {
  const int K = int(demos.size());
  const std::vector<Eigen::MatrixXd> pose = standardised_poses(demos);
  Eigen::MatrixXd dist = Eigen::MatrixXd::Zero(K, K);
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < K; ++a)
    for (int b = a + 1; b < K; ++b) pairs.emplace_back(a, b);
  tbb::parallel_for(std::size_t(0), pairs.size(), [&](std::size_t p) {
    const auto [a, b] = pairs[p];
    DtwOptions o;
    o.band = band_samples(dtw_band, std::max(demos[std::size_t(a)].x.rows(), demos[std::size_t(b)].x.rows()));
    dist(a, b) = dist(b, a) = dtw_distance(pose[std::size_t(a)], pose[std::size_t(b)], o);
  });
  return dist;
}

int medoid(const Eigen::MatrixXd& distances) {
  Eigen::Index m = 0;
  distances.rowwise().sum().minCoeff(&m);
  return int(m);
}

PhaseMethod parse_phase_method(const std::string& name, const std::string& who) {
  if (name == "time_normalised") return PhaseMethod::time_normalised;
  if (name == "dtw_to_medoid") return PhaseMethod::dtw_to_medoid;
  throw InvalidInput(who + ": alignment '" + name + "', expected time_normalised or dtw_to_medoid");
}

PhaseAlignment align_phases(const std::vector<Demonstration>& demos, PhaseMethod method, double dtw_band) {
  PhaseAlignment a;
  if (method == PhaseMethod::time_normalised) {
    for (const auto& d : demos) {
      const double t0 = d.t(0), span = d.t(d.t.size() - 1) - t0;
      a.phase.push_back((d.t.array() - t0) / span);
    }
    return a;
  }
  a.reference = medoid(dtw_distance_matrix(demos, dtw_band));
  const std::vector<Eigen::MatrixXd> pose = standardised_poses(demos);
  const Eigen::Index T = demos[std::size_t(a.reference)].x.rows();
  DtwOptions o;
  o.band = band_samples(dtw_band, T);
  const Demonstration& ref = demos[std::size_t(a.reference)];
  const double t0 = ref.t(0), span = ref.t(T - 1) - t0;
  a.phase.resize(demos.size());
  tbb::parallel_for(std::size_t(0), demos.size(), [&](std::size_t k) {
    if (int(k) == a.reference) {
      a.phase[k] = (ref.t.array() - t0) / span;
      return;
    }
    const DtwResult r = dtw(pose[k], pose[std::size_t(a.reference)], o);
    const std::vector<double> j = map_through_path(r, int(demos[k].x.rows()));
    a.phase[k].resize(Eigen::Index(j.size()));
    for (std::size_t i = 0; i < j.size(); ++i) {
      // The medoid's normalised time at the (fractional) sample index aligned with i.
      const Eigen::Index lo = Eigen::Index(std::floor(j[i])), hi = std::min<Eigen::Index>(lo + 1, T - 1);
      const double f = j[i] - double(lo);
      a.phase[k](Eigen::Index(i)) = ((1 - f) * ref.t(lo) + f * ref.t(hi) - t0) / span;
    }
  });
  return a;
}

Eigen::VectorXd time_of_phase(const Demonstration& reference, const Eigen::VectorXd& phase) {
  const double t0 = reference.t(0), span = reference.t(reference.t.size() - 1) - t0;
  return (t0 + span * phase.array().min(1.0).max(0.0)).matrix();
}

}  // namespace perspecta::learning
