// A graph split over processes (process: on its nodes, perspecta launch) writes the same
// files as the one-process run of the same YAML: configs/perspective_taking.yaml with its
// sources (nodes without inputs) in process "camera" and every other node in "perception".
// Generic over the config's edges: whatever crosses between the parts goes through DDS.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "../../../support/config_copy.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "perspecta/testing/temp_dir.hpp"
#include "private_network.hpp"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run(const std::string& args) {
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta " + args;
  return std::system(cmd.c_str());
}

// The config with `process:` on every node, next to links to configs/* so relative files resolve.
fs::path split_config(const fs::path& dir) {
  const fs::path configs = fs::path(PERSPECTA_SOURCE_DIR) / "configs";
  for (const auto& e : fs::directory_iterator(configs))
    if (e.path().filename() != "perspective_taking.yaml") fs::create_symlink(e.path(), dir / e.path().filename());
  YAML::Node root = YAML::LoadFile((configs / "perspective_taking.yaml").string());
  for (auto it = root["nodes"].begin(); it != root["nodes"].end(); ++it) {
    const bool source = !it->second["inputs"] || it->second["inputs"].size() == 0;
    it->second["process"] = source ? "camera" : "perception";
  }
  root.remove("variants");
  perspecta::testing::absolutise_parent_paths(root["nodes"], configs);
  const fs::path file = dir / "perspective_taking_split.yaml";
  std::ofstream(file) << YAML::Dump(root) << "\n";
  return file;
}

// Every file of a run directory except those that record the run itself.
std::set<fs::path> output_files(const fs::path& run) {
  std::set<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(run)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), run);
    const std::string name = rel.filename().string();
    if (name == "run.json" || name == "timing.json" || name == "inputs.jsonl" || name == "metrics.jsonl") continue;
    out.insert(rel);
  }
  return out;
}

}  // namespace

TEST(DdsSplitRun, SplitRunWritesByteIdenticalFilesAndTheSameP) {
  PERSPECTA_REQUIRE_PRIVATE_NETWORK();
  const fs::path dir = perspecta::testing::fresh_test_dir("dds", "split");
  const fs::path cfg = split_config(dir);
  const std::string common = " --frames 4 --quiet";
  ASSERT_EQ(run("run " + cfg.string() + " --out " + (dir / "one").string() + common), 0);
  ASSERT_EQ(run("launch " + cfg.string() + " --out " + (dir / "split").string() + common +
                " --interface lo --no-multicast --peer 127.0.0.1 --bridge-wait 60"),
            0);
  const std::vector<std::string> parts = {"camera", "perception"};

  // Every sink file of the one-process run, byte-identical, in exactly one part.
  std::size_t compared = 0;
  for (const fs::path& rel : output_files(dir / "one")) {
    SCOPED_TRACE(rel.string());
    int found = 0;
    for (const auto& part : parts)
      if (fs::exists(dir / "split" / part / rel)) {
        ++found;
        EXPECT_EQ(read(dir / "split" / part / rel), read(dir / "one" / rel));
        ++compared;
      }
    EXPECT_EQ(found, 1);
  }
  EXPECT_GT(compared, 4u);
  // P itself (perspective.matrix's output as sink.json records it).
  const std::string P = read(dir / "one" / "json" / "records.jsonl");
  EXPECT_NE(P.find("perspecta.PerceptionMatrix"), std::string::npos);
  EXPECT_EQ(read(dir / "split" / "perception" / "json" / "records.jsonl"), P);

  // metrics.jsonl: the part with the evaluators writes the one-process file byte for byte.
  const std::string metrics = read(dir / "one" / "metrics.jsonl");
  EXPECT_FALSE(metrics.empty());
  std::string split_metrics;
  for (const auto& part : parts) split_metrics += read(dir / "split" / part / "metrics.jsonl");
  EXPECT_EQ(split_metrics, metrics);

  // run.json of each part records the part and its peers.
  for (const auto& part : parts) {
    const auto run_json = nlohmann::json::parse(read(dir / "split" / part / "run.json"));
    EXPECT_EQ(run_json["process"], part);
    EXPECT_EQ(run_json["status"], "ok");
    ASSERT_FALSE(run_json["peers"].empty());
    for (const auto& peer : run_json["peers"]) {
      EXPECT_NE(peer["process"], part);
      EXPECT_EQ(peer["direction"], part == "camera" ? "publishes" : "subscribes");
      EXPECT_EQ(peer["topic"].get<std::string>().rfind("/perspecta/perspective_taking_split/", 0), 0u);
    }
  }
}

TEST(DdsSplitRun, ProcessKeyIsIgnoredWithoutProcessOption) {
  const fs::path dir = perspecta::testing::fresh_test_dir("dds", "noprocess");
  const fs::path cfg = split_config(dir);
  ASSERT_EQ(run("validate " + cfg.string()), 0);
  EXPECT_NE(run("run " + cfg.string() + " --process nowhere --out " + (dir / "x").string() + " --quiet 2>" +
                (dir / "err.txt").string()),
            0);
  const std::string err = read(dir / "err.txt");
  EXPECT_NE(err.find("no node runs in process 'nowhere'"), std::string::npos) << err;
  EXPECT_NE(err.find("camera, perception"), std::string::npos) << err;
}
