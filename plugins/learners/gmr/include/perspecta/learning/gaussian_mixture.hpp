// Gaussian mixture model fitted by expectation-maximisation (Dempster, Laird & Rubin 1977;
// Bishop, PRML §9.2), full covariances, with a ridge on every covariance so that a
// component collapsing on few points stays invertible.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace perspecta::learning {

struct GaussianComponent {
  double weight = 0.0;      // pi_k, sums to 1 over the components
  Eigen::VectorXd mean;     // mu_k
  Eigen::MatrixXd cov;      // Sigma_k, symmetric positive definite
};

struct GmmOptions {
  int components = 8;
  int max_iterations = 200;
  double tolerance = 1e-7;       // stop: mean log-likelihood per point rises by less
  // Added to every covariance, as a fraction of each dimension's variance over the data.
  double ridge = 1e-4;
};

struct GmmFit {
  std::vector<GaussianComponent> components;
  double log_likelihood = 0.0;   // sum over the points, at the end
  int iterations = 0;
  std::vector<double> history;   // log-likelihood before every M step (non-decreasing)
};

// Log density of x under one component.
double log_gaussian(const Eigen::VectorXd& x, const GaussianComponent& c);

// EM from an initial assignment: initial_label[i] in [0, components) for every row of
// `points` (N x d). Components without points start at the data mean and covariance.
// Throws InvalidInput for too few points, non-finite values or labels out of range.
GmmFit fit_gmm(const Eigen::MatrixXd& points, const std::vector<int>& initial_label, const GmmOptions& options);

}  // namespace perspecta::learning
