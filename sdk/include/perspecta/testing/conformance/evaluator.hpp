// Conformance suite for the evaluator role (roles/evaluator.hpp). Any Evaluator runs it by
// instantiating the value-parameterised suite once, in exactly one source file of its test
// executable, with a function that pushes the inputs of frame t:
//
//   #include "perspecta/testing/conformance/evaluator.hpp"
//   using perspecta::testing::conformance::EvaluatorCase;
//   using perspecta::testing::conformance::EvaluatorConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, EvaluatorConformance,
//       ::testing::Values(EvaluatorCase{"mine", [] { return std::make_unique<MyEvaluator>(); },
//                                       [](perspecta::testing::Harness& h, int t) { h.push("sides", ...); }}),
//       perspecta::testing::conformance::evaluator_case_name);
//
// The checks: the role's one output `metrics` (a Metrics); every frame's metrics (when the
// evaluator reports per frame) name each figure once, with a name, and hold no infinity (NaN =
// undefined); at the end of the stream the final metrics, when there are any, follow the same
// rules, and an evaluator that reports only at the end reports there; ending a stream that
// carried no frame is quiet or an InvalidInput, never another failure; two runs give the same
// figures.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/roles/evaluator.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct EvaluatorCase {
  std::string name;                                     // test name suffix (letters, digits, _)
  std::function<std::unique_ptr<Evaluator>()> make;
  std::function<void(Harness&, int)> feed;              // pushes the inputs of frame t
  std::map<std::string, ParamValue> params = {};        // parameters of every run
  int frames = 3;                                       // frames fed before the end of the stream
  bool per_frame = true;                                // metrics on every frame (false: only at the end)
};

inline std::string evaluator_case_name(const ::testing::TestParamInfo<EvaluatorCase>& info) {
  return info.param.name;
}

// The problem with one Metrics message in words, or "".
inline std::string metrics_problem(const Metrics& m) {
  if (m.values.empty()) return "no figure";
  std::set<std::string> names;
  for (const auto& [name, v] : m.values) {
    if (name.empty()) return "a figure without a name";
    if (!names.insert(name).second) return "'" + name + "' reported twice";
    if (std::isinf(v)) return "'" + name + "' is infinite (NaN means undefined)";
  }
  return "";
}

class EvaluatorConformance : public ::testing::TestWithParam<EvaluatorCase> {
 protected:
  std::unique_ptr<Harness> open_evaluator() const {
    auto h = std::make_unique<Harness>(GetParam().make(), "evaluator_under_test");
    for (const auto& [k, v] : GetParam().params) h->param(k, v);
    h->open();
    return h;
  }
  // Every frame's metrics and, last, the final ones (a null pointer when there are none).
  std::vector<std::shared_ptr<const Metrics>> run() const {
    auto h = open_evaluator();
    std::vector<std::shared_ptr<const Metrics>> out;
    for (int t = 0; t < GetParam().frames; ++t) {
      GetParam().feed(*h, t);
      h->tick();
      out.push_back(h->output<Metrics>(Evaluator::kMetricsPort));
    }
    h->end_stream();
    out.push_back(h->output<Metrics>(Evaluator::kMetricsPort));
    h->close();
    return out;
  }
};

TEST_P(EvaluatorConformance, DeclaresTheRoleOutput) {
  auto node = GetParam().make();
  ASSERT_TRUE(node);
  Spec spec;
  node->setup(spec);
  const PortSpec* metrics = spec.find_output(Evaluator::kMetricsPort);
  ASSERT_NE(metrics, nullptr) << "an evaluator declares the output 'metrics'";
  EXPECT_EQ(metrics->type, std::string(Metrics::kType));
  EXPECT_FALSE(spec.inputs().empty()) << "an evaluator compares inputs";
}

TEST_P(EvaluatorConformance, FrameMetricsAreWellFormed) {
  const auto out = run();
  for (int t = 0; t < GetParam().frames; ++t) {
    const auto& m = out[std::size_t(t)];
    if (!GetParam().per_frame) {
      EXPECT_FALSE(m) << "frame " << t << ": metrics from an evaluator that reports only at the end";
      continue;
    }
    ASSERT_TRUE(m) << "frame " << t << ": no metrics";
    EXPECT_EQ(metrics_problem(*m), "") << "frame " << t;
  }
}

TEST_P(EvaluatorConformance, FinalMetricsAtTheEnd) {
  const auto out = run();
  const auto& final_metrics = out.back();
  if (!GetParam().per_frame) ASSERT_TRUE(final_metrics) << "an evaluator that reports only at the end reports there";
  if (final_metrics) EXPECT_EQ(metrics_problem(*final_metrics), "") << "final metrics";
}

TEST_P(EvaluatorConformance, AStreamWithoutFramesEndsQuietlyOrClearly) {
  auto h = open_evaluator();
  try {
    h->end_stream();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("evaluator_under_test"), std::string::npos)
        << "the error names the node: " << e.what();
  }
  h->close();
}

TEST_P(EvaluatorConformance, DeterministicFigures) {
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(bool(a[k]), bool(b[k])) << "call " << k;
    if (a[k]) EXPECT_EQ(a[k]->content_hash(), b[k]->content_hash()) << "call " << k << ": the figures differ";
  }
}

}  // namespace perspecta::testing::conformance
