// Variants that swap a plugin (issue 17): clean parameters, diagnostics at their real line
// in the original file naming the variant, and every failing variant reported.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "yaml_place.hpp"

namespace fs = std::filesystem;
using perspecta_test::place_of;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

// The issue's example on the test plugins: the base node has parameters the swapped-in
// plugin does not know (test.noise's sigma; test.scale has only factor).
const std::string kBase =
    "perspecta: 1\n"
    "nodes:\n"
    "  count: { plugin: test.counter, params: { frames: 4 } }\n"
    "  f:\n"
    "    plugin: test.noise\n"
    "    inputs: { in: count.value }\n"
    "    params: { sigma: 2 }\n"
    "  m: { plugin: test.metric, inputs: { in: f.out } }\n";

fs::path write_config(const std::string& name, const std::string& text) {
  return perspecta_test::write_config("variants-" + name, text);
}

// Runs one variant of `text` (written as config `name`); the run directory is `*out`.
perspecta_test::CommandResult run_variant(const std::string& name, const std::string& text, const std::string& variant,
                                          fs::path* out) {
  const fs::path g = write_config(name, text);
  *out = g.parent_path() / "run";
  return run_perspecta("run " + g.string() + " --variant " + variant + " --out " + out->string() + " --quiet");
}

nlohmann::json node_of(const fs::path& run_dir, const std::string& name) {
  const auto run = nlohmann::json::parse(slurp(run_dir / "run.json"));
  for (const auto& n : run["nodes"])
    if (n["name"] == name) return n;
  return {};
}

TEST(PluginSwap, ReplacesTheBaseParamsSoTheExampleValidatesAndRuns) {
  const std::string text = kBase +
                           "variants:\n"
                           "  noisy: {}\n"
                           "  scaled: { f: { plugin: test.scale, params: { factor: 3 } } }\n";
  const fs::path g = write_config("swap", text);
  const auto v = run_perspecta("validate " + g.string());
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("valid (3 nodes, 2 variants)"), std::string::npos) << v.out;
  const fs::path dir = g.parent_path();
  const auto ab = run_perspecta("ab " + g.string() + " --out " + (dir / "ab").string() + " --quiet");
  ASSERT_EQ(ab.exit_code, 0) << ab.err;
  const auto scaled = node_of(dir / "ab" / "variants" / "scaled", "f");
  EXPECT_EQ(scaled["plugin"], "test.scale");
  EXPECT_EQ(scaled["params"], (nlohmann::json{{"factor", "3"}}));
  // The counter emits 0, 1, 2, 3: scaled by 3.
  const auto metrics = slurp(dir / "ab" / "variants" / "scaled" / "metrics.jsonl");
  EXPECT_NE(metrics.find("\"value\":9.0"), std::string::npos) << metrics;
}

TEST(PluginSwap, WithoutParamsTheNewPluginStartsFromItsDefaults) {
  fs::path out;
  const auto r = run_variant("defaults", kBase + "variants:\n  scaled: { f: { plugin: test.scale } }\n", "scaled", &out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(node_of(out, "f")["params"], (nlohmann::json{{"factor", "1"}}));
}

TEST(PluginSwap, ParamsMergeKeepsTheOldDeepMerge) {
  const std::string text = kBase + "variants:\n  merged: { f: { plugin: test.scale, params_merge: true } }\n";
  const fs::path g = write_config("merge", text);
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // The inherited parameter is reported where it is written: the base graph's line.
  EXPECT_NE(r.err.find(g.string() + ":" + place_of(text, "sigma") +
                       ": variant 'merged': nodes.f.params.sigma: unknown parameter 'sigma' of test.scale"),
            std::string::npos)
      << r.err;
}

TEST(PluginSwap, ParamsMergeMustBeTrueOrFalse) {
  const std::string text = kBase + "variants:\n  merged: { f: { plugin: test.scale, params_merge: maybe } }\n";
  const fs::path g = write_config("merge-bad", text);
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(":" + place_of(text, "maybe") + ": variants.merged.f.params_merge: expected true or false"),
            std::string::npos)
      << r.err;
}

TEST(VariantMerge, AVariantKeepingThePluginStillMerges) {
  const std::string text =
      "perspecta: 1\n"
      "nodes:\n"
      "  count: { plugin: test.counter }\n"
      "  add: { plugin: test.add, inputs: { a: count.value }, params: { offset: 5, mode: sum } }\n"
      "variants:\n"
      "  product: { add: { plugin: test.add, params: { mode: product } } }\n";
  fs::path out;
  const auto r = run_variant("keep", text, "product", &out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto params = node_of(out, "add")["params"];
  EXPECT_EQ(params["offset"], "5");
  EXPECT_EQ(params["mode"], "product");
}

TEST(VariantDiagnostics, AWrongParameterIsReportedAtItsLineWithTheVariantsName) {
  const std::string text = kBase +
                           "variants:\n"
                           "  scaled:\n"
                           "    f:\n"
                           "      plugin: test.scale\n"
                           "      params:\n"
                           "        factr: 3\n";
  const fs::path g = write_config("wrong", text);
  for (const std::string cmd : {"validate ", "run ", "ab "}) {
    const auto r = run_perspecta(cmd + g.string() + (cmd == "validate " ? "" : " --quiet --out " + (g.parent_path() / "out").string()));
    EXPECT_EQ(r.exit_code, 2) << cmd << r.err;
    EXPECT_NE(r.err.find(g.string() + ":" + place_of(text, "factr") +
                         ": variant 'scaled': nodes.f.params.factr: unknown parameter 'factr' of test.scale "
                         "(did you mean 'factor'?)"),
              std::string::npos)
        << cmd << r.err;
    EXPECT_FALSE(fs::exists(g.parent_path() / "out")) << cmd << "ran although a variant is invalid";
  }
}

TEST(VariantDiagnostics, AWrongValueIsReportedAtTheValue) {
  const std::string text = kBase + "variants:\n  scaled: { f: { plugin: test.scale, params: { factor: lots } } }\n";
  const fs::path g = write_config("value", text);
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":" + place_of(text, "lots") + ": variant 'scaled': nodes.f.params.factor: expected a number"),
            std::string::npos)
      << r.err;
}

TEST(VariantDiagnostics, EveryBrokenVariantIsReportedBeforeAnythingRuns) {
  const std::string text = kBase +
                           "variants:\n"
                           "  good: {}\n"
                           "  first: { f: { plugin: test.scale, params: { factr: 3 } } }\n"
                           "  second: { f: { params: { sigma: -1 } } }\n"
                           "  third: { f: { plugin: test.nope } }\n";
  const fs::path g = write_config("several", text);
  const fs::path out = g.parent_path() / "ab";
  for (const std::string cmd : {"ab ", "validate ", "run "}) {
    const auto r = run_perspecta(cmd + g.string() + (cmd == "validate " ? "" : " --quiet --out " + out.string()));
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_NE(r.err.find(":" + place_of(text, "factr") + ": variant 'first': nodes.f.params.factr"), std::string::npos)
        << cmd << r.err;
    EXPECT_NE(r.err.find(":" + place_of(text, "-1") + ": variant 'second': nodes.f.params.sigma: -1 is below the minimum 0"),
              std::string::npos)
        << cmd << r.err;
    EXPECT_NE(r.err.find(":" + place_of(text, "test.nope") + ": variant 'third': nodes.f.plugin: unknown plugin 'test.nope'"),
              std::string::npos)
        << cmd << r.err;
    EXPECT_NE(r.err.find("3 errors; nothing was run"), std::string::npos) << cmd << r.err;
    EXPECT_FALSE(fs::exists(out)) << cmd;
  }
}

TEST(VariantDiagnostics, AnErrorOfTheBaseGraphIsNotRepeatedPerVariant) {
  const std::string text =
      "perspecta: 1\n"
      "nodes:\n"
      "  count: { plugin: test.counter, params: { frames: -3 } }\n"
      "  m: { plugin: test.metric, inputs: { in: count.value } }\n"
      "variants:\n  a: {}\n  b: {}\n";
  const auto r = run_perspecta("validate " + write_config("base-error", text).string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":" + place_of(text, "-3") + ": nodes.count.params.frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 error; nothing was run"), std::string::npos) << r.err;
}

const std::string kSweep =
    "perspecta: 1\n"
    "nodes:\n"
    "  count: { plugin: test.counter, params: { frames: 3 } }\n"
    "  add: { plugin: test.add, inputs: { a: count.value }, params: { enabled: true } }\n"
    "  m: { plugin: test.metric, inputs: { in: add.sum } }\n";

TEST(Sweep, EachValueIsReallyApplied) {
  fs::path out;
  const auto r =
      run_variant("sweep", kSweep + "sweep: { node: add, param: enabled, values: [true, false] }\n", "enabled=false", &out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(node_of(out, "add")["params"]["enabled"], "false");
}

TEST(Sweep, AnUnknownParameterIsRefusedAtTheSweepsParam) {
  const std::string text = kSweep + "sweep: { node: add, param: ofset, values: [1, 2] }\n";
  const fs::path g = write_config("sweep-unknown", text);
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find(":" + place_of(text, "ofset") +
                       ": variant 'ofset=1': nodes.add.params.ofset: unknown parameter 'ofset' of test.add "
                       "(did you mean 'offset'?)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("variant 'ofset=2'"), std::string::npos) << r.err;
}

TEST(Sweep, AValueOutOfRangeIsReportedAtTheValue) {
  const std::string text = kSweep + "sweep: { node: add, param: offset, values: [1, 200] }\n";
  const auto r = run_perspecta("validate " + write_config("sweep-range", text).string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":" + place_of(text, "200") + ": variant 'offset=200': nodes.add.params.offset: 200 is above"),
            std::string::npos)
      << r.err;
}

}  // namespace

namespace {

// The issue's own example, on the real trackers (built with perspecta_all_plugins).
TEST(PluginSwap, TheIssuesExampleOnTheRealTrackersValidatesAndRuns) {
  const auto plugins = run_perspecta("plugins", false);
  for (const char* kind : {"sensor.synthetic_demo", "tracker.template", "tracker.opencv", "eval.tracking"})
    if (plugins.out.find(std::string(kind) + " ") == std::string::npos)
      GTEST_SKIP() << kind << " is not built (build perspecta_all_plugins to run this test)";
  const std::string text =
      "perspecta: 1\n"
      "nodes:\n"
      "  camera: { plugin: sensor.synthetic_demo, params: { demonstrations: 1, clutter_objects: 0, supersample: 1 } }\n"
      "  tracker: { plugin: tracker.template, inputs: { frame: camera.frame, init: camera.selection }, params: { theta: 2 } }\n"
      "  evaluate: { plugin: eval.tracking, inputs: { track: tracker.track, truth_track: camera.truth_track } }\n"
      "variants:\n"
      "  template: {}\n"
      "  csrt: { tracker: { plugin: tracker.opencv, params: { algorithm: csrt } } }\n";
  const fs::path g = write_config("real", text);
  const auto v = run_perspecta("validate " + g.string(), false);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const fs::path out = g.parent_path() / "ab";
  const auto ab = run_perspecta("ab " + g.string() + " --frames 3 --quiet --out " + out.string(), false);
  ASSERT_EQ(ab.exit_code, 0) << ab.err;
  EXPECT_NE(ab.out.find("2 variants on 3 recorded frames"), std::string::npos) << ab.out;
  const auto csrt = node_of(out / "variants" / "csrt", "tracker");
  EXPECT_EQ(csrt["plugin"], "tracker.opencv");
  EXPECT_FALSE(csrt["params"].contains("theta"));
  EXPECT_EQ(csrt["params"]["algorithm"], "csrt");
  EXPECT_EQ(node_of(out / "variants" / "template", "tracker")["params"]["theta"], "2");
}

}  // namespace
