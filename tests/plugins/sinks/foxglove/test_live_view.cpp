// sink.foxglove in a running graph (configs/live_view.yaml through `perspecta run`): the
// official client @foxglove/ws-protocol receives and decodes an image and a scene update
// (validated against @foxglove/schemas), and a client that never reads does not stall the graph.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../support/config_copy.hpp"
#include "../../../support/node_client.hpp"
#include "perspecta/testing/temp_dir.hpp"
#include "ws_test_client.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// configs/live_view.yaml for `frames` frames, served on a free port of 127.0.0.1, the port
// written to `port_file`, the first tick held until a client subscribed to `wait_for`.
fs::path live_config(const fs::path& dir, int frames, int queue, const fs::path& port_file,
                     const std::vector<std::string>& wait_for) {
  const fs::path configs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
  YAML::Node cfg = YAML::LoadFile((configs / "live_view.yaml").string());
  perspecta::testing::absolutise_parent_paths(cfg["nodes"], configs);
  cfg["nodes"]["camera"]["params"]["scene"] = (configs / "scenes" / "two_people_table.yaml").string();
  cfg["nodes"]["camera"]["params"]["frames"] = frames;
  YAML::Node p = cfg["nodes"]["live"]["params"];
  p["port"] = 0;
  p["address"] = "127.0.0.1";
  p["queue"] = queue;
  p["port_file"] = port_file.string();
  p["wait_for"] = wait_for;
  p["wait_timeout_s"] = 60;
  const fs::path out = dir / "live_view.yaml";
  std::ofstream(out) << YAML::Dump(cfg) << "\n";
  return out;
}

// `perspecta run` on another thread; join() gives its exit status.
class GraphRun {
 public:
  GraphRun(const fs::path& config, const fs::path& dir) : log_(dir / "run.log") {
    const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta run " + config.string() + " --out " +
                            (dir / "run").string() + " --quiet > " + log_.string() + " 2>&1";
    thread_ = std::thread([this, cmd] { status_ = std::system(cmd.c_str()); });
  }
  ~GraphRun() {
    if (thread_.joinable()) thread_.join();
  }
  int join() {
    thread_.join();
    return status_;
  }
  std::string log() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  fs::path log_;
  int status_ = -1;
  std::thread thread_;
};

int read_port(const fs::path& file) {
  for (int i = 0; i < 1200 && !fs::exists(file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  int port = 0;
  std::ifstream(file) >> port;
  return port;
}

// The final (finish tick) value of a metric of node `live` in metrics.jsonl.
double final_metric(const fs::path& metrics, const std::string& name) {
  std::ifstream in(metrics);
  std::string line;
  double value = -1;
  while (std::getline(in, line)) {
    const json j = json::parse(line);
    if (j["node"] == "live" && j["metric"] == name && j.value("final", false)) value = j["value"].get<double>();
  }
  return value;
}

}  // namespace

TEST(LiveView, TheOfficialClientReceivesAndDecodesAnImageAndASceneUpdate) {
  for (const char* package : {"@foxglove/ws-protocol", "ws", "@foxglove/schemas", "ajv"}) {
    PERSPECTA_REQUIRE_NODE_PACKAGE(package);
  }
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-foxglove", "official-client");
  fs::create_directories(dir);
  const fs::path port_file = dir / "port";
  GraphRun run(live_config(dir, 5, 8, port_file, {"/camera/rgb", "/scene"}), dir);
  const fs::path report_file = dir / "report.json";
  const int client = perspecta::testing::run_node("foxglove_live.mjs", port_file.string() + " " +
                                                                         report_file.string() + " /camera/rgb /scene");
  ASSERT_EQ(run.join(), 0) << run.log();
  std::ifstream in(report_file);
  ASSERT_TRUE(in) << "the client wrote no report; run log:\n" << run.log();
  const json r = json::parse(in);
  EXPECT_EQ(client, 0) << r.dump(1);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["serverInfo"]["op"], "serverInfo");
  // Every channel of sink.mcap that this graph feeds is advertised with its schema name.
  const std::map<std::string, std::string> advertised = {
      {"/camera/rgb", "foxglove.RawImage"},         {"/camera/depth", "foxglove.RawImage"},
      {"/camera/calibration", "foxglove.CameraCalibration"}, {"/tf", "foxglove.FrameTransforms"},
      {"/cloud", "foxglove.PointCloud"},            {"/scene", "foxglove.SceneUpdate"},
      {"/perception", "perspecta.PerceptionMatrix"}};
  for (const auto& [topic, schema] : advertised) EXPECT_EQ(r["advertised"].value(topic, ""), schema) << topic;
  const json& rgb = r["received"]["/camera/rgb"];
  EXPECT_TRUE(rgb["valid"].get<bool>());
  EXPECT_EQ(rgb["encoding"], "bgr8");
  EXPECT_EQ(rgb["width"], 640);
  EXPECT_EQ(rgb["height"], 480);
  const json& scene = r["received"]["/scene"];
  EXPECT_TRUE(scene["valid"].get<bool>());
  EXPECT_EQ(scene["entities"], json({"heads", "objects", "lines_of_sight"}));
  EXPECT_GE(final_metric(dir / "run" / "metrics.jsonl", "client1.sent"), 2.0);
}

TEST(LiveView, AClientThatNeverReadsDoesNotStallTheGraph) {
  constexpr int kFrames = 30;
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-foxglove", "stalled-client");
  fs::create_directories(dir);
  const fs::path port_file = dir / "port";
  const std::vector<std::string> topics = {"/camera/rgb", "/camera/depth", "/cloud", "/scene"};
  GraphRun run(live_config(dir, kFrames, 2, port_file, topics), dir);
  const int port = read_port(port_file);
  ASSERT_GT(port, 0) << run.log();
  // Subscribes to every channel of the first tick, then never reads again.
  perspecta::testing::WsTestClient stalled(port, true, 4096);
  json subscriptions = json::array();
  for (const auto& [topic, id] : stalled.read_advertised(topics)) subscriptions.push_back({{"id", id}, {"channelId", id}});
  stalled.send(json{{"op", "subscribe"}, {"subscriptions", subscriptions}});
  ASSERT_EQ(run.join(), 0) << run.log();
  std::ifstream in(dir / "run" / "run.json");
  const json summary = json::parse(in);
  EXPECT_EQ(summary["ticks"], kFrames);
  const double sent = final_metric(dir / "run" / "metrics.jsonl", "client1.sent");
  const double dropped = final_metric(dir / "run" / "metrics.jsonl", "client1.dropped");
  EXPECT_GT(dropped, 0.0) << run.log();
  EXPECT_GE(sent, 0.0);
  std::cout << "client that never reads: " << sent << " frames sent, " << dropped << " dropped over " << kFrames
            << " ticks\n";
}
