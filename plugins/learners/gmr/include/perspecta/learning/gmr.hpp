// Gaussian mixture regression (Ghahramani & Jordan 1994; Calinon, Guenter & Billard,
// IEEE T-SMC-B 37(2), 2007): a GMM over (phase, pose) of all demonstrations, and the
// generalised trajectory = E[pose | phase] under it. Unlike the paper B pipeline it needs
// no key points: the regression averages the demonstrations where they agree and follows
// the mixture where they spread.
#pragma once

#include <vector>

#include "perspecta/learning/gaussian_mixture.hpp"
#include "perspecta/learning/observations.hpp"
#include "perspecta/learning/phase_alignment.hpp"

namespace perspecta::learning {

struct GmrOptions {
  GmmOptions gmm;                                      // components: 8 by default
  PhaseMethod alignment = PhaseMethod::dtw_to_medoid;
  double dtw_band = -1.0;                              // fraction of the medoid's length, < 0: none
  std::vector<int> angle_columns;                      // unwrapped first
  int output_samples = 0;                              // 0: the reference demonstration's time vector
};

struct GmrResult {
  Demonstration generalised;      // E[pose | phase], on the reference's time vector
  Eigen::MatrixXd variance;       // per sample and column: Var[pose | phase]
  GmmFit gmm;                     // over rows (phase, pose)
  PhaseAlignment alignment;
};

// E[y | s] and the diagonal of Cov[y | s] for every phase s (Eq. 10-11 of Calinon 2007):
// h_k(s) ∝ pi_k N(s; mu_s,k, S_ss,k), mu_y|s,k = mu_y,k + S_ys,k S_ss,k^-1 (s - mu_s,k).
// The first dimension of the mixture is the phase.
Eigen::MatrixXd gmr_predict(const GmmFit& gmm, const Eigen::VectorXd& phase, Eigen::MatrixXd* variance = nullptr);

// Throws InvalidInput for no or bad demonstrations, or too few samples for the components.
GmrResult learn_gmr(std::vector<Demonstration> demonstrations, const GmrOptions& options);

}  // namespace perspecta::learning
