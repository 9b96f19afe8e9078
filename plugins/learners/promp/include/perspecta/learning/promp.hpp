// Probabilistic movement primitives (Paraschos, Daniel, Peters & Neumann, NIPS 2013):
// every demonstration is a weight vector w over normalised Gaussian basis functions of the
// phase, y(s) = Psi(s)^T w (Eq. 1-2); the demonstrations' weights give a Gaussian
// p(w) = N(mu_w, Sigma_w) (Eq. 3-5), whose mean is the generalised trajectory. Conditioning
// p(w) on a desired point y* at phase s* (their §2.2, "conditioning", a Gaussian update)
// adapts the whole movement through the correlations learned from the demonstrations,
// e.g. to a new start position: what the paper B pipeline cannot do.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "perspecta/learning/observations.hpp"
#include "perspecta/learning/phase_alignment.hpp"

namespace perspecta::learning {

struct PrompOptions {
  int basis = 20;               // Gaussian basis functions, centres evenly over [0, 1]
  double width = 1.0;           // basis standard deviation, in centre spacings
  double ridge = 1e-6;          // ridge on the per-demonstration least squares (relative to trace / N)
  // Added to the diagonal of Sigma_w, as a fraction of its mean diagonal: with few
  // demonstrations Sigma_w has rank K - 1, the prior keeps it invertible.
  double weight_prior = 1e-2;
  PhaseMethod alignment = PhaseMethod::dtw_to_medoid;
  double dtw_band = -1.0;
  std::vector<int> angle_columns;
  int output_samples = 0;       // 0: the reference demonstration's time vector
};

class Promp {
 public:
  Promp() = default;
  Promp(Eigen::VectorXd centres, double sigma, Eigen::VectorXd mean, Eigen::MatrixXd cov, int dims);

  // Normalised basis values (phases x N).
  Eigen::MatrixXd basis(const Eigen::VectorXd& phase) const;
  // Mean trajectory Psi(s)^T mu_w (phases x D) and the diagonal of its covariance.
  Eigen::MatrixXd mean(const Eigen::VectorXd& phase, Eigen::MatrixXd* variance = nullptr) const;
  // p(w | y(s) = y*) with observation noise sigma_y (standard deviation, units of y).
  Promp condition(double phase, const Eigen::RowVectorXd& y, double sigma_y) const;

  int basis_count() const { return int(centres_.size()); }
  int dims() const { return dims_; }
  const Eigen::VectorXd& weight_mean() const { return mean_; }   // N*D, dimension-major
  const Eigen::MatrixXd& weight_cov() const { return cov_; }

 private:
  Eigen::VectorXd centres_;
  double sigma_ = 0.05;
  Eigen::VectorXd mean_;
  Eigen::MatrixXd cov_;
  int dims_ = 0;
};

struct PrompResult {
  Promp model;
  Demonstration generalised;        // the mean, on the reference's time vector
  Eigen::MatrixXd variance;
  PhaseAlignment alignment;
  Demonstration reference;          // whose time vector the outputs use
  std::vector<Eigen::MatrixXd> weights;   // per demonstration, N x D
};

// Throws InvalidInput for no or bad demonstrations and options out of range.
PrompResult learn_promp(std::vector<Demonstration> demonstrations, const PrompOptions& options);

// The trajectory of `result` conditioned to start at `start` (phase 0), on the reference's
// time vector (or output_samples samples).
Demonstration promp_from_start(const PrompResult& result, const Eigen::RowVectorXd& start, double sigma_y,
                               int output_samples = 0);

}  // namespace perspecta::learning
