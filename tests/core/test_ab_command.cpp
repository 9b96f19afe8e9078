// `perspecta ab` and `perspecta compare` (issue 6): identical input, same numbers as
// running each variant alone, a report with every metric's n, test, p and effect size.
#include <algorithm>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const std::string kChain = std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml";

TEST(AbCommand, EveryVariantSawByteIdenticalInputAndNumbersEqualSoloRuns) {
  const auto dir = perspecta_test::temp_dir("ab");
  const auto r = run_perspecta("ab " + kChain + " --out " + (dir / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("identical input in every variant"), std::string::npos) << r.out;
  // Input hashes per frame are the same in both variants, line for line.
  const auto small_inputs = slurp(dir / "ab" / "variants" / "small" / "inputs.jsonl");
  EXPECT_FALSE(small_inputs.empty());
  EXPECT_EQ(small_inputs, slurp(dir / "ab" / "variants" / "large" / "inputs.jsonl"));
  EXPECT_EQ(small_inputs, slurp(dir / "ab" / "recording" / "inputs.jsonl"));
  // A variant run alone gives the same metrics and outputs as inside the A/B run.
  for (const char* v : {"small", "large"}) {
    const auto solo = dir / (std::string("solo-") + v);
    ASSERT_EQ(run_perspecta("run " + kChain + " --variant " + v + " --out " + solo.string() + " --quiet").exit_code, 0);
    EXPECT_EQ(slurp(solo / "metrics.jsonl"), slurp(dir / "ab" / "variants" / v / "metrics.jsonl")) << v;
    EXPECT_EQ(slurp(solo / "out" / "values.txt"), slurp(dir / "ab" / "variants" / v / "out" / "values.txt")) << v;
  }
  // The report states n, the tests, p and the effect size for every metric.
  const auto md = slurp(dir / "ab" / "report" / "report.md");
  for (const char* needle : {"metric.value", "metric.square", "Wilcoxon", "t-test", "effect"})
    EXPECT_NE(md.find(needle), std::string::npos) << needle << "\n" << md;
  const auto report = nlohmann::json::parse(slurp(dir / "ab" / "report" / "report.json"));
  EXPECT_FALSE(report.empty());
  bool png = false;
  for (const auto& e : fs::recursive_directory_iterator(dir / "ab" / "report"))
    png = png || e.path().extension() == ".png";
  EXPECT_TRUE(png);
}

TEST(AbCommand, AVariantPatchingASourceIsRefused) {
  const auto dir = perspecta_test::temp_dir("ab-source");
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nnodes:\n  count: { plugin: test.counter }\n"
                                   "  m: { plugin: test.metric, inputs: { in: count.value } }\n"
                                   "variants:\n  a: {}\n  b: { count: { params: { frames: 9 } } }\n";
  const auto r = run_perspecta("ab " + (dir / "g.yaml").string() + " --out " + (dir / "ab").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("variant 'b' changes source node 'count'"), std::string::npos) << r.err;
}

TEST(AbCommand, SweepTurnsAParameterListIntoVariants) {
  const auto dir = perspecta_test::temp_dir("ab-sweep");
  std::ofstream(dir / "g.yaml") << "perspecta: 1\nnodes:\n  count: { plugin: test.counter, params: { frames: 8 } }\n"
                                   "  add: { plugin: test.add, inputs: { a: count.value } }\n"
                                   "  m: { plugin: test.metric, inputs: { in: add.sum } }\n"
                                   "sweep: { node: add, param: offset, values: [0, 1, 2] }\n";
  const auto r = run_perspecta("ab " + (dir / "g.yaml").string() + " --out " + (dir / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 variants on 8 recorded frames"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "ab" / "variants" / "offset=2" / "metrics.jsonl"));
}

// `cross: true` (issue 15): a sweep over a node with inputs crossed with `variants:`, every
// variant at every value ("<variant>/<param>=<value>"), all paired by frame on one recording.
// The value's patch comes first, the variant's on top.
const char* kCrossedSweep =
    "perspecta: 1\nnodes:\n  count: { plugin: test.counter, params: { frames: 4 } }\n"
    "  add: { plugin: test.add, inputs: { a: count.value } }\n"
    "  f: { plugin: test.scale, inputs: { in: add.sum }, params: { factor: 1 } }\n"
    "  m: { plugin: test.metric, inputs: { in: f.out } }\n"
    "sweep: { node: add, param: offset, values: [0, 1], cross: true }\n"
    "variants:\n  one: {}\n  three: { f: { params: { factor: 3 } } }\n";

TEST(AbCommand, ACrossedSweepRunsEveryVariantAtEveryValueOnOneRecording) {
  const auto dir = perspecta_test::temp_dir("ab-crossed-sweep");
  std::ofstream(dir / "g.yaml") << kCrossedSweep;
  const auto v = run_perspecta("validate " + (dir / "g.yaml").string());
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("4 variants"), std::string::npos) << v.out;
  const auto r = run_perspecta("ab " + (dir / "g.yaml").string() + " --out " + (dir / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 variants on 4 recorded frames (identical input in every variant)"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(slurp(dir / "ab" / "report" / "report.json"));
  EXPECT_EQ(report["baseline"], "one/offset=0");
  // count 0..3 (mean 1.5), plus the offset, times the factor.
  const std::map<std::string, double> means = {
      {"one/offset=0", 1.5}, {"one/offset=1", 2.5}, {"three/offset=0", 4.5}, {"three/offset=1", 7.5}};
  for (const auto& [name, mean] : means) {
    EXPECT_DOUBLE_EQ(report["metrics"]["m.value"]["per_variant"][name]["mean"].get<double>(), mean) << name;
    const std::string folder = name.substr(0, name.find('/')) + "_" + name.substr(name.find('/') + 1);
    EXPECT_EQ(slurp(dir / "ab" / "variants" / folder / "inputs.jsonl"), slurp(dir / "ab" / "recording" / "inputs.jsonl"))
        << name;
  }
  // One combination run alone gives the same metrics; --variants names combinations.
  const auto solo = dir / "solo";
  ASSERT_EQ(run_perspecta("run " + (dir / "g.yaml").string() + " --variant three/offset=1 --out " + solo.string() + " --quiet")
                .exit_code,
            0);
  EXPECT_EQ(slurp(solo / "metrics.jsonl"), slurp(dir / "ab" / "variants" / "three_offset=1" / "metrics.jsonl"));
  const auto some = run_perspecta("ab " + (dir / "g.yaml").string() + " --variants one/offset=1,three/offset=1 --out " +
                                  (dir / "some").string() + " --quiet");
  ASSERT_EQ(some.exit_code, 0) << some.err;
  EXPECT_NE(some.out.find("2 variants on 4 recorded frames"), std::string::npos) << some.out;
  // A bare variant or value is not a variant of the crossed sweep.
  for (const char* bare : {"three", "offset=1"}) {
    const auto r2 = run_perspecta("run " + (dir / "g.yaml").string() + " --variant " + bare + " --out " +
                                  (dir / "bare").string() + " --quiet");
    EXPECT_EQ(r2.exit_code, 2) << bare;
    EXPECT_NE(r2.err.find("unknown variant '" + std::string(bare) + "'"), std::string::npos) << r2.err;
    EXPECT_NE(r2.err.find("(the sweep is crossed with the variants)"), std::string::npos) << r2.err;
  }
}

TEST(AbCommand, ACrossedSweepIsRefusedWhereItHasNothingToCross) {
  const auto dir = perspecta_test::temp_dir("ab-crossed-sweep-bad");
  const auto refused = [&](const std::string& name, std::string text, const std::string& what, const std::string& with) {
    text.replace(text.find(what), what.size(), with);
    std::ofstream(dir / (name + ".yaml")) << text;
    const auto r = run_perspecta("validate " + (dir / (name + ".yaml")).string());
    EXPECT_EQ(r.exit_code, 2) << name << r.out;
    return r.err;
  };
  EXPECT_NE(refused("maybe", kCrossedSweep, "cross: true", "cross: maybe").find("sweep.cross: expected true or false"),
            std::string::npos);
  EXPECT_NE(refused("alone", kCrossedSweep, "variants:\n  one: {}\n  three: { f: { params: { factor: 3 } } }\n", "")
                .find("sweep.cross: a crossed sweep needs 'variants:'"),
            std::string::npos);
  EXPECT_NE(refused("source", kCrossedSweep, "node: add, param: offset, values: [0, 1]", "node: count, param: frames, values: [3, 5]")
                .find("sweep.cross: node 'count' is a source"),
            std::string::npos);
}

// A sweep over a source's parameter (issue 15: the subjects' distance is the scene): each
// value is its own recording, replayed into the variants; the same numbers as running that
// value alone.
const char* kSourceSweep =
    "perspecta: 1\nnodes:\n  count: { plugin: test.counter, params: { frames: 4 } }\n"
    "  add: { plugin: test.add, inputs: { a: count.value } }\n"
    "  m: { plugin: test.metric, inputs: { in: add.sum } }\n"
    "sweep: { node: count, param: frames, values: [3, 5] }\n"
    "variants:\n  a: {}\n  b: { add: { params: { offset: 1 } } }\n";

TEST(AbCommand, ASweepOverASourceRunsTheGraphOncePerValueWithTheVariantsInside) {
  const auto dir = perspecta_test::temp_dir("ab-source-sweep");
  std::ofstream(dir / "g.yaml") << kSourceSweep;
  const auto r = run_perspecta("ab " + (dir / "g.yaml").string() + " --out " + (dir / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 variants x 2 values of a source sweep on 8 recorded frames (identical input in every variant)"),
            std::string::npos)
      << r.out;
  for (const char* value : {"frames=3", "frames=5"}) {
    const fs::path run = dir / "ab" / "sweep" / value;
    EXPECT_TRUE(fs::exists(run / "recording" / "inputs.jsonl")) << value;
    EXPECT_TRUE(fs::exists(run / "report" / "report.md")) << value;
    // One recording per value, replayed into both variants.
    EXPECT_EQ(slurp(run / "variants" / "a" / "inputs.jsonl"), slurp(run / "variants" / "b" / "inputs.jsonl")) << value;
    EXPECT_EQ(slurp(run / "variants" / "a" / "inputs.jsonl"), slurp(run / "recording" / "inputs.jsonl")) << value;
  }
  // The source was re-created with each value: 3 and 5 frames (test.metric writes two
  // metrics a frame).
  const auto three = slurp(dir / "ab" / "sweep" / "frames=3" / "variants" / "b" / "metrics.jsonl");
  const auto five = slurp(dir / "ab" / "sweep" / "frames=5" / "variants" / "b" / "metrics.jsonl");
  EXPECT_EQ(std::count(three.begin(), three.end(), '\n'), 2 * 3) << three;
  EXPECT_EQ(std::count(five.begin(), five.end(), '\n'), 2 * 5) << five;
  // The value run alone gives the same metrics as the baseline variant inside the sweep.
  const auto solo = dir / "solo";
  ASSERT_EQ(run_perspecta("run " + (dir / "g.yaml").string() + " --variant frames=5 --out " + solo.string() + " --quiet")
                .exit_code,
            0);
  EXPECT_EQ(slurp(solo / "metrics.jsonl"), slurp(dir / "ab" / "sweep" / "frames=5" / "variants" / "a" / "metrics.jsonl"));
  // The index and the summary report.
  const auto index = nlohmann::json::parse(slurp(dir / "ab" / "sweep.json"));
  EXPECT_EQ(index["format"], "perspecta.ab_sweep");
  EXPECT_EQ(index["node"], "count");
  ASSERT_EQ(index["runs"].size(), 2u);
  EXPECT_EQ(index["runs"][1]["name"], "frames=5");
  EXPECT_EQ(index["runs"][1]["value"], "5");
  EXPECT_EQ(index["runs"][1]["folder"], "sweep/frames=5");
  const auto md = slurp(dir / "ab" / "report" / "report.md");
  EXPECT_NE(md.find("../sweep/frames=3/report/report.md"), std::string::npos) << md;
  EXPECT_NE(md.find("### `m.value`, mean over the frames (n)"), std::string::npos) << md;
  EXPECT_NE(md.find("| `5` | 2 (5) | 3 (5) |"), std::string::npos) << md;   // a: 0..4, b: 1..5
  const auto summary = nlohmann::json::parse(slurp(dir / "ab" / "report" / "report.json"));
  EXPECT_EQ(summary["format"], "perspecta.ab_sweep_report");
  ASSERT_EQ(summary["values"].size(), 2u);
  EXPECT_EQ(summary["values"][0]["frames"], 3);
  EXPECT_EQ(summary["values"][0]["inputs_identical"], true);
  EXPECT_DOUBLE_EQ(summary["values"][1]["metrics"]["m.value"]["b"]["mean"].get<double>(), 3.0);
  EXPECT_EQ(summary["values"][1]["metrics"]["m.value"]["b"]["n"], 5);
}

// validate counts what ab runs: every variant on every value's recording (the product), not
// the names `ab --list` prints (values and variants, each selectable on its own).
TEST(AbCommand, ValidateCountsTheRunsOfASourceSweep) {
  const auto dir = perspecta_test::temp_dir("ab-source-sweep-validate");
  std::ofstream(dir / "g.yaml") << std::string(kSourceSweep) + "  c: { add: { params: { offset: 2 } } }\n";
  const auto r = run_perspecta("validate " + (dir / "g.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid (3 nodes, 3 variants x 2 values of a source sweep: 6 runs)"), std::string::npos) << r.out;
  const auto list = run_perspecta("ab " + (dir / "g.yaml").string() + " --list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out, "a\nb\nc\nframes=3\nframes=5\n");
}

TEST(AbCommand, VariantsSelectsTheValuesOfASourceSweepAndTheVariantsInThem) {
  const auto dir = perspecta_test::temp_dir("ab-source-sweep-select");
  std::ofstream(dir / "g.yaml") << kSourceSweep;
  const auto r = run_perspecta("ab " + (dir / "g.yaml").string() + " --variants frames=5,b --out " +
                               (dir / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 variants x 1 values of a source sweep on 5 recorded frames"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "ab" / "sweep" / "frames=5" / "variants" / "b" / "metrics.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "ab" / "sweep" / "frames=5" / "variants" / "a"));
  EXPECT_FALSE(fs::exists(dir / "ab" / "sweep" / "frames=3"));
  const auto bad = run_perspecta("ab " + (dir / "g.yaml").string() + " --variants frames=5,c --out " +
                                 (dir / "bad").string() + " --quiet");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown variant 'c'"), std::string::npos) << bad.err;
}

TEST(AbCommand, ASourceSweepWithoutVariantsOrWithJobsIsAClearError) {
  const auto dir = perspecta_test::temp_dir("ab-source-sweep-bad");
  std::ofstream(dir / "alone.yaml") << "perspecta: 1\nnodes:\n  count: { plugin: test.counter }\n"
                                       "  m: { plugin: test.metric, inputs: { in: count.value } }\n"
                                       "sweep: { node: count, param: frames, values: [3, 5] }\n";
  auto r = run_perspecta("ab " + (dir / "alone.yaml").string() + " --out " + (dir / "a").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("alone.yaml:5:16: sweep.node:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the sweep changes source node 'count'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("add 'variants:'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "a"));
  std::ofstream(dir / "g.yaml") << kSourceSweep;
  r = run_perspecta("ab " + (dir / "g.yaml").string() + " --jobs 2 --out " + (dir / "j").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweeps a parameter of source node 'count'"), std::string::npos) << r.err;
  // A value the source rejects is reported at the value, before anything runs.
  std::string bad = kSourceSweep;
  bad.replace(bad.find("[3, 5]"), 6, "[3, many]");
  std::ofstream(dir / "bad.yaml") << bad;
  r = run_perspecta("ab " + (dir / "bad.yaml").string() + " --out " + (dir / "b").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:6:50: variant 'frames=many': nodes.count.params.frames: expected an integer, got 'many'"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
  // Two values with the same folder name.
  std::ofstream(dir / "same.yaml") << "perspecta: 1\nnodes:\n  cam: { plugin: test.counter }\n"
                                      "  m: { plugin: test.metric, inputs: { in: cam.value } }\n"
                                      "sweep: { node: cam, param: frames, values: [a/b, a_b] }\n"
                                      "variants:\n  a: {}\n";
  r = run_perspecta("ab " + (dir / "same.yaml").string() + " --out " + (dir / "s").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("would share the run folder sweep/frames=a_b"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s"));
}

TEST(CompareCommand, ComparesTwoExistingRunDirectories) {
  const auto dir = perspecta_test::temp_dir("compare");
  ASSERT_EQ(run_perspecta("run " + kChain + " --variant small --out " + (dir / "a").string() + " --quiet").exit_code, 0);
  ASSERT_EQ(run_perspecta("run " + kChain + " --variant large --out " + (dir / "b").string() + " --quiet").exit_code, 0);
  const auto r = run_perspecta("compare " + (dir / "a").string() + " " + (dir / "b").string() + " --out " +
                               (dir / "report").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("metric.value"), std::string::npos) << md;
}

}  // namespace
