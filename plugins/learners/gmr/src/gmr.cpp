#include "perspecta/learning/gmr.hpp"

#include <algorithm>
#include <cmath>

#include "perspecta/errors.hpp"

namespace perspecta::learning {

Eigen::MatrixXd gmr_predict(const GmmFit& gmm, const Eigen::VectorXd& phase, Eigen::MatrixXd* variance) {
  if (gmm.components.empty()) throw InvalidInput("gmr_predict: empty mixture");
  const Eigen::Index D = gmm.components[0].mean.size() - 1;
  const std::size_t K = gmm.components.size();
  Eigen::MatrixXd out(phase.size(), D);
  if (variance) variance->resize(phase.size(), D);
  std::vector<double> logh(K);
  std::vector<Eigen::VectorXd> mu(K);
  for (Eigen::Index i = 0; i < phase.size(); ++i) {
    const double s = phase(i);
    for (std::size_t k = 0; k < K; ++k) {
      const auto& c = gmm.components[k];
      const double ss = c.cov(0, 0), ds = s - c.mean(0);
      logh[k] = std::log(std::max(c.weight, 1e-300)) - 0.5 * (std::log(2 * M_PI * ss) + ds * ds / ss);
      mu[k] = c.mean.tail(D) + c.cov.col(0).tail(D) * (ds / ss);
    }
    const double m = *std::max_element(logh.begin(), logh.end());
    double norm = 0;
    for (double& l : logh) norm += (l = std::exp(l - m));
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(D);
    for (std::size_t k = 0; k < K; ++k) mean += (logh[k] / norm) * mu[k];
    out.row(i) = mean.transpose();
    if (variance) {
      // Law of total variance over the components (diagonal only).
      Eigen::VectorXd var = Eigen::VectorXd::Zero(D);
      for (std::size_t k = 0; k < K; ++k) {
        const auto& c = gmm.components[k];
        const Eigen::VectorXd cond = c.cov.diagonal().tail(D) - c.cov.col(0).tail(D).cwiseAbs2() / c.cov(0, 0);
        var += (logh[k] / norm) * (cond + mu[k].cwiseAbs2());
      }
      variance->row(i) = (var - mean.cwiseAbs2()).cwiseMax(0.0).transpose();
    }
  }
  return out;
}

GmrResult learn_gmr(std::vector<Demonstration> demos, const GmrOptions& o) {
  prepare_demonstrations(demos, o.angle_columns, "learner.gmr");
  GmrResult r;
  r.alignment = align_phases(demos, o.alignment, o.dtw_band);
  const Eigen::Index D = demos[0].x.cols();
  Eigen::Index total = 0;
  for (const auto& d : demos) total += d.x.rows();
  Eigen::MatrixXd X(total, D + 1);
  std::vector<int> label(static_cast<std::size_t>(total));
  const int K = o.gmm.components;
  for (Eigen::Index row = 0, k = 0; k < Eigen::Index(demos.size()); ++k) {
    const auto& ph = r.alignment.phase[std::size_t(k)];
    for (Eigen::Index i = 0; i < ph.size(); ++i, ++row) {
      X(row, 0) = ph(i);
      X.row(row).tail(D) = demos[std::size_t(k)].x.row(i);
      // Initial components: K equal slices of the phase.
      label[std::size_t(row)] = std::min(K - 1, int(std::floor(ph(i) * K)));
    }
  }
  if (total < Eigen::Index(K) * (D + 2))
    throw InvalidInput("learner.gmr: " + std::to_string(total) + " samples are too few for " + std::to_string(K) +
                       " components of dimension " + std::to_string(D + 1));
  r.gmm = fit_gmm(X, label, o.gmm);
  const Demonstration& ref = demos[std::size_t(r.alignment.reference)];
  const Eigen::Index T = o.output_samples > 1 ? o.output_samples : ref.x.rows();
  const Eigen::VectorXd phase = Eigen::VectorXd::LinSpaced(T, 0.0, 1.0);
  r.generalised.name = "gmr";
  r.generalised.t = time_of_phase(ref, phase);
  r.generalised.x = gmr_predict(r.gmm, phase, &r.variance);
  return r;
}

}  // namespace perspecta::learning
