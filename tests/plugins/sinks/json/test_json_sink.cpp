// sink.json: JSON lines of SDK messages, combined or per port, byte-deterministic.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/json_sink.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using perspecta::sinks::JsonSink;

fs::path fresh_dir(const std::string& name) { return perspecta::testing::fresh_test_dir("sink-json", name); }

std::vector<std::string> lines_of(const fs::path& f) {
  std::ifstream in(f);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::shared_ptr<HeadPoses> heads(int index) {
  auto h = std::make_shared<HeadPoses>();
  h->index = index;
  HeadPose p;
  p.id = 2;
  p.centre_K = {1.5, 0.25, 0.1};
  p.T_K_H = pose_from_ypr({1.4, 0.25, 0.1}, kPi, 0.1, 0.0);
  h->heads.push_back(p);
  return h;
}

std::shared_ptr<Objects> objects(int index) {
  auto o = std::make_shared<Objects>();
  o->index = index;
  o->objects.push_back(Object{7, "mug", {1.0, -0.2, 0.8}, 0.05, 1.0});
  return o;
}

// Runs two ticks: heads + objects, then objects + metrics (with a NaN).
void run(perspecta::testing::Harness& h) {
  h.open();
  h.push("objects", objects(0)).push("heads", heads(0));
  h.tick();
  auto m = std::make_shared<Metrics>();
  m->index = 1;
  m->set("accuracy", 0.75);
  m->set("undefined", std::numeric_limits<double>::quiet_NaN());
  h.push("objects", objects(1)).push("metrics", m);
  h.tick();
  h.finish();
}

TEST(JsonSink, CombinedRecordsInTickAndPortOrder) {
  const fs::path d = fresh_dir("combined");
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.output_dir(d);
  run(h);
  const auto lines = lines_of(d / "records" / "records.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  // Port declaration order within a tick: heads before objects, objects before metrics.
  EXPECT_EQ(lines[0].rfind("{\"tick\":0,\"port\":\"heads\",\"type\":\"perspecta.HeadPoses\",\"message\":{", 0), 0u)
      << lines[0];
  EXPECT_EQ(lines[1].rfind("{\"tick\":0,\"port\":\"objects\",", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("{\"tick\":1,\"port\":\"objects\",", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("{\"tick\":1,\"port\":\"metrics\",", 0), 0u) << lines[3];
  // The message is exactly the message's own to_json.
  const auto rec = nlohmann::json::parse(lines[1]);
  nlohmann::json expected;
  objects(0)->to_json(expected);
  EXPECT_EQ(rec["message"], expected);
  EXPECT_EQ(rec["message"]["objects"][0]["label"], "mug");
  const auto metrics = nlohmann::json::parse(lines[3]);
  EXPECT_DOUBLE_EQ(metrics["message"]["values"]["accuracy"].get<double>(), 0.75);
  EXPECT_TRUE(metrics["message"]["values"]["undefined"].is_null());  // NaN -> null, still valid JSON
}

TEST(JsonSink, PerPortFilesAndAPathParameter) {
  const fs::path d = fresh_dir("per-port");
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("layout", "per_port").param("path", (d / "out").string());
  run(h);
  EXPECT_EQ(lines_of(d / "out" / "heads.jsonl").size(), 1u);
  EXPECT_EQ(lines_of(d / "out" / "objects.jsonl").size(), 2u);
  EXPECT_EQ(lines_of(d / "out" / "metrics.jsonl").size(), 1u);
  EXPECT_FALSE(fs::exists(d / "out" / "frame.jsonl"));  // nothing arrived there
  const auto rec = nlohmann::json::parse(lines_of(d / "out" / "objects.jsonl")[1]);
  EXPECT_EQ(rec["tick"], 1);
  EXPECT_FALSE(rec.contains("port"));
  EXPECT_EQ(rec["type"], "perspecta.Objects");
}

TEST(JsonSink, ByteIdenticalAcrossRuns) {
  const fs::path d = fresh_dir("deterministic");
  for (const char* name : {"a.jsonl", "b.jsonl"}) {
    perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
    h.param("path", (d / name).string());
    run(h);
  }
  const std::string a = bytes_of(d / "a.jsonl"), b = bytes_of(d / "b.jsonl");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST(JsonSink, AnyMessageTypeIsAccepted) {
  const fs::path d = fresh_dir("any");
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("path", (d / "r.jsonl").string()).open();
  auto frame = std::make_shared<RgbdFrame>();
  frame->depth = DepthImage(4, 3, 1.0f);
  frame->intrinsics = Intrinsics{2, 2, 1.5, 1, 4, 3};
  auto tr = std::make_shared<Trajectory>();
  tr->name = "demo";
  tr->samples = Eigen::MatrixXd::Zero(2, 3);
  tr->t = {0.0, 0.1};
  h.push("in", frame).push("in2", tr);
  h.tick();
  h.finish();
  const auto lines = lines_of(d / "r.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(lines[0])["type"], "perspecta.RgbdFrame");
  EXPECT_EQ(nlohmann::json::parse(lines[1])["type"], "perspecta.Trajectory");
}

TEST(JsonSink, UnwritablePathIsRejected) {
  const fs::path d = fresh_dir("unwritable");
  std::ofstream(d / "a-file").put('x');
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("path", (d / "a-file" / "records.jsonl").string());
  EXPECT_THROW(h.open(), InvalidInput);
  perspecta::testing::Harness g(std::make_unique<JsonSink>(), "records");
  g.param("layout", "sideways");
  EXPECT_THROW(g.open(), InvalidInput);
}

TEST(JsonSink, PortsParameterNamesMoreInputs) {
  const fs::path d = fresh_dir("named");
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("ports", ParamValue(std::vector<std::string>{"right", "left_2"})).param("path", (d / "r.jsonl").string());
  h.open();
  // The named ports follow the declared ones, in the order of `ports`.
  const auto& ins = h.spec().inputs();
  ASSERT_EQ(ins.size(), sinks::json_sink_ports().size() + 2);
  EXPECT_EQ(ins[ins.size() - 2].name, "right");
  EXPECT_EQ(ins.back().name, "left_2");
  EXPECT_EQ(ins.back().type, "*");
  EXPECT_FALSE(ins.back().required);
  h.push("left_2", objects(0)).push("right", heads(0)).push("heads", heads(1));
  h.tick();
  h.finish();
  const auto lines = lines_of(d / "r.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("{\"tick\":0,\"port\":\"heads\",", 0), 0u) << lines[0];
  EXPECT_EQ(lines[1].rfind("{\"tick\":0,\"port\":\"right\",\"type\":\"perspecta.HeadPoses\"", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("{\"tick\":0,\"port\":\"left_2\",\"type\":\"perspecta.Objects\"", 0), 0u) << lines[2];
}

TEST(JsonSink, NamedPortsGetTheirOwnFilesPerPort) {
  const fs::path d = fresh_dir("named-per-port");
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("ports", ParamValue(std::vector<std::string>{"table"}))
      .param("layout", "per_port")
      .param("path", (d / "out").string());
  h.open();
  h.push("table", objects(0));
  h.tick();
  h.push("table", objects(1));
  h.tick();
  h.finish();
  const auto lines = lines_of(d / "out" / "table.jsonl");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(nlohmann::json::parse(lines[1])["tick"], 1);
}

// A bad `ports` entry is an InvalidInput naming the parameter, the entry and the rule.
std::string open_error(const std::vector<std::string>& ports) {
  perspecta::testing::Harness h(std::make_unique<JsonSink>(), "records");
  h.param("ports", ParamValue(ports));
  try {
    h.open();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(JsonSink, BadPortNamesAreRejectedNamingTheEntry) {
  EXPECT_NE(open_error({"ok", "not a name"}).find("ports: element 1: 'not a name' is not a port name"),
            std::string::npos)
      << open_error({"ok", "not a name"});
  EXPECT_NE(open_error({"2nd"}).find("'2nd' is not a port name"), std::string::npos);
  EXPECT_NE(open_error({""}).find("'' is not a port name"), std::string::npos);
  EXPECT_NE(open_error({"left", "left"}).find("ports: element 1: the port 'left' is named twice"), std::string::npos);
  EXPECT_NE(open_error({"heads"}).find("ports: 'heads' is already an input port (named twice, or declared)"), std::string::npos)
      << open_error({"heads"});
  EXPECT_EQ(open_error({"left", "right"}), "");
}

}  // namespace

// The sink role's conformance suite (perspecta/testing/conformance/sink.hpp), both layouts.
#include "../sink_test_messages.hpp"
#include "perspecta/testing/conformance/sink.hpp"

using perspecta::testing::conformance::SinkConformance;

namespace {
void feed_json(perspecta::testing::Harness& h, int t) {
  const perspecta_test::SinkTick m = perspecta_test::sink_tick(t);
  h.push("heads", m.heads).push("objects", m.objects).push("metrics", m.metrics);
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(
    Json, SinkConformance,
    ::testing::Values(perspecta::testing::conformance::SinkCase{"combined", [] { return std::make_unique<JsonSink>(); },
                                                                feed_json,
                                                                perspecta::testing::conformance::SinkOutput::file},
                      perspecta::testing::conformance::SinkCase{
                          "per_port", [] { return std::make_unique<JsonSink>(); }, feed_json,
                          perspecta::testing::conformance::SinkOutput::folder, {{"layout", std::string("per_port")}}}),
    perspecta::testing::conformance::sink_case_name);
