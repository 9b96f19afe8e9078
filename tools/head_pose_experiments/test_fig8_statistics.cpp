// The Fig. 8 test design: frames averaged into subject x focal-point units, n = units,
// the permutation over subjects bounded by 2 / 2^subjects, intervals over subjects.
#include <gtest/gtest.h>

#include "fig8_statistics.hpp"
#include "perspecta/errors.hpp"

using perspecta::head_pose::Record;

namespace {
Record frame(int subject, int focal, double error, bool detected = true) {
  Record r;
  r.subject = subject;
  r.focal = focal;
  r.detected = detected;
  r.horizontal_err = error;
  return r;
}
}  // namespace

TEST(Fig8Statistics, SixSubjectsCannotGiveAPermutationPBelowOneInThirtyTwo) {
  // 6 subjects x 5 focal points x 2 frames; the second method is better by 2-4.5 degrees
  // everywhere: every unit test is extreme, the permutation over subjects cannot go below 2/64.
  std::vector<Record> a, b;
  for (int s = 0; s < 6; ++s)
    for (int f = 0; f < 5; ++f)
      for (int k = 0; k < 2; ++k) {
        a.push_back(frame(s, f, 10.0 + f + 0.5 * s + 0.1 * k));
        b.push_back(frame(s, f, 8.0 - 0.5 * f + 0.1 * k, !(s == 0 && f == 0 && k == 0)));
      }
  const perspecta::head_pose::Fig8Test t = perspecta::head_pose::fig8_test(a, b);
  EXPECT_EQ(t.frames, 59);   // one frame not detected by the second method
  EXPECT_EQ(t.units, 30);
  EXPECT_EQ(t.subjects, 6);
  EXPECT_EQ(t.wilcoxon.n, 30u);
  EXPECT_LT(t.wilcoxon.p, 1e-5);
  EXPECT_DOUBLE_EQ(t.permutation.p, 2.0 / 64);
  EXPECT_DOUBLE_EQ(t.permutation.p_floor, 2.0 / 64);
  EXPECT_GT(t.ci.ci_low, 2.0);
  EXPECT_LT(t.ci.ci_high, 7.5);
}

TEST(Fig8Statistics, MismatchedFramesAreAClearError) {
  EXPECT_THROW(perspecta::head_pose::fig8_test({frame(0, 0, 1)}, {frame(1, 0, 1)}), perspecta::InvalidInput);
  EXPECT_THROW(perspecta::head_pose::fig8_test({frame(0, 0, 1)}, {}), perspecta::InvalidInput);
}
