// Phase alignment: DTW onto the medoid recovers a known time warp; time normalisation is
// the identity on the demonstration's own clock.
#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/phase_alignment.hpp"

using namespace perspecta::learning;

namespace {
// x(s) on a warped clock: sample i is at phase s_i = u + w sin(pi u) / pi.
Demonstration warped(double w, int samples) {
  Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(samples, 0.0, 1.0);
  d.x.resize(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double u = double(i) / (samples - 1), s = u + w * std::sin(M_PI * u) / M_PI;
    d.x.row(i) << std::cos(1.5 * M_PI * s), std::sin(1.5 * M_PI * s);
  }
  return d;
}
}  // namespace

TEST(PhaseAlignment, DtwRecoversTheWarpRelativeToTheMedoid) {
  std::vector<Demonstration> demos{warped(-0.3, 400), warped(0.0, 400), warped(0.3, 400)};
  prepare_demonstrations(demos, {}, "test");
  const PhaseAlignment a = align_phases(demos, PhaseMethod::dtw_to_medoid);
  const double warps[3] = {-0.3, 0.0, 0.3};
  auto clock = [](double w, double u) { return u + w * std::sin(M_PI * u) / M_PI; };
  const double wr = warps[a.reference];
  for (int k = 0; k < 3; ++k) {
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      // Expected: the reference's normalised time at which it reaches the same point.
      const double s = clock(warps[k], i / 399.0);
      double lo = 0, hi = 1;
      for (int it = 0; it < 60; ++it) (clock(wr, 0.5 * (lo + hi)) < s ? lo : hi) = 0.5 * (lo + hi);
      worst = std::max(worst, std::abs(a.phase[std::size_t(k)](i) - 0.5 * (lo + hi)));
    }
    EXPECT_LT(worst, 0.01) << k;   // within 4 samples of 400
  }
  const PhaseAlignment t = align_phases(demos, PhaseMethod::time_normalised);
  EXPECT_NEAR(t.phase[0](200), 200 / 399.0, 1e-12);
  EXPECT_NEAR(time_of_phase(demos[1], Eigen::VectorXd::Constant(1, 0.5))(0), 0.5, 1e-12);
}

TEST(PhaseAlignment, BadInputIsAClearError) {
  std::vector<Demonstration> none;
  EXPECT_THROW(prepare_demonstrations(none, {}, "who"), perspecta::InvalidInput);
  std::vector<Demonstration> mixed{warped(0, 10), warped(0, 10)};
  mixed[1].x.conservativeResize(10, 1);
  EXPECT_THROW(prepare_demonstrations(mixed, {}, "who"), perspecta::InvalidInput);
  EXPECT_THROW(parse_phase_method("linear", "who"), perspecta::InvalidInput);
}
