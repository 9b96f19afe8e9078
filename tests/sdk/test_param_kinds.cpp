// The parameter kinds beyond numbers, strings and lists (issue 14, step 2): enums bound to a
// C++ enum, std::chrono durations written with a unit, fixed-size Eigen vectors and pinhole
// intrinsics. Each converts from what a config writes, refuses bad values with a located
// problem naming the value and what was expected, and shows itself as `describe` does.
#include <gtest/gtest.h>

#include <chrono>

#include <Eigen/Core>

#include "perspecta/geometry.hpp"
#include "perspecta/host/node_instance.hpp"
#include "perspecta/param_binder.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace std::chrono_literals;

namespace {

enum class Mode { fast, exact };

class Kinds : public Node {
 public:
  void setup(Spec& s) override {
    s.param(mode_, "mode", "how", Mode::exact, {{Mode::fast, "fast"}, {Mode::exact, "exact"}});
    s.param(period_, "period", "between frames", std::chrono::milliseconds(33)).range(1ms, 1s);
    s.param(timeout_, "timeout", "whole seconds", std::chrono::seconds(2));
    s.param(span_, "span", "in seconds, any fraction", std::chrono::duration<double>(0.25));
    s.param(origin_, "origin_m", "a point", Eigen::Vector3d(0.6, 0.0, 0.5)).range(-5, 5);
    s.param(size_, "size", "width and height", Eigen::Vector2f(320, 240));
    s.param(K_, "intrinsics", "[fx, fy, cx, cy]", Intrinsics{500, 501, 320, 240, 640, 480});
  }
  void process(Context&) override {}

  Mode mode_ = Mode::fast;
  std::chrono::milliseconds period_{0};
  std::chrono::seconds timeout_{0};
  std::chrono::duration<double> span_{0};
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector2f size_ = Eigen::Vector2f::Zero();
  Intrinsics K_;
};

std::unique_ptr<NodeInstance> instance(Kinds* node) {
  return std::make_unique<NodeInstance>(std::unique_ptr<Node, NodeInstance::Deleter>(node, [](Node* n) { delete n; }),
                                        "kinds");
}

ParamMark at(int line, int column) { return ParamMark{"", line, column}; }

ParamSource list(std::vector<std::string> items, ParamMark m) {
  std::vector<ParamSource> v;
  for (auto& i : items) v.push_back(ParamSource::scalar(i, m));
  return ParamSource::list(std::move(v), m);
}

// The problems of binding one written value, as "line:col: key: message".
std::vector<std::string> problems_of(const std::string& key, ParamSource value) {
  auto inst = instance(new Kinds());
  ParamBinder b(inst->spec());
  b.set(key, std::move(value));
  std::vector<std::string> out;
  for (const auto& p : inst->assign(b.bind())) out.push_back(p.str());
  return out;
}

TEST(ParamKinds, DefaultsAreTheMembersUntilBoundAndDescribeAsWritten) {
  auto* k = new Kinds();
  auto inst = instance(k);
  EXPECT_EQ(k->mode_, Mode::exact);
  EXPECT_EQ(k->period_, 33ms);
  EXPECT_EQ(k->origin_, Eigen::Vector3d(0.6, 0.0, 0.5));
  const Spec& s = inst->spec();
  EXPECT_EQ(s.find_param("mode")->type(), ParamType::enumeration);
  EXPECT_EQ(s.find_param("mode")->allowed(), (std::vector<std::string>{"fast", "exact"}));
  EXPECT_STREQ(to_string(ParamType::enumeration), "enum");
  EXPECT_STREQ(to_string(ParamType::duration), "duration");
  auto shown = [&](const char* name) { return ParamSpec::format(*s.find_param(name)->default_value()); };
  EXPECT_EQ(shown("mode"), "exact");
  EXPECT_EQ(shown("period"), "33ms");
  EXPECT_EQ(shown("timeout"), "2s");
  EXPECT_EQ(shown("span"), "250ms");
  EXPECT_EQ(shown("origin_m"), "[0.6, 0, 0.5]");
  EXPECT_EQ(shown("size"), "[320, 240]");
  EXPECT_EQ(shown("intrinsics"), "[500, 501, 320, 240]");
  EXPECT_EQ(s.find_param("origin_m")->list_size(), 3u);
  EXPECT_EQ(s.find_param("intrinsics")->list_size(), 4u);
}

TEST(ParamKinds, WrittenValuesReachTheMembers) {
  auto* k = new Kinds();
  auto inst = instance(k);
  ParamBinder b(inst->spec());
  b.set("mode", ParamSource::scalar("fast"));
  b.set("period", ParamSource::scalar("0.5s"));
  b.set("timeout", ParamSource::scalar("2min"));
  b.set("span", ParamSource::scalar("1500 us"));
  b.set("origin_m", list({"1", "-2", "3.5"}, {}));
  b.set("size", list({"64", "48"}, {}));
  b.set("intrinsics", list({"575.816", "575.816", "320", "240"}, {}));
  const auto problems = inst->assign(b.bind());
  ASSERT_TRUE(problems.empty()) << problems.front().str();
  EXPECT_EQ(k->mode_, Mode::fast);
  EXPECT_EQ(k->period_, 500ms);
  EXPECT_EQ(k->timeout_, 120s);
  EXPECT_DOUBLE_EQ(k->span_.count(), 0.0015);
  EXPECT_EQ(k->origin_, Eigen::Vector3d(1, -2, 3.5));
  EXPECT_EQ(k->size_, Eigen::Vector2f(64, 48));
  EXPECT_EQ(k->K_.fx, 575.816);
  EXPECT_EQ(k->K_.cy, 240);
  EXPECT_EQ(k->K_.width, 640);   // not a parameter: the member's own
}

TEST(ParamKinds, DurationsReadEveryUnit) {
  const std::pair<const char*, std::chrono::nanoseconds> cases[] = {
      {"10ns", 10ns}, {"250us", 250us}, {"33ms", 33ms}, {"0.5s", 500ms}, {"2min", 120s}, {"1h", 3600s}, {"33 ms", 33ms}};
  for (const auto& [text, d] : cases) {
    const auto parsed = parse_duration(text);
    ASSERT_TRUE(parsed) << text;
    EXPECT_EQ(*parsed, d) << text;
  }
  for (const char* bad : {"33", "ms", "33 parsecs", "", "fast", "1e400s", " 5s"}) EXPECT_FALSE(parse_duration(bad)) << bad;
  EXPECT_EQ(format_duration(1500ms), "1500ms");
  EXPECT_EQ(format_duration(90s), "90s");
  EXPECT_EQ(format_duration(120s), "2min");
  EXPECT_EQ(format_duration(1ns), "1ns");
}

TEST(ParamKinds, BadValuesAreLocatedAndSayWhatWasExpected) {
  EXPECT_EQ(problems_of("mode", ParamSource::scalar("slow", at(4, 11))),
            std::vector<std::string>{"4:11: mode: 'slow' is not one of: fast, exact"});
  EXPECT_EQ(problems_of("period", ParamSource::scalar("33", at(5, 13))),
            std::vector<std::string>{
                "5:13: period: expected a duration with a unit (ns, us, ms, s, min, h), like 33ms, 0.5s or 2min, "
                "got '33'"});
  EXPECT_EQ(problems_of("period", ParamSource::scalar("2min", at(5, 13))),
            std::vector<std::string>{"5:13: period: 2min is above the maximum 1s (range 1ms .. 1s)"});
  EXPECT_EQ(problems_of("period", ParamSource::scalar("500us", at(5, 13))),
            std::vector<std::string>{"5:13: period: 500us is below the minimum 1ms (range 1ms .. 1s)"});
  EXPECT_EQ(problems_of("timeout", ParamSource::scalar("1500ms", at(6, 14))),
            std::vector<std::string>{"6:14: timeout: 1500ms is not a whole number of 1s"});
  EXPECT_EQ(problems_of("origin_m", list({"1", "2"}, at(7, 15))),
            std::vector<std::string>{"7:15: origin_m: expected a list of 3 numbers, got 2"});
  EXPECT_EQ(problems_of("origin_m", list({"1", "2", "9"}, at(7, 15))),
            std::vector<std::string>{"7:15: origin_m: element 2: 9 is above the maximum 5 (range -5 .. 5)"});
  EXPECT_EQ(problems_of("intrinsics", list({"0", "500", "320", "240"}, at(8, 17))),
            std::vector<std::string>{"8:17: intrinsics: the focal lengths fx, fy (the first two of [fx, fy, cx, cy]) "
                                     "must be positive, got [0, 500]"});
  EXPECT_EQ(problems_of("intrinsics", list({"500", "500", "320"}, at(8, 17))),
            std::vector<std::string>{"8:17: intrinsics: expected a list of 4 numbers, got 3"});
}

TEST(ParamKinds, TheHarnessTakesChronoValuesAndEnumNames) {
  auto* k = new Kinds();
  perspecta::testing::Harness h{std::unique_ptr<Node>(k)};
  h.param("period", ParamValue(std::chrono::milliseconds(40))).param("mode", "fast").open();
  EXPECT_EQ(k->period_, 40ms);
  EXPECT_EQ(k->mode_, Mode::fast);
  perspecta::testing::Harness bad(std::make_unique<Kinds>());
  bad.param("mode", "slow");
  EXPECT_THROW(bad.open(), InvalidInput);
}

}  // namespace
