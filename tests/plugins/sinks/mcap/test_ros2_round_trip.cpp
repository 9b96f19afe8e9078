// Round trip: the demo (configs/perspective_taking.yaml, 4 frames) recorded by sink.mcap in the
// ROS 2 encoding, then a second graph that reads that file with sensor.rosbag2 in place of the
// synthetic camera must give the same P (perception/perception.jsonl) as the direct run. The
// recording itself is checked with code nobody here wrote (tests/js/ros2_validate.mjs:
// @mcap/core, @foxglove/rosmsg, @foxglove/rosmsg2-serialization).
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../../../support/node_client.hpp"
#include "demo_configs.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kFrames = 4;

std::vector<json> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<json> out;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(json::parse(line));
  }
  return out;
}

// "" when a and b hold the same keys, strings, booleans and integers, and numbers within `tol`;
// else the path of the first difference.
std::string difference(const json& a, const json& b, double tol, const std::string& path = "") {
  if (a.is_number_float() || b.is_number_float()) {
    if (!a.is_number() || !b.is_number()) return path + ": " + a.dump() + " vs " + b.dump();
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= tol ? "" : path + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type()) return path + ": " + a.dump() + " vs " + b.dump();
  if (a.is_object()) {
    if (a.size() != b.size()) return path + ": keys differ";
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return path + "." + it.key() + ": missing";
      if (auto d = difference(it.value(), b[it.key()], tol, path + "." + it.key()); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return path + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " items";
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (auto d = difference(a[i], b[i], tol, path + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : path + ": " + a.dump() + " vs " + b.dump();
}

}  // namespace

TEST(McapSinkRoundTrip, DemoRecordedAsRos2AndReplayedBySensorRosbag2GivesTheSameP) {
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-mcap", "ros2-round-trip");
  fs::create_directories(dir);
  const fs::path file = dir / "demo_ros2.mcap";

  // Direct run: the demo as it is, recording with sink.mcap (encoding ros2).
  YAML::Node direct = perspecta::testing::demo_graph(kFrames);
  perspecta::testing::add_mcap_sink(direct, file, "ros2");
  std::string failure = perspecta::testing::run_graph(direct, dir / "direct.yaml", dir / "direct");
  ASSERT_TRUE(failure.empty()) << failure;

  // Replay: the same graph with the camera read back from the file. The nodes that need the
  // scene's ground truth (camera.truth is not in a bag) are left out; nothing upstream of P
  // uses them.
  YAML::Node replay = perspecta::testing::demo_graph(kFrames);
  for (const char* node : {"true_heads", "true_objects", "evaluate", "images", "json"}) replay["nodes"].remove(node);
  YAML::Node camera;
  camera["plugin"] = "sensor.rosbag2";
  camera["params"]["bag"] = file.string();
  camera["params"]["rgb_topic"] = "/camera/rgb";
  camera["params"]["depth_topic"] = "/camera/depth";
  camera["params"]["camera_info_topic"] = "/camera/calibration";
  camera["params"]["robot_frame"] = "R";
  camera["params"]["world_frame"] = "W";
  replay["nodes"]["camera"] = camera;
  failure = perspecta::testing::run_graph(replay, dir / "replay.yaml", dir / "replay");
  ASSERT_TRUE(failure.empty()) << failure;

  const auto a = read_lines(dir / "direct" / "perception" / "perception.jsonl");
  const auto b = read_lines(dir / "replay" / "perception" / "perception.jsonl");
  ASSERT_EQ(a.size(), std::size_t(kFrames));
  ASSERT_EQ(b.size(), a.size());
  int people = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    people += a[k]["heads"].get<int>();
    // Colour, depth (32FC1) and intrinsics come back bit for bit; the poses T_R_K and T_W_R pass
    // through a quaternion (TF), which changes them by rounding (~1e-16), and the stamp is cut
    // to nanoseconds. perception.jsonl prints o_H with 9 significant digits, so such a change
    // can at most flip a last digit: 1e-7 m allows that and nothing more. Ids, labels,
    // visibility and sides must be equal. (Measured: the two files are byte for byte the same.)
    EXPECT_EQ(difference(a[k], b[k], 1e-7), "") << "frame " << k << "\ndirect: " << a[k].dump() << "\nreplay: " << b[k].dump();
  }
  EXPECT_GT(people, 0);  // the frames show the scene's people: P is not empty

  // The recording, message by message, with the npm clients (when scripts/setup installed them).
  const std::string missing = perspecta::testing::missing_node_package("@foxglove/rosmsg2-serialization");
  if (!missing.empty()) {
    std::cout << "[ SKIPPED  ] the recording's validation with @foxglove/rosmsg2-serialization: " << missing << "\n";
    return;
  }
  const fs::path report = dir / "ros2_report.json";
  EXPECT_EQ(perspecta::testing::run_node("ros2_validate.mjs", file.string() + " " + report.string()), 0);
  std::ifstream in(report);
  const auto r = json::parse(in);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["profile"], "ros2");
  int views = 0;
  for (auto it = r["topics"].begin(); it != r["topics"].end(); ++it) {
    const auto& t = it.value();
    if (t["message_encoding"] == "cdr") {
      EXPECT_EQ(t["reencoded_equal"], t["count"]) << it.key();
    }
    views += it.key().rfind("/views/", 0) == 0;
  }
  EXPECT_EQ(views, 2);
  for (const char* topic : {"/camera/rgb", "/camera/depth", "/camera/calibration", "/tf", "/cloud"}) {
    EXPECT_EQ(r["topics"][topic]["count"], kFrames) << topic;
  }
  EXPECT_EQ(r["topics"]["/camera/rgb"]["first"]["width"], 640);
  EXPECT_EQ(r["topics"]["/camera/depth"]["first"]["encoding"], "32FC1");
  EXPECT_GT(r["topics"]["/cloud"]["first"]["width"].get<int>(), 100000);  // most of the 640x480 pixels
}
