// Typed port constants (issue 14): one declaration used by setup() and process().
#include <gtest/gtest.h>

#include "perspecta/messages.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {

// Counts heads into a metric; an optional objects input adds their count.
class CountHeads : public Node {
 public:
  static constexpr In<HeadPoses> kHeads{"heads", "the head poses"};
  static constexpr OptionalIn<Objects> kObjects{"objects", "objects to add to the count"};
  static constexpr Out<Metrics> kMetrics{"metrics", "heads (+ objects)"};

  void setup(Spec& s) override {
    s.input(kHeads);
    s.input(kObjects);
    s.output(kMetrics);
  }
  void process(Context& c) override {
    std::shared_ptr<const HeadPoses> heads = c.get(kHeads);
    std::shared_ptr<const Objects> objects = c.get(kObjects);   // null when absent
    Metrics m;
    m.set("count", double(heads->heads.size() + (objects ? objects->objects.size() : 0)));
    c.emit(kMetrics, std::move(m));
  }
};

// Emits through a shared pointer (the other form emit takes).
class SharedEmit : public Node {
 public:
  static constexpr Out<Metrics> kOut{"out"};
  void setup(Spec& s) override { s.output(kOut); }
  void process(Context& c) override { c.emit(kOut, std::make_shared<Metrics>()); }
};

TEST(TypedPorts, DeclareNameTypeDocAndRequiredness) {
  perspecta::testing::Harness h(std::make_unique<CountHeads>());
  ASSERT_EQ(h.spec().inputs().size(), 2u);
  const PortSpec* heads = h.spec().find_input("heads");
  ASSERT_TRUE(heads);
  EXPECT_EQ(heads->type, std::string(HeadPoses::kType));
  EXPECT_EQ(heads->doc, "the head poses");
  EXPECT_TRUE(heads->required);
  const PortSpec* objects = h.spec().find_input("objects");
  ASSERT_TRUE(objects);
  EXPECT_FALSE(objects->required);
  const PortSpec* out = h.spec().find_output("metrics");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->type, std::string(Metrics::kType));
}

TEST(TypedPorts, GetAndEmitUseTheDeclaredType) {
  perspecta::testing::Harness h(std::make_unique<CountHeads>());
  h.open();
  auto heads = std::make_shared<HeadPoses>();
  heads->heads.resize(2);
  h.push("heads", heads);
  h.tick();
  EXPECT_EQ(h.output<Metrics>("metrics")->values.at(0).second, 2.0);
  auto objects = std::make_shared<Objects>();
  objects->objects.resize(3);
  h.push("heads", heads).push("objects", objects);
  h.tick();
  EXPECT_EQ(h.output<Metrics>("metrics")->values.at(0).second, 5.0);
}

TEST(TypedPorts, EmitTakesASharedPointer) {
  perspecta::testing::Harness h(std::make_unique<SharedEmit>());
  h.open();
  h.tick();
  EXPECT_TRUE(h.output<Metrics>("out"));
}

}  // namespace
