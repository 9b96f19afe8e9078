// Role: evaluator. Compares estimates with the truth and reports figures on one output,
// `metrics`: per frame from evaluate() on every tick it runs, and the whole run's figures from
// final_metrics() at the end of the stream (metrics.jsonl marks these "final": true, which the
// A/B report lists as final metrics). An evaluator declares its inputs and parameters in
// configure(); the output is the role's:
//
//   class MyEvaluator : public perspecta::Evaluator {
//    public:
//     MyEvaluator() : Evaluator("per-frame accuracy") {}
//    protected:
//     void configure(Spec& s) override { s.input<VisibilityMatrix>("visibility", "S"); ... }
//     std::optional<Metrics> evaluate(Context& c) override { Metrics m; m.set("accuracy", ...); return m; }
//   };
//
// Its conformance suite: perspecta/testing/conformance/evaluator.hpp.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/node.hpp"

namespace perspecta {

class Evaluator : public Node {
 public:
  static constexpr const char* kRole = "evaluator";
  static constexpr const char* kMetricsPort = "metrics";

  void setup(Spec& s) final {
    configure(s);
    s.output<Metrics>(kMetricsPort, metrics_doc_);
  }

  void process(Context& c) final {
    if (std::optional<Metrics> m = evaluate(c)) c.emit(kMetricsPort, std::move(*m));
  }

  void finish(Context& c) final {
    if (std::optional<Metrics> m = final_metrics(c)) c.emit(kMetricsPort, std::move(*m));
  }

 protected:
  // `metrics_doc` describes the figures on `metrics` (per frame, and at the end when there are any).
  explicit Evaluator(std::string metrics_doc) : metrics_doc_(std::move(metrics_doc)) {}

  // Declares the description, the inputs and the parameters.
  virtual void configure(Spec& s) = 0;
  // One frame's figures (Metrics::index: the frame's), or nothing this tick (an evaluator that
  // collects until the end). Throw InvalidInput for inputs that cannot be compared.
  virtual std::optional<Metrics> evaluate(Context& c) = 0;
  // The whole run's figures at the end of the stream, or nothing (the default). A summary for
  // the log goes here too (Context::log).
  virtual std::optional<Metrics> final_metrics(Context&) { return std::nullopt; }

 private:
  std::string metrics_doc_;
};

}  // namespace perspecta
