// Unit aggregation, the cluster permutation test (against Fisher's exact enumeration of
// Darwin's Zea mays data) and the cluster bootstrap.
#include <cmath>

#include <gtest/gtest.h>

#include "perspecta/ab/bootstrap.hpp"
#include "perspecta/ab/permutation_test.hpp"
#include "perspecta/ab/unit_comparison.hpp"
#include "perspecta/ab/units.hpp"
#include "perspecta/errors.hpp"

using namespace perspecta::ab;

TEST(Units, FramesAreAveragedPerUnitInOrderOfAppearance) {
  const std::vector<PairedObservation> obs{{"s1", "s1/left", 4, 1},  {"s1", "s1/left", 6, 3},
                                           {"s2", "s2/left", 1, 2},  {"s1", "s1/right", 2, NAN},
                                           {"s1", "s1/right", 3, 1}, {"s2", "s2/right", NAN, NAN}};
  const std::vector<UnitDifference> u = aggregate_units(obs);
  ASSERT_EQ(u.size(), 3u);   // s2/right had no finite pair
  EXPECT_EQ(u[0].unit, "s1/left");
  EXPECT_EQ(u[0].observations, 2);
  EXPECT_DOUBLE_EQ(u[0].difference(), 3.0);
  EXPECT_EQ(u[1].unit, "s2/left");
  EXPECT_EQ(u[2].observations, 1);
  EXPECT_DOUBLE_EQ(u[2].difference(), 2.0);
  EXPECT_EQ(unit_clusters(u), (std::vector<std::string>{"s1", "s2", "s1"}));
}

TEST(ClusterPermutation, FishersZeaMays) {
  // Darwin's 15 pairs of cross- vs self-fertilised plants, differences in eighths of an
  // inch (Fisher, The Design of Experiments, 1935, §21): 835 of the 32768 sign patterns give
  // a larger total and 28 an equal one, so one-sided p = 863 / 32768, two-sided twice that.
  const std::vector<double> d{49, -67, 8, 16, 6, 23, 28, 41, 14, 29, 56, 24, 75, 60, -48};
  std::vector<std::string> c;
  for (std::size_t i = 0; i < d.size(); ++i) c.push_back(std::to_string(i));
  PermutationOptions o;
  o.alternative = Alternative::greater;
  const PermutationResult one = cluster_permutation_test(d, c, o);
  EXPECT_TRUE(one.exact);
  EXPECT_DOUBLE_EQ(one.p, 863.0 / 32768.0);
  const PermutationResult two = cluster_permutation_test(d, c);
  EXPECT_DOUBLE_EQ(two.p, 1726.0 / 32768.0);
  EXPECT_EQ(two.n_clusters, 15u);
  EXPECT_NEAR(two.mean_difference, 314.0 / 15.0, 1e-12);
}

TEST(ClusterPermutation, UnitsOfOneClusterFlipTogether) {
  // Four positive units but two subjects: only 4 sign patterns, p cannot go below 0.5.
  const PermutationResult r = cluster_permutation_test({1, 2, 3, 4}, {"a", "a", "b", "b"});
  EXPECT_EQ(r.n_units, 4u);
  EXPECT_EQ(r.n_clusters, 2u);
  EXPECT_DOUBLE_EQ(r.p, 0.5);
  EXPECT_DOUBLE_EQ(r.p_floor, 0.5);
  // The same units as independent clusters: 2 / 16.
  EXPECT_DOUBLE_EQ(cluster_permutation_test({1, 2, 3, 4}, {"a", "b", "c", "d"}).p, 0.125);
}

TEST(ClusterPermutation, MonteCarloAgreesWithTheExactEnumeration) {
  std::vector<double> d;
  std::vector<std::string> c;
  for (int i = 0; i < 18; ++i) {
    d.push_back(0.3 + std::sin(1.7 * i));
    c.push_back("s" + std::to_string(i));
  }
  const PermutationResult exact = cluster_permutation_test(d, c);
  PermutationOptions mc;
  mc.exact_max_clusters = 10;
  mc.draws = 40000;
  const PermutationResult approx = cluster_permutation_test(d, c, mc);
  EXPECT_TRUE(exact.exact);
  EXPECT_FALSE(approx.exact);
  EXPECT_NEAR(approx.p, exact.p, 0.01);   // Monte Carlo standard error sqrt(p(1-p)/40000) < 0.0025
  EXPECT_DOUBLE_EQ(approx.p, cluster_permutation_test(d, c, mc).p);   // fixed seed
}

TEST(ClusterPermutation, BadInput) {
  EXPECT_THROW(cluster_permutation_test({1, 2}, {"a"}), perspecta::InvalidInput);
  EXPECT_FALSE(cluster_permutation_test({NAN}, {"a"}).valid());
}

TEST(ClusterBootstrap, IntervalReflectsClustersNotFrames) {
  // Six subjects whose 5 units agree within the subject but not between subjects.
  std::vector<double> v;
  std::vector<std::string> clustered, independent;
  const double subject_mean[6] = {1.0, 3.0, -0.5, 2.0, 4.0, 0.5};
  for (int s = 0; s < 6; ++s)
    for (int u = 0; u < 5; ++u) {
      v.push_back(subject_mean[s] + 0.01 * u);
      clustered.push_back("s" + std::to_string(s));
      independent.push_back("u" + std::to_string(5 * s + u));
    }
  const BootstrapResult a = cluster_bootstrap_mean(v, clustered);
  const BootstrapResult b = cluster_bootstrap_mean(v, independent);
  EXPECT_NEAR(a.estimate, 10.0 / 6 + 0.02, 1e-12);
  EXPECT_LT(a.ci_low, a.estimate);
  EXPECT_GT(a.ci_high, a.estimate);
  EXPECT_EQ(a.n_clusters, 6u);
  // Treating frames as independent makes the interval far too narrow (about sqrt(5)).
  EXPECT_GT((a.ci_high - a.ci_low) / (b.ci_high - b.ci_low), 1.8);
  EXPECT_TRUE(std::isfinite(a.effect) && a.effect_low < a.effect && a.effect < a.effect_high);
  const BootstrapResult again = cluster_bootstrap_mean(v, clustered);
  EXPECT_DOUBLE_EQ(again.ci_low, a.ci_low);   // fixed seed
}

TEST(ClusterBootstrap, ConstantDataAndBadInput) {
  const BootstrapResult r = cluster_bootstrap_mean({2, 2, 2, 2}, {"a", "b", "c", "d"});
  EXPECT_DOUBLE_EQ(r.ci_low, 2.0);
  EXPECT_DOUBLE_EQ(r.ci_high, 2.0);
  EXPECT_THROW(cluster_bootstrap_mean({1}, {"a", "b"}), perspecta::InvalidInput);
  BootstrapOptions o;
  o.confidence = 1.0;
  EXPECT_THROW(cluster_bootstrap_mean({1, 2}, {"a", "b"}, o), perspecta::InvalidInput);
  EXPECT_FALSE(cluster_bootstrap_mean({1, 2}, {"a", "a"}).valid());
}

namespace {
// 6 subjects x 5 focal points x 2 frames (the Fig. 8 design); b better by 2-4.5 everywhere,
// one frame of b undefined.
std::vector<PairedObservation> fig8_like() {
  std::vector<PairedObservation> obs;
  for (int s = 0; s < 6; ++s)
    for (int f = 0; f < 5; ++f)
      for (int k = 0; k < 2; ++k) {
        const std::string subject = "subject " + std::to_string(s);
        const double b = (s == 0 && f == 0 && k == 0) ? NAN : 8.0 - 0.5 * f + 0.1 * k;
        obs.push_back({subject, subject + " / focal " + std::to_string(f), 10.0 + f + 0.5 * s + 0.1 * k, b});
      }
  return obs;
}
}  // namespace

TEST(UnitComparison, SixSubjectsCannotGiveAPermutationPBelowOneInThirtyTwo) {
  const UnitComparison c = compare_units(fig8_like());
  EXPECT_EQ(c.observations, 59);   // the undefined frame enters neither mean
  EXPECT_EQ(c.units, 30);
  EXPECT_EQ(c.clusters, 6);
  EXPECT_EQ(c.wilcoxon.n, 30u);
  EXPECT_LT(c.wilcoxon.p, 1e-5);
  EXPECT_EQ(c.t_test.n, 30u);
  EXPECT_LT(c.t_test.p, 1e-5);
  EXPECT_DOUBLE_EQ(c.permutation.p, 2.0 / 64);   // every subject favours b: at the floor
  EXPECT_DOUBLE_EQ(c.permutation.p_floor, 2.0 / 64);
  EXPECT_EQ(c.ci.n_clusters, 6u);
  EXPECT_GT(c.ci.ci_low, 2.0);
  EXPECT_LT(c.ci.ci_high, 7.5);
}

TEST(UnitComparison, TheTestsUseTheUnitMeansNotTheFrames) {
  // Unit means by hand: the t statistic over the 30 unit differences.
  const std::vector<PairedObservation> obs = fig8_like();
  const UnitComparison c = compare_units(obs);
  std::vector<double> d = unit_differences(aggregate_units(obs));
  ASSERT_EQ(d.size(), 30u);
  EXPECT_DOUBLE_EQ(c.t_test.t, paired_t_test(d).t);
  EXPECT_DOUBLE_EQ(c.ci.estimate, c.permutation.mean_difference);
}

TEST(UnitComparison, NoFinitePairsIsUndefinedNotACrash) {
  const UnitComparison c = compare_units({{"s", "s/u", NAN, 1.0}});
  EXPECT_EQ(c.units, 0);
  EXPECT_FALSE(c.permutation.valid());
  EXPECT_FALSE(c.ci.valid());
  EXPECT_TRUE(std::isnan(c.t_test.p));
}
