#include "perspecta/learning/promp.hpp"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "perspecta/errors.hpp"

namespace perspecta::learning {

Promp::Promp(Eigen::VectorXd centres, double sigma, Eigen::VectorXd mean, Eigen::MatrixXd cov, int dims)
    : centres_(std::move(centres)), sigma_(sigma), mean_(std::move(mean)), cov_(std::move(cov)), dims_(dims) {}

Eigen::MatrixXd Promp::basis(const Eigen::VectorXd& phase) const {
  Eigen::MatrixXd B(phase.size(), centres_.size());
  for (Eigen::Index i = 0; i < phase.size(); ++i) {
    B.row(i) = (-0.5 * ((phase(i) - centres_.array()) / sigma_).square()).exp().transpose();
    B.row(i) /= B.row(i).sum();   // normalised basis (Paraschos 2013, §2.1)
  }
  return B;
}

Eigen::MatrixXd Promp::mean(const Eigen::VectorXd& phase, Eigen::MatrixXd* variance) const {
  const Eigen::MatrixXd B = basis(phase);
  const Eigen::Index N = centres_.size();
  Eigen::MatrixXd out(phase.size(), dims_);
  if (variance) variance->resize(phase.size(), dims_);
  for (int d = 0; d < dims_; ++d) {
    out.col(d) = B * mean_.segment(d * N, N);
    if (variance) {
      const Eigen::MatrixXd block = cov_.block(d * N, d * N, N, N);
      variance->col(d) = ((B * block).cwiseProduct(B)).rowwise().sum();
    }
  }
  return out;
}

Promp Promp::condition(double phase, const Eigen::RowVectorXd& y, double sigma_y) const {
  if (y.size() != dims_)
    throw InvalidInput("ProMP condition: point of " + std::to_string(y.size()) + " values for " +
                       std::to_string(dims_) + " dimensions");
  if (!y.allFinite() || !std::isfinite(phase) || !(sigma_y > 0))
    throw InvalidInput("ProMP condition: needs a finite point and phase and sigma_y > 0");
  const Eigen::Index N = centres_.size();
  const Eigen::RowVectorXd b = basis(Eigen::VectorXd::Constant(1, phase)).row(0);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dims_, N * dims_);   // y = H w
  for (int d = 0; d < dims_; ++d) H.block(d, d * N, 1, N) = b;
  const Eigen::MatrixXd S = H * cov_ * H.transpose() + sigma_y * sigma_y * Eigen::MatrixXd::Identity(dims_, dims_);
  const Eigen::MatrixXd gain = cov_ * H.transpose() * S.ldlt().solve(Eigen::MatrixXd::Identity(dims_, dims_));
  Eigen::VectorXd m = mean_ + gain * (y.transpose() - H * mean_);
  Eigen::MatrixXd c = cov_ - gain * H * cov_;
  return Promp(centres_, sigma_, std::move(m), 0.5 * (c + c.transpose()), dims_);
}

PrompResult learn_promp(std::vector<Demonstration> demos, const PrompOptions& o) {
  if (o.basis < 2) throw InvalidInput("learner.promp: basis must be >= 2, got " + std::to_string(o.basis));
  if (!(o.width > 0) || !(o.ridge >= 0) || !(o.weight_prior > 0))
    throw InvalidInput("learner.promp: width and weight_prior must be > 0 and ridge >= 0");
  prepare_demonstrations(demos, o.angle_columns, "learner.promp");
  PrompResult r;
  r.alignment = align_phases(demos, o.alignment, o.dtw_band);
  const int N = o.basis, D = int(demos[0].x.cols()), K = int(demos.size());
  const Eigen::VectorXd centres = Eigen::VectorXd::LinSpaced(N, 0.0, 1.0);
  const double sigma = o.width / double(N - 1);
  Promp shape(centres, sigma, Eigen::VectorXd::Zero(N * D), Eigen::MatrixXd::Zero(N * D, N * D), D);
  Eigen::MatrixXd W(N * D, K);
  for (int k = 0; k < K; ++k) {
    const Eigen::MatrixXd B = shape.basis(r.alignment.phase[std::size_t(k)]);
    Eigen::MatrixXd G = B.transpose() * B;
    G.diagonal().array() += o.ridge * G.trace() / N + 1e-12;
    const Eigen::MatrixXd w = G.ldlt().solve(B.transpose() * demos[std::size_t(k)].x);   // N x D, Eq. 1 least squares
    r.weights.push_back(w);
    for (int d = 0; d < D; ++d) W.block(d * N, k, N, 1) = w.col(d);
  }
  const Eigen::VectorXd mu = W.rowwise().mean();
  const Eigen::MatrixXd centred = W.colwise() - mu;
  Eigen::MatrixXd cov = K > 1 ? Eigen::MatrixXd(centred * centred.transpose() / double(K - 1))
                              : Eigen::MatrixXd::Zero(N * D, N * D);
  const double mean_diag = cov.diagonal().mean();
  cov.diagonal().array() += o.weight_prior * (mean_diag > 0 ? mean_diag : 1e-6);
  r.model = Promp(centres, sigma, mu, cov, D);
  r.reference = demos[std::size_t(r.alignment.reference)];
  const Eigen::Index T = o.output_samples > 1 ? o.output_samples : r.reference.x.rows();
  const Eigen::VectorXd phase = Eigen::VectorXd::LinSpaced(T, 0.0, 1.0);
  r.generalised.name = "promp";
  r.generalised.t = time_of_phase(r.reference, phase);
  r.generalised.x = r.model.mean(phase, &r.variance);
  return r;
}

Demonstration promp_from_start(const PrompResult& r, const Eigen::RowVectorXd& start, double sigma_y,
                               int output_samples) {
  const Promp c = r.model.condition(0.0, start, sigma_y);
  const Eigen::Index T = output_samples > 1 ? output_samples : r.reference.x.rows();
  const Eigen::VectorXd phase = Eigen::VectorXd::LinSpaced(T, 0.0, 1.0);
  Demonstration out;
  out.name = "promp from start";
  out.t = time_of_phase(r.reference, phase);
  out.x = c.mean(phase);
  return out;
}

}  // namespace perspecta::learning
