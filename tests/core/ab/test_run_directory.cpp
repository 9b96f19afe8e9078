#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "perspecta/ab/comparison.hpp"
#include "perspecta/ab/run_directory.hpp"
#include "perspecta/ab/sweep_report.hpp"
#include "perspecta/errors.hpp"
#include "synthetic_runs.hpp"

namespace ab = perspecta::ab;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("perspecta_ab_run_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Expects load_run_directory to throw InvalidInput whose message contains `needle`.
void expect_error(const fs::path& dir, const std::string& needle) {
  ab::RunMetrics r;
  try {
    ab::load_run_directory(dir.string(), "v", r);
    FAIL() << "expected InvalidInput containing: " << needle;
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(RunDirectory, ReadsTheDocumentedFormat) {
  const auto dir = fresh_dir("format");
  // Exactly the lines the runtime's executor writes (core/src/executor.cpp).
  write(dir / "metrics.jsonl",
        "{\"metric\":\"yaw_error_deg\",\"node\":\"eval\",\"tick\":0,\"value\":3.5}\n"
        "{\"metric\":\"yaw_error_deg\",\"node\":\"eval\",\"tick\":1,\"value\":null}\n"
        "\n"
        "{\"metric\":\"score\",\"node\":\"eval\",\"tick\":1,\"value\":7,\"unit\":\"points\"}\n"
        "{\"final\":true,\"metric\":\"success_pct\",\"node\":\"eval\",\"tick\":2,\"value\":80.5}\n");
  write(dir / "inputs.jsonl",
        "{\"hash\":\"9ae16a3b2f90404f\",\"port\":\"camera.frame\",\"tick\":0}\n"
        "{\"hash\":\"00000000000000ff\",\"port\":\"camera.frame\",\"tick\":1}\n");
  write(dir / "timing.json",
        "{\"nodes\":{\"camera\":{\"samples_s\":[0.001,0.002,0.003]},"
        "\"heads\":{\"count\":60,\"mean_s\":0.02,\"p50_s\":0.019,\"p95_s\":0.03,\"max_s\":0.05}}}\n");
  write(dir / "run.json", "{\"status\":\"failed\",\"error\":{\"node\":\"heads\",\"message\":\"boom\"}}\n");

  ab::RunMetrics r;
  ab::load_run_directory(dir.string(), "base", r);
  const auto& v = r.variant("base");
  ASSERT_EQ(v.metrics.count("eval.yaw_error_deg"), 1u);
  const auto& yaw = v.metrics.at("eval.yaw_error_deg");
  EXPECT_DOUBLE_EQ(yaw.at(0), 3.5);
  EXPECT_TRUE(std::isnan(yaw.at(1)));
  EXPECT_EQ(r.units.at("eval.score"), "points");
  EXPECT_DOUBLE_EQ(v.final_metrics.at("eval.success_pct"), 80.5);
  EXPECT_EQ(v.metrics.count("eval.success_pct"), 0u);
  EXPECT_EQ(v.input_hashes.at(0).at("camera.frame"), 0x9ae16a3b2f90404fULL);
  EXPECT_EQ(v.input_hashes.at(1).at("camera.frame"), 0xffULL);
  EXPECT_EQ(v.latency.at("camera").samples_s.size(), 3u);
  ASSERT_TRUE(v.latency.at("heads").summary.has_value());
  EXPECT_EQ(v.latency.at("heads").summary->count, 60u);
  EXPECT_DOUBLE_EQ(ab::summarize_latency(v.latency.at("heads")).p95_s, 0.03);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("status is 'failed' (node heads: boom)"), std::string::npos) << r.notes[0];
}

TEST(RunDirectory, RoundTripsThroughTheWriter) {
  const auto runs = ab::testdata::synthetic_head_pose_runs(60);
  const auto root = fresh_dir("roundtrip");
  std::vector<std::pair<std::string, std::string>> dirs;
  for (const auto& v : runs.variant_order) {
    ab::write_run_directory(runs, v, (root / v).string());
    dirs.emplace_back(v, (root / v).string());
  }
  const auto back = ab::load_run_directories(dirs);
  ASSERT_EQ(back.variant_order, runs.variant_order);
  for (const auto& v : runs.variant_order) {
    const auto& a = runs.variant(v);
    const auto& b = back.variant(v);
    ASSERT_EQ(a.metrics.size(), b.metrics.size());
    for (const auto& [name, series] : a.metrics) {
      const auto& other = b.metrics.at(name);
      ASSERT_EQ(series.size(), other.size()) << name;
      for (const auto& [frame, value] : series) {
        if (std::isnan(value)) {
          EXPECT_TRUE(std::isnan(other.at(frame)));
        } else {
          EXPECT_EQ(value, other.at(frame)) << name << " " << frame;   // JSON keeps doubles exactly
        }
      }
    }
    EXPECT_EQ(a.input_hashes, b.input_hashes);
    EXPECT_EQ(a.final_metrics, b.final_metrics);
    for (const auto& [node, l] : a.latency) EXPECT_EQ(l.samples_s, b.latency.at(node).samples_s);
  }
  // And the comparison of the reloaded runs is the same.
  const auto c1 = ab::compare_variants(runs);
  const auto c2 = ab::compare_variants(back);
  EXPECT_EQ(ab::to_json(c1).dump(), ab::to_json(c2).dump());
  EXPECT_TRUE(c2.inputs.identical);
}

TEST(RunDirectory, CompareNamesVariantsAfterTheFolders) {
  const auto runs = ab::testdata::synthetic_head_pose_runs(10);
  const auto root = fresh_dir("compare");
  ab::write_run_directory(runs, "original", (root / "run_a").string());
  ab::write_run_directory(runs, "normalised", (root / "run_b").string());
  auto c = ab::load_compare((root / "run_a").string(), (root / "run_b/").string());
  EXPECT_EQ(c.variant_order, (std::vector<std::string>{"run_a", "run_b"}));
  ab::write_run_directory(runs, "normalised", (root / "x" / "run").string());
  ab::write_run_directory(runs, "original", (root / "y" / "run").string());
  c = ab::load_compare((root / "x" / "run").string(), (root / "y" / "run").string());
  EXPECT_EQ(c.variant_order, (std::vector<std::string>{"A-run", "B-run"}));
  EXPECT_THROW(ab::load_run_directories({{"a", (root / "run_a").string()}, {"a", (root / "run_b").string()}}),
               perspecta::InvalidInput);
}

TEST(RunDirectory, MissingFilesBecomeNotes) {
  const auto dir = fresh_dir("partial");
  write(dir / "metrics.jsonl", "{\"tick\":0,\"node\":\"e\",\"metric\":\"m\",\"value\":1}\n");
  ab::RunMetrics r;
  ab::load_run_directory(dir.string(), "v", r);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("no timing.json"), std::string::npos);
  EXPECT_NE(r.notes[1].find("no inputs.jsonl, identical input cannot be checked"), std::string::npos);
}

TEST(RunDirectory, BadInputNamesFileLineAndKey) {
  const auto missing = fs::path(::testing::TempDir()) / "perspecta_ab_run_does_not_exist";
  fs::remove_all(missing);
  expect_error(missing, "does not exist");

  const auto empty = fresh_dir("empty");
  expect_error(empty, "holds none of metrics.jsonl, timing.json, inputs.jsonl");

  const auto bad = fresh_dir("bad");
  const auto m = bad / "metrics.jsonl";
  write(m, "{\"tick\":0,\"node\":\"e\",\"metric\":\"m\",\"value\":1}\n{\"tick\":1,\"node\":\"e\",\"met");
  expect_error(bad, m.string() + ":2: not valid JSON (truncated or corrupt line?)");
  write(m, "{\"tick\":\"zero\",\"node\":\"e\",\"metric\":\"m\",\"value\":1}\n");
  expect_error(bad, ":1: 'tick' must be an integer, got \"zero\"");
  write(m, "{\"tick\":-3,\"node\":\"e\",\"metric\":\"m\",\"value\":1}\n");
  expect_error(bad, "'tick' must be >= 0");
  write(m, "{\"tick\":0,\"node\":\"e\",\"metric\":\"m\"}\n");
  expect_error(bad, ":1: missing key 'value'");
  write(m, "{\"tick\":0,\"node\":\"e\",\"metric\":\"m\",\"value\":\"high\"}\n");
  expect_error(bad, "'value' must be a number, got string \"high\"");
  write(m, "{\"tick\":0,\"node\":\"e\",\"metric\":\"m\",\"value\":1}\n{\"tick\":0,\"node\":\"e\",\"metric\":\"m\",\"value\":2}\n");
  expect_error(bad, ":2: variant 'v': metric 'e.m' has two values for frame 0");
  write(m, "[1, 2]\n");
  expect_error(bad, "expected a JSON object, got array");
  fs::remove(m);

  const auto i = bad / "inputs.jsonl";
  write(i, "{\"tick\":0,\"port\":\"cam.frame\",\"hash\":\"xyz\"}\n");
  expect_error(bad, i.string() + ":1: 'hash' must be hex digits, got \"xyz\"");
  write(i, "{\"tick\":0,\"port\":\"cam.frame\",\"hash\":\"0123456789abcdef0\"}\n");
  expect_error(bad, "'hash' must be 1 to 16 hex digits");
  write(i, "{\"tick\":0,\"port\":\"cam.frame\",\"hash\":\"01\"}\n{\"tick\":0,\"port\":\"cam.frame\",\"hash\":\"02\"}\n");
  expect_error(bad, ":2: variant 'v': port 'cam.frame' has two different input hashes for frame 0");
  fs::remove(i);

  const auto t = bad / "timing.json";
  write(t, "{\"nodes\": {\"heads\": {\"samples_s\": [0.1, -1]}}}");
  expect_error(bad, "nodes.heads: samples_s[1] = -1 is not a duration >= 0");
  write(t, "{\"nodes\": {\"heads\": {\"count\": 3, \"mean_s\": 0.1}}}");
  expect_error(bad, "nodes.heads: missing key 'p50_s'");
  write(t, "{\"nodes\": {\"heads\": {\"mean\": 3}}}");
  expect_error(bad, "expected 'samples_s' or a summary");
  write(t, "{\"timing\": {}}");
  expect_error(bad, "missing key 'nodes'");
  write(t, "{\"nodes\": {");
  expect_error(bad, "not valid JSON (truncated or corrupt?)");
}

TEST(RunDirectory, HashHexParsing) {
  EXPECT_EQ(ab::parse_hash_hex("ff", "x"), 0xffULL);
  EXPECT_EQ(ab::parse_hash_hex("0xCBF29CE484222325", "x"), 0xcbf29ce484222325ULL);
  EXPECT_EQ(ab::parse_hash_hex(ab::hash_to_hex(0x0123456789abcdefULL), "x"), 0x0123456789abcdefULL);
  EXPECT_THROW(ab::parse_hash_hex("", "x"), perspecta::InvalidInput);
  EXPECT_THROW(ab::parse_hash_hex("0x", "x"), perspecta::InvalidInput);
  EXPECT_THROW(ab::parse_hash_hex("-1", "x"), perspecta::InvalidInput);
}

TEST(SweepIndex, RoundTripsAndNamesTheFileAndKeyOfBadInput) {
  const fs::path d = fresh_dir("sweep_index");
  fs::create_directories(d / "sweep" / "scene=a.yaml");
  fs::create_directories(d / "sweep" / "scene=b.yaml");
  EXPECT_FALSE(ab::has_sweep_index(d.string()));
  ab::write_sweep_index(d.string(), {"camera", "scene",
                                     {{"scene=a.yaml", "a.yaml", "sweep/scene=a.yaml"},
                                      {"scene=b.yaml", "b.yaml", "sweep/scene=b.yaml"}}});
  ASSERT_TRUE(ab::has_sweep_index(d.string()));
  const ab::SweepIndex i = ab::read_sweep_index(d.string());
  EXPECT_EQ(i.node, "camera");
  EXPECT_EQ(i.param, "scene");
  ASSERT_EQ(i.runs.size(), 2u);
  EXPECT_EQ(i.runs[1].name, "scene=b.yaml");
  EXPECT_EQ(i.runs[1].value, "b.yaml");
  EXPECT_EQ(i.runs[1].folder, "sweep/scene=b.yaml");
  const auto expect = [&](const std::string& text, const std::string& needle) {
    write(d / ab::kSweepFile, text);
    try {
      ab::read_sweep_index(d.string());
      FAIL() << "expected InvalidInput containing: " << needle;
    } catch (const perspecta::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find((d / ab::kSweepFile).string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect("{", "not valid JSON");
  expect(R"({"format": "other", "version": 1})", "'format' must be \"perspecta.ab_sweep\"");
  expect(R"({"format": "perspecta.ab_sweep", "version": 2})", "'version' must be 1");
  expect(R"({"format": "perspecta.ab_sweep", "version": 1, "node": "c", "param": "p", "runs": []})",
         "'runs' must be a non-empty array");
  expect(R"({"format": "perspecta.ab_sweep", "version": 1, "node": "c", "param": "p",
             "runs": [{"name": "p=1", "value": "1", "folder": "sweep/missing"}]})",
         "runs[0]: 'folder' sweep/missing is not a folder");
  expect(R"({"format": "perspecta.ab_sweep", "version": 1, "param": "p", "runs": []})", "missing key 'node'");
  fs::remove(d / ab::kSweepFile);
  expect_error(d / "nothing", "nothing");   // a plain run folder reader is unaffected
  try {
    ab::read_sweep_index(d.string());
    FAIL();
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos) << e.what();
  }
}

TEST(SweepReport, TablesEveryValueAndVariantFromTheRunFolders) {
  const fs::path d = fresh_dir("sweep_report");
  for (const char* value : {"1", "2"})
    for (const char* variant : {"a", "b"}) {
      ab::RunMetrics r;
      const double k = std::stod(value) * (std::string(variant) == "a" ? 1.0 : 10.0);
      r.add_metric(variant, "eval.err_mm", 0, k);
      r.add_metric(variant, "eval.err_mm", 1, 3 * k);
      r.add_final_metric(variant, "eval.rmse_m", k / 1000);
      r.add_final_metric(variant, "eval.rmse_m/only_" + std::string(value), k);   // named after the value
      r.add_input_hash(variant, 0, "cam.frame", 7);
      r.add_input_hash(variant, 1, "cam.frame", 8);
      ab::write_run_directory(r, variant, (d / "sweep" / ("p=" + std::string(value)) / "variants" / variant).string());
    }
  const ab::SweepIndex index{"cam", "p", {{"p=1", "1", "sweep/p=1"}, {"p=2", "2", "sweep/p=2"}}};
  const ab::SweepReportFiles f = ab::write_sweep_report(d.string(), index, {{"a", "a"}, {"b", "b"}}, "sweep");
  std::ifstream in(f.markdown);
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(md.find("| `p=2` | 2 | OK: identical in every variant | [report](../sweep/p=2/report/report.md) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### `eval.rmse_m` (m), whole run"), std::string::npos) << md;
  EXPECT_NE(md.find("| `2` | 0.002 | 0.02 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `1` | 2 (2) | 20 (2) |"), std::string::npos) << md;   // means of 1, 3 and 10, 30
  EXPECT_EQ(md.find("only_1"), std::string::npos) << md;   // recorded by one value: not a table
  EXPECT_NE(md.find("2 metrics were recorded by only some values"), std::string::npos) << md;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(f.json));
  EXPECT_DOUBLE_EQ(j["values"][1]["final_metrics"]["eval.rmse_m"]["b"].get<double>(), 0.02);
  EXPECT_TRUE(j["values"][0]["final_metrics"]["eval.rmse_m/only_2"]["a"].is_null());
  // A value whose run folder is missing is an error naming it.
  const ab::SweepIndex missing{"cam", "p", {{"p=3", "3", "sweep/p=3"}}};
  try {
    ab::write_sweep_report(d.string(), missing, {{"a", "a"}}, "sweep");
    FAIL() << "expected InvalidInput";
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find((d / "sweep" / "p=3" / "variants" / "a").string()), std::string::npos)
        << e.what();
  }
}
