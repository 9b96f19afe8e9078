#include "perspecta/learning/gaussian_mixture.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Cholesky>

#include "perspecta/errors.hpp"

namespace perspecta::learning {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;

// Responsibilities (N x K) and the total log-likelihood (log-sum-exp per point).
double expectation(const Eigen::MatrixXd& X, const std::vector<GaussianComponent>& comps, Eigen::MatrixXd& resp) {
  const Eigen::Index N = X.rows(), K = Eigen::Index(comps.size());
  resp.resize(N, K);
  for (Eigen::Index k = 0; k < K; ++k) {
    const auto& c = comps[std::size_t(k)];
    const Eigen::LLT<Eigen::MatrixXd> llt(c.cov);
    const Eigen::MatrixXd L = llt.matrixL();
    const double log_det = 2.0 * L.diagonal().array().log().sum();
    const Eigen::MatrixXd z = llt.matrixL().solve((X.rowwise() - c.mean.transpose()).transpose());
    const double base = std::log(std::max(c.weight, 1e-300)) - 0.5 * (double(X.cols()) * kLog2Pi + log_det);
    resp.col(k) = (base - 0.5 * z.colwise().squaredNorm().array()).transpose();
  }
  double total = 0.0;
  for (Eigen::Index i = 0; i < N; ++i) {
    const double m = resp.row(i).maxCoeff();
    const double lse = m + std::log((resp.row(i).array() - m).exp().sum());
    resp.row(i) = (resp.row(i).array() - lse).exp();
    total += lse;
  }
  return total;
}

void maximisation(const Eigen::MatrixXd& X, const Eigen::MatrixXd& resp, const Eigen::VectorXd& ridge,
                  std::vector<GaussianComponent>& comps) {
  const double N = double(X.rows());
  for (std::size_t k = 0; k < comps.size(); ++k) {
    const Eigen::VectorXd r = resp.col(Eigen::Index(k));
    const double nk = r.sum();
    auto& c = comps[k];
    if (nk < 1e-9) {   // an empty component keeps its place and shape, weight ~0
      c.weight = 1e-12;
      continue;
    }
    c.weight = nk / N;
    c.mean = (X.transpose() * r) / nk;
    const Eigen::MatrixXd centred = X.rowwise() - c.mean.transpose();
    c.cov = (centred.transpose() * r.asDiagonal() * centred) / nk;
    c.cov.diagonal() += ridge;
  }
}

}  // namespace

double log_gaussian(const Eigen::VectorXd& x, const GaussianComponent& c) {
  const Eigen::LLT<Eigen::MatrixXd> llt(c.cov);
  const Eigen::MatrixXd L = llt.matrixL();
  const double log_det = 2.0 * L.diagonal().array().log().sum();
  const Eigen::VectorXd z = llt.matrixL().solve(x - c.mean);
  return -0.5 * (double(x.size()) * kLog2Pi + log_det + z.squaredNorm());
}

GmmFit fit_gmm(const Eigen::MatrixXd& X, const std::vector<int>& label, const GmmOptions& o) {
  const Eigen::Index N = X.rows(), d = X.cols();
  if (o.components < 1) throw InvalidInput("fit_gmm: components must be >= 1, got " + std::to_string(o.components));
  if (N < 2 || d < 1 || N < o.components)
    throw InvalidInput("fit_gmm: " + std::to_string(N) + " points for " + std::to_string(o.components) +
                       " components");
  if (!X.allFinite()) throw InvalidInput("fit_gmm: non-finite values in the data");
  if (Eigen::Index(label.size()) != N) throw InvalidInput("fit_gmm: one initial label per point expected");
  if (o.ridge <= 0) throw InvalidInput("fit_gmm: ridge must be > 0");
  const Eigen::VectorXd mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - mean.transpose();
  const Eigen::MatrixXd cov_all = centred.transpose() * centred / double(N);
  const Eigen::VectorXd ridge = (o.ridge * cov_all.diagonal()).cwiseMax(1e-12);

  // Initial parameters from the labels (a hard M step).
  Eigen::MatrixXd resp = Eigen::MatrixXd::Zero(N, o.components);
  for (Eigen::Index i = 0; i < N; ++i) {
    const int l = label[std::size_t(i)];
    if (l < 0 || l >= o.components)
      throw InvalidInput("fit_gmm: initial label " + std::to_string(l) + " outside [0, " +
                         std::to_string(o.components) + ")");
    resp(i, l) = 1.0;
  }
  GmmFit fit;
  fit.components.assign(std::size_t(o.components), GaussianComponent{1.0 / o.components, mean, cov_all});
  for (auto& c : fit.components) c.cov.diagonal() += ridge;
  maximisation(X, resp, ridge, fit.components);
  double previous = -std::numeric_limits<double>::infinity();
  for (fit.iterations = 0; fit.iterations < o.max_iterations; ++fit.iterations) {
    const double ll = expectation(X, fit.components, resp);
    fit.history.push_back(ll);
    fit.log_likelihood = ll;
    if (ll - previous < o.tolerance * double(N)) break;
    previous = ll;
    maximisation(X, resp, ridge, fit.components);
  }
  return fit;
}

}  // namespace perspecta::learning
