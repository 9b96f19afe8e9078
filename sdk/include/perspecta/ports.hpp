// Typed port constants: a port's name, message type and description written once and
// used in both setup() and process(), so the two cannot disagree:
//
//   static constexpr perspecta::In<perspecta::HeadPoses> kHeads{"heads", "head poses"};
//   static constexpr perspecta::Out<perspecta::Metrics> kMetrics{"metrics", "per-frame metrics"};
//   void setup(Spec& s) override { s.input(kHeads); s.output(kMetrics); }
//   void process(Context& c) override { auto heads = c.get(kHeads); ... c.emit(kMetrics, m); }
//
// c.get(kHeads) returns std::shared_ptr<const HeadPoses>; c.emit(kMetrics, x) does not
// compile unless x is a Metrics (or a shared pointer to one).
#pragma once

namespace perspecta {

template <class T>
struct In {             // a required input
  const char* name;
  const char* doc = "";
};
template <class T>
struct OptionalIn {     // an input that may be unconnected or empty on a tick (get gives null)
  const char* name;
  const char* doc = "";
};
template <class T>
struct Out {
  const char* name;
  const char* doc = "";
};

}  // namespace perspecta
