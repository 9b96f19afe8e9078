// `perspecta bag info`: the command prints the counts of metadata.yaml; a bad bag exits 2
// naming it.
#include <yaml-cpp/yaml.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>

#include "perspecta/testing/data.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string& out) {
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta bag info " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  out.clear();
  while (p && std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = p ? pclose(p) : -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(BagInfoCommand, PrintsTheCountsOfMetadataYaml) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  for (const char* b : {"mcap-cdr_test", "sqlite3-cdr_test", "mcap-talker"}) {
    SCOPED_TRACE(b);
    std::string out;
    ASSERT_EQ(run((bags / b).string(), out), 0) << out;
    const YAML::Node meta = YAML::LoadFile((bags / b / "metadata.yaml").string())["rosbag2_bagfile_information"];
    EXPECT_NE(out.find("Messages:          " + meta["message_count"].as<std::string>() + "\n"), std::string::npos) << out;
    for (const auto& t : meta["topics_with_message_count"]) {
      if (t["message_count"].as<int>() == 0) continue;
      const std::string line = "Topic: " + t["topic_metadata"]["name"].as<std::string>() + " | Type: " +
                               t["topic_metadata"]["type"].as<std::string>() + " | Count: " +
                               t["message_count"].as<std::string>() + " | Serialization Format: cdr";
      EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
    }
  }
}

TEST(BagInfoCommand, DamagedOrMissingBagExitsTwoNamingIt) {
  std::string out;
  EXPECT_EQ(run("/nonexistent/bag.mcap", out), 2);
  EXPECT_NE(out.find("/nonexistent/bag.mcap"), std::string::npos) << out;
  const fs::path bad = fs::temp_directory_path() / ("perspecta-bad-" + std::to_string(::getpid()) + ".mcap");
  FILE* f = std::fopen(bad.c_str(), "wb");
  std::fputs("not an mcap file at all", f);
  std::fclose(f);
  EXPECT_EQ(run(bad.string(), out), 2);
  EXPECT_NE(out.find("bad magic"), std::string::npos) << out;
  EXPECT_NE(out.find(bad.string()), std::string::npos) << out;
  fs::remove(bad);
}
