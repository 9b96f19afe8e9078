// ParamBinder: one path from a written value to a node's member, with located problems,
// used by the graph loader, nested nodes and the harness (issue 14, step 1).
#include <gtest/gtest.h>

#include <fstream>

#include "perspecta/messages.hpp"
#include "perspecta/host/node_instance.hpp"
#include "perspecta/param_binder.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

using namespace perspecta;

namespace {

class Knobs : public Node {
 public:
  void setup(Spec& s) override {
    s.input<Objects>("objects");
    s.param(offset_, "offset", "added", 1.0).range(-10, 10);
    s.param(count_, "count", "how many", 2);
    s.param(enabled_, "enabled", "on", true);
    s.param(mode_, "mode", "how", "a").choices({"a", "b"});
    s.param(size_, "size", "x y z", std::vector<double>{1, 2, 3}).size(3);
    s.param(ports_, "ports", "more inputs", std::vector<std::string>{}).input_ports();
    s.param(path_, "path", "a file", "").required().input_file();
  }
  void process(Context&) override {}

  double offset_ = 0;
  int count_ = 0;
  bool enabled_ = false;
  std::string mode_;
  std::vector<double> size_;
  std::vector<std::string> ports_;
  std::string path_;
};

std::unique_ptr<NodeInstance> instance(Node* node) {
  return std::make_unique<NodeInstance>(std::unique_ptr<Node, NodeInstance::Deleter>(node, [](Node* n) { delete n; }),
                                        "knobs");
}

ParamMark at(int line, int column) { return ParamMark{"", line, column}; }

BindOptions owned_by(const std::string& kind) {
  BindOptions o;
  o.owner = kind;
  return o;
}

// An absolute path of a readable file, for the input_file parameter (ctest runs the
// cases in another folder than the build's).
std::string a_file() {
  static const std::string path = [] {
    const auto f = perspecta::testing::fresh_test_dir("sdk", "param-binder") / "a.txt";
    std::ofstream(f) << "x\n";
    return f.string();
  }();
  return path;
}

TEST(ParamBinder, ConvertsWrittenValuesAndTakesDefaultsForTheRest) {
  auto* knobs = new Knobs();
  auto inst = instance(knobs);
  ParamBinder b(inst->spec(), owned_by("test.knobs"));
  b.set("offset", ParamSource::scalar("2.5", at(3, 13)), at(3, 5));
  b.set("enabled", ParamSource::scalar("off", at(4, 14)), at(4, 5));
  b.set("size", ParamSource::from_text("[4, 5, 6]"));
  b.set("path", ParamSource::scalar(a_file()));
  const BindResult r = b.bind();
  ASSERT_TRUE(r.ok()) << r.problems.front().str();
  EXPECT_TRUE(inst->assign(r).empty());
  EXPECT_EQ(knobs->offset_, 2.5);
  EXPECT_FALSE(knobs->enabled_);
  EXPECT_EQ(knobs->size_, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(knobs->count_, 2);   // the default
  EXPECT_EQ(std::get<std::int64_t>(inst->resolved().at("count")), 2);
}

TEST(ParamBinder, EveryProblemIsLocatedAtItsValueWithTheKeyAndWhatWasExpected) {
  auto inst = instance(new Knobs());
  ParamBinder b(inst->spec(), owned_by("test.knobs"));
  b.set("offset", ParamSource::scalar("abc", at(10, 15), "'abc'"), at(10, 7));
  b.set("count", ParamSource::scalar("2.5", at(11, 14)), at(11, 7));
  b.set("mode", ParamSource::scalar("c", at(12, 13)), at(12, 7));
  b.set("size", ParamSource::list({ParamSource::scalar("1")}, at(13, 13)), at(13, 7));
  b.set("ofset", ParamSource::scalar("1", at(14, 14)), at(14, 7));
  const BindResult r = b.bind();
  std::vector<std::string> got;
  for (const auto& p : r.problems) got.push_back(p.str());
  EXPECT_EQ(got, (std::vector<std::string>{
                     "14:7: ofset: unknown parameter 'ofset' of test.knobs (did you mean 'offset'?); parameters: "
                     "offset, count, enabled, mode, size, ports, path",
                     "10:15: offset: expected a number, got 'abc'",
                     "11:14: count: expected an integer, got '2.5'",
                     "12:13: mode: 'c' is not one of: a, b",
                     "13:13: size: expected a list of 3 numbers, got 1",
                     "path: required parameter is missing (a file)",
                 }));
  EXPECT_EQ(r.problems[1].value, "abc");
  EXPECT_EQ(r.failed, (std::set<std::string>{"ofset", "offset", "count", "mode", "size", "path"}));
}

TEST(ParamBinder, AValueWithoutAPlaceIsLocatedAtItsKeyAndACommandLineValueNamesTheArgument) {
  auto inst = instance(new Knobs());
  ParamBinder b(inst->spec());
  b.set("offset", ParamSource::scalar("11"), at(5, 3));
  const ParamMark arg{"--set knobs.count=x"};
  b.set("count", ParamSource::from_text("x", arg), arg);
  const BindResult r = b.bind();
  ASSERT_GE(r.problems.size(), 2u);
  EXPECT_EQ(r.problems[0].str(), "5:3: offset: 11 is above the maximum 10 (range -10 .. 10)");
  EXPECT_EQ(r.problems[1].str(), "--set knobs.count=x: count: expected an integer, got 'x'");
}

TEST(ParamBinder, WhatBindsIsAssignedEvenWhenAnotherParameterHasAProblem) {
  auto* knobs = new Knobs();
  auto inst = instance(knobs);
  ParamBinder b(inst->spec());
  b.set("offset", ParamSource::scalar("abc"));
  b.set("ports", ParamSource::from_text("[left, right]"));
  b.set("path", ParamSource::scalar(a_file()));
  const auto problems = inst->assign(b.bind());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].key, "offset");
  EXPECT_EQ(knobs->offset_, 1.0);   // keeps its default
  EXPECT_EQ(knobs->ports_, (std::vector<std::string>{"left", "right"}));
  EXPECT_TRUE(inst->spec().find_input("left"));    // the named ports exist: no follow-on errors
  EXPECT_TRUE(inst->spec().find_input("right"));
}

TEST(ParamBinder, APortNamedTwiceOrDeclaredIsLocatedAtItsParameter) {
  auto inst = instance(new Knobs());
  ParamBinder b(inst->spec());
  b.set("ports", ParamSource::from_text("[objects]", at(7, 12)), at(7, 5));
  b.set("path", ParamSource::scalar(a_file()));
  const auto problems = inst->assign(b.bind());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].str(), "7:5: ports: 'objects' is already an input port (named twice, or declared)");
}

TEST(ParamBinder, InputPathsAreResolvedByTheHostAndChecked) {
  auto inst = instance(new Knobs());
  BindOptions options;
  options.resolve_path = [](const std::string& p, std::string*) -> std::optional<std::string> {
    return "/nonexistent-root/" + p;
  };
  ParamBinder b(inst->spec(), options);
  b.set("path", ParamSource::scalar("x.bin", at(2, 9)));
  const BindResult r = b.bind();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].str(), "2:9: path: file not found: /nonexistent-root/x.bin");
}

// A nested node with a free text and a real: what a round trip through text would change.
class Texts : public Node {
 public:
  void setup(Spec& s) override {
    s.param(label_, "label", "any text", "");
    s.param(gain_, "gain", "a real", 1.0);
  }
  void process(Context&) override {}
  std::string label_;
  double gain_ = 0;
};

// A node with a nested node of another kind (test.knobs unless told) and that node's parameter table.
class Outer : public Node {
 public:
  explicit Outer(std::string inner_kind = "test.knobs") : inner_kind_(std::move(inner_kind)) {}
  void setup(Spec& s) override {
    s.param(inner_, "inner", "the inner kind", inner_kind_).nested_node("node");
    s.param(inner_params_, "inner_params", "its parameters", ParamTable{}).nested_params("inner");
  }
  void process(Context&) override {}
  std::string inner_kind_, inner_;
  ParamTable inner_params_;
};

class KnobsOnly : public NestedPlugins {
 public:
  std::optional<std::string> role_of(const std::string& kind, std::string* why) const override {
    if (kind == "test.knobs" || kind == "test.texts") return std::string("node");
    if (kind == "test.judge") return std::string("spatial_judge");
    *why = "unknown plugin '" + kind + "'";
    return std::nullopt;
  }
  std::unique_ptr<NodeInstance> probe(const std::string& kind) const override {
    if (kind == "test.texts") return instance(new Texts());
    return kind == "test.knobs" ? instance(new Knobs()) : nullptr;
  }
};

TEST(ParamBinder, ANestedTableIsBoundAgainstTheNestedSpecAndItsProblemsLocated) {
  auto* outer = new Outer();
  auto inst = instance(outer);
  const KnobsOnly plugins;
  BindOptions options;
  options.owner = "test.outer";
  options.plugins = &plugins;
  ParamBinder b(inst->spec(), options);
  b.set("inner_params",
        ParamSource::table({{"offset", at(6, 7), ParamSource::scalar("99", at(6, 15))},
                            {"path", at(7, 7), ParamSource::scalar(a_file(), at(7, 13))}},
                           at(5, 5)),
        at(5, 3));
  BindResult r = b.bind();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].str(), "6:15: inner_params.offset: 99 is above the maximum 10 (range -10 .. 10)");

  ParamBinder missing(inst->spec(), options);
  missing.set("inner_params", ParamSource::table({}, at(5, 5)), at(5, 3));
  r = missing.bind();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].str(), "5:5: inner_params.path: required parameter is missing (a file)");

  ParamBinder good(inst->spec(), options);
  good.set("inner_params", ParamSource::table({{"path", {}, ParamSource::scalar(a_file())}}));
  r = good.bind();
  ASSERT_TRUE(r.ok()) << r.problems.front().str();
  EXPECT_TRUE(inst->assign(r).empty());
  EXPECT_EQ(outer->inner_params_, (ParamTable{{"path", a_file()}}));
}

TEST(ParamBinder, ANestedKindOfTheWrongRoleOrUnknownIsAProblem) {
  auto inst = instance(new Outer());
  const KnobsOnly plugins;
  BindOptions options;
  options.plugins = &plugins;
  ParamBinder b(inst->spec(), options);
  b.set("inner", ParamSource::scalar("test.judge", at(3, 12)));
  BindResult r = b.bind();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].str(), "3:12: inner: plugin 'test.judge' has role spatial_judge, expected node");
  ParamBinder unknown(inst->spec(), options);
  unknown.set("inner", ParamSource::scalar("test.nope", at(3, 12)));
  r = unknown.bind();
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].str(), "3:12: inner: unknown plugin 'test.nope'");
}

TEST(ParamBinder, YamlScalarsConvertAsTheLoaderReadsThem) {
  Spec s;
  bool b = false;
  std::int64_t i = 0;
  double d = 0;
  s.param(b, "b", "", false);
  s.param(i, "i", "", std::int64_t(0));
  s.param(d, "d", "", 0.0);
  std::string err;
  for (const char* t : {"true", "True", "yes", "on", "y"})
    EXPECT_TRUE(std::get<bool>(*convert_param(*s.find_param("b"), ParamSource::scalar(t), &err))) << t;
  EXPECT_FALSE(convert_param(*s.find_param("b"), ParamSource::scalar("maybe"), &err));
  EXPECT_EQ(err, "expected true or false, got 'maybe'");
  EXPECT_EQ(std::get<std::int64_t>(*convert_param(*s.find_param("i"), ParamSource::scalar("-42"), &err)), -42);
  EXPECT_EQ(std::get<std::int64_t>(*convert_param(*s.find_param("i"), ParamSource::scalar("0x10"), &err)), 16);
  EXPECT_FALSE(convert_param(*s.find_param("i"), ParamSource::scalar("99999999999999999999"), &err));
  EXPECT_FALSE(convert_param(*s.find_param("i"), ParamSource::scalar("1e3"), &err));
  EXPECT_EQ(std::get<double>(*convert_param(*s.find_param("d"), ParamSource::scalar("1e3"), &err)), 1000.0);
  EXPECT_TRUE(std::isinf(std::get<double>(*convert_param(*s.find_param("d"), ParamSource::scalar(".inf"), &err))));
  EXPECT_FALSE(convert_param(*s.find_param("d"), ParamSource::list({}), &err));
  EXPECT_EQ(err, "expected a number, got a list");
}

// The harness binds through the same binder: a nested table's problem at open, named.
TEST(ParamBinder, TheHarnessBindsNestedTablesOfProvidedKinds) {
  perspecta::testing::Harness h(std::make_unique<Outer>(), "outer");
  h.param("inner_params", ParamValue(ParamTable{{"offset", 99.0}, {"path", a_file()}}))
      .provide("test.knobs", [] { return std::make_unique<Knobs>(); });
  try {
    h.open();
    ADD_FAILURE() << "the nested offset out of range was not reported";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("inner_params.offset: 99 is above the maximum 10"), std::string::npos)
        << e.what();
  }
}

}  // namespace

// ---- nested tables are typed values with marks, never text (issue 14, step 1) ----

TEST(ParamBinder, ANestedTableKeepsEachValuesTypeAndWhereItWasWritten) {
  auto* outer = new Outer("test.texts");
  auto inst = instance(outer);
  const KnobsOnly plugins;
  BindOptions options;
  options.plugins = &plugins;
  options.file = "/configs/graph.yaml";
  ParamBinder b(inst->spec(), options);
  // Text that reads as a list, and a real with more digits than a formatted number keeps.
  b.set("inner_params",
        ParamSource::table({{"label", at(6, 7), ParamSource::scalar("[not, a list]", at(6, 14))},
                            {"gain", at(7, 7), ParamSource::scalar("0.12345678901234567", at(7, 13))}},
                           at(5, 5)),
        at(5, 3));
  const BindResult r = b.bind();
  ASSERT_TRUE(r.ok()) << r.problems.front().str();
  ASSERT_TRUE(inst->assign(r).empty());
  const ParamTable& t = outer->inner_params_;
  ASSERT_EQ(t.size(), 2u);
  ASSERT_TRUE(t.find("label") && t.find("gain"));
  EXPECT_EQ(std::get<std::string>(t.find("label")->value), "[not, a list]");
  EXPECT_EQ(std::get<double>(t.find("gain")->value), 0.12345678901234567);
  EXPECT_EQ(t.find("gain")->mark.origin, "/configs/graph.yaml");
  EXPECT_EQ(t.find("gain")->mark.line, 7);
  EXPECT_EQ(t.find("gain")->mark.column, 13);

  // The host binds the nested node from those values: they arrive as they were written.
  auto* texts = new Texts();
  auto nested = instance(texts);
  bind_table(*nested, "test.texts", t, "outer.inner", &plugins);
  EXPECT_EQ(texts->label_, "[not, a list]");
  EXPECT_EQ(texts->gain_, 0.12345678901234567);
}

TEST(ParamBinder, AProblemTheHostFindsInANestedTableNamesFileLineAndColumn) {
  ParamTable t;
  t.set("gain", "lots", ParamMark{"/configs/graph.yaml", 7, 13}).set("label", "x");
  auto nested = instance(new Texts());
  try {
    bind_table(*nested, "test.texts", t, "outer.inner");
    ADD_FAILURE() << "a text for a real was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "outer.inner (test.texts): invalid parameters:\n"
                 "  /configs/graph.yaml:7:13: gain: expected a number, got lots");
  }
}

TEST(ParamTable, KeysAreUniqueSortedAndEqualityIgnoresMarks) {
  ParamTable a{{"b", std::int64_t{2}}, {"a", std::string("x")}};
  a.set("b", 3);   // replaces
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.begin()->key, "a");
  EXPECT_EQ(std::get<std::int64_t>(a.find("b")->value), 3);
  ParamTable b;
  b.set("a", "x", ParamMark{"f.yaml", 1, 2}).set("b", 3);
  EXPECT_TRUE(a == b);
  b.set("c", ParamTable{{"inner", 1.5}});
  EXPECT_FALSE(a == b);
  EXPECT_EQ(ParamSpec::format(ParamValue(b)), "{a: x, b: 3, c: {inner: 1.5}}");
}
