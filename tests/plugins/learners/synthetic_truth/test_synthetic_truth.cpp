#include <gtest/gtest.h>

#include "perspecta/learning/synthetic_underlying_source.hpp"
#include "perspecta/testing/harness.hpp"

TEST(SyntheticUnderlying, EmitsTheTaskOnceInTheLearnersColumns) {
  perspecta::testing::Harness h(std::make_unique<perspecta::SyntheticUnderlyingTrajectory>());
  h.open();
  EXPECT_TRUE(h.tick());
  auto t = h.output<perspecta::Trajectory>("trajectory");
  ASSERT_TRUE(t);
  const auto samples = perspecta::sensors::underlying_trajectory();
  ASSERT_EQ(t->samples.rows(), Eigen::Index(samples.size()));
  EXPECT_EQ(t->dims, (std::vector<std::string>{"x", "y", "z", "roll", "pitch", "yaw"}));
  EXPECT_EQ(t->t.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); i += 30) {
    EXPECT_EQ(t->samples.row(Eigen::Index(i)).head(3).transpose(), samples[i].T_K_O.translation());
    EXPECT_EQ(t->samples.row(Eigen::Index(i)).tail(3).transpose(), perspecta::sensors::rpy_of(samples[i].T_K_O.linear()));
  }
  EXPECT_FALSE(h.tick());
}

// The source role's conformance suite (perspecta/testing/conformance/source.hpp).
#include "perspecta/testing/conformance/source.hpp"

using perspecta::testing::conformance::SourceConformance;

INSTANTIATE_TEST_SUITE_P(SyntheticUnderlying, SourceConformance,
                         ::testing::Values(perspecta::testing::conformance::SourceCase{
                             "underlying", [] { return std::make_unique<perspecta::SyntheticUnderlyingTrajectory>(); }}),
                         perspecta::testing::conformance::source_case_name);
