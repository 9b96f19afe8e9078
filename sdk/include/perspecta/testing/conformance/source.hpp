// Conformance suite for the source role (roles/source.hpp). Any Source runs it by
// instantiating the value-parameterised suite once, in exactly one source file of its test
// executable:
//
//   #include "perspecta/testing/conformance/source.hpp"
//   using perspecta::testing::conformance::SourceCase;
//   using perspecta::testing::conformance::SourceConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, SourceConformance,
//       ::testing::Values(SourceCase{"mine", [] { return std::make_unique<MySource>(); }, 1,
//                                    {{"path", std::string("demos.csv")}}}),
//       perspecta::testing::conformance::source_case_name);
//
// The checks: no required input and at least one output; every tick before the end emits on
// some output; the stream ends after exactly `items` items and stays ended (later ticks emit
// nothing); ending the stream with finish() is quiet; two runs with the same seed emit the
// same messages.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "perspecta/roles/source.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct SourceCase {
  std::string name;                                  // test name suffix (letters, digits, _)
  std::function<std::unique_ptr<Source>()> make;
  std::int64_t items = 1;                            // items the stream holds
  std::map<std::string, ParamValue> params = {};     // parameters of every run
};

inline std::string source_case_name(const ::testing::TestParamInfo<SourceCase>& info) { return info.param.name; }

class SourceConformance : public ::testing::TestWithParam<SourceCase> {
 protected:
  std::unique_ptr<Harness> open_source(std::uint64_t seed = 7) const {
    auto h = std::make_unique<Harness>(GetParam().make(), "source_under_test");
    for (const auto& [k, v] : GetParam().params) h->param(k, v);
    h->seed(seed).open();
    return h;
  }
  // The content hashes of one tick's outputs (0 for an empty output), in declaration order.
  static std::vector<std::uint64_t> emitted(const Harness& h) {
    std::vector<std::uint64_t> out;
    for (const auto& p : h.spec().outputs()) {
      MessagePtr m = h.output_message(p.name);
      out.push_back(m ? m->content_hash() : 0);
    }
    return out;
  }
  static bool any(const std::vector<std::uint64_t>& hashes) {
    for (auto v : hashes)
      if (v) return true;
    return false;
  }
};

TEST_P(SourceConformance, DeclaresNoRequiredInputAndSomeOutput) {
  auto node = GetParam().make();
  ASSERT_TRUE(node);
  Spec spec;
  node->setup(spec);
  for (const auto& p : spec.inputs()) EXPECT_FALSE(p.required) << "a source has no required input: " << p.name;
  EXPECT_FALSE(spec.outputs().empty()) << "a source emits something";
}

TEST_P(SourceConformance, EndsAfterItsItemsAndStaysEnded) {
  auto h = open_source();
  std::int64_t items = 0;
  while (items <= GetParam().items && h->tick()) {
    EXPECT_TRUE(any(emitted(*h))) << "item " << items << ": a tick before the end emitted nothing";
    ++items;
  }
  EXPECT_EQ(items, GetParam().items) << "items before the end of the stream";
  EXPECT_FALSE(any(emitted(*h))) << "the tick that ends the stream emits nothing";
  EXPECT_FALSE(h->tick()) << "an ended stream stays ended";
  EXPECT_FALSE(any(emitted(*h)));
  h->finish();
}

TEST_P(SourceConformance, DeterministicForASeed) {
  auto run = [&] {
    auto h = open_source(1234);
    std::vector<std::vector<std::uint64_t>> ticks;
    for (std::int64_t t = 0; t <= GetParam().items && h->tick(); ++t) ticks.push_back(emitted(*h));
    h->finish();
    return ticks;
  };
  const auto a = run();
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, run()) << "two runs with the same seed emitted different messages";
}

}  // namespace perspecta::testing::conformance
