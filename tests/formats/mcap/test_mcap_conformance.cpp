// Conformance both ways against @mcap/core (the MCAP project's TypeScript implementation), with
// the MCAP conformance suite's expected record lists (one .json per feature combination).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../../support/node_client.hpp"
#include "conformance_json.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace perspecta::mcap;
using namespace perspecta::mcap::testing;

namespace {

std::vector<fs::path> suite_lists(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() == ".json") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

json load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// What an indexed reader yields for a list: schemas, channels, messages (log time order) and
// statistics, as @mcap/core's indexed reader reports them.
json indexed_view(const json& records) {
  json out{{"schemas", json::array()}, {"channels", json::array()}, {"messages", json::array()},
           {"statistics", json::array()}};
  std::set<std::string> schemas, channels;
  std::vector<std::pair<std::uint64_t, json>> messages;
  for (const auto& r : records) {
    const std::string type = r["type"];
    std::string id;
    for (const auto& kv : r["fields"]) {
      if (kv[0] == "id") id = kv[1];
    }
    if (type == "Schema" && schemas.insert(id).second) out["schemas"].push_back(r);
    if (type == "Channel" && channels.insert(id).second) out["channels"].push_back(r);
    if (type == "Message") messages.emplace_back(std::stoull(r["fields"][2][1].get<std::string>()), r);  // log_time
    if (type == "Statistics") out["statistics"].push_back(r);
  }
  std::stable_sort(messages.begin(), messages.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& m : messages) out["messages"].push_back(m.second);
  return out;
}

}  // namespace

TEST(McapConformance, ReaderReproducesEveryListMcapCoreWrote) {
  PERSPECTA_REQUIRE_DATA(suite, "mcap-conformance");
  PERSPECTA_REQUIRE_NODE_PACKAGE("@mcap/core");
  const fs::path out = perspecta::testing::fresh_test_dir("mcap", "from-mcap-core");
  ASSERT_EQ(perspecta::testing::run_node("mcap_conformance.mjs", "write " + suite.string() + " " + out.string()), 0);
  int checked = 0;
  for (const auto& list : suite_lists(suite)) {
    const fs::path file = out / (list.stem().string() + ".mcap");
    SCOPED_TRACE(list.filename().string());
    json got;
    try {
      got = read_conformance_list(file.string());
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(got["records"], load(list)["records"]);
    ++checked;
  }
  EXPECT_EQ(checked, 416);  // every list of the suite, pad variants included
}

TEST(McapConformance, McapCoreReadsBackEveryListThisWriterWrote) {
  PERSPECTA_REQUIRE_DATA(suite, "mcap-conformance");
  PERSPECTA_REQUIRE_NODE_PACKAGE("@mcap/core");
  const fs::path out = perspecta::testing::fresh_test_dir("mcap", "to-mcap-core");
  const auto lists = suite_lists(suite);
  for (const auto& list : lists) {
    write_conformance_list(load(list)["records"], features_of(list.filename().string()),
                           (out / (list.stem().string() + ".mcap")).string());
  }
  ASSERT_EQ(perspecta::testing::run_node("mcap_conformance.mjs", "read " + out.string()), 0);
  int streamed = 0, indexed = 0;
  for (const auto& list : lists) {
    SCOPED_TRACE(list.filename().string());
    const fs::path base = out / list.stem();
    ASSERT_FALSE(fs::exists(base.string() + ".error.txt")) << std::ifstream(base.string() + ".error.txt").rdbuf();
    const json expected = load(list)["records"];
    EXPECT_EQ(load(base.string() + ".stream.json")["records"], expected);
    ++streamed;
    if (fs::exists(base.string() + ".indexed.json")) {
      EXPECT_EQ(load(base.string() + ".indexed.json"), indexed_view(expected));
      ++indexed;
    }
  }
  EXPECT_EQ(streamed, 416);
  EXPECT_EQ(indexed, 16);  // the variants with ch, chx, mx, rch and rsh: what its indexed reader needs
}

TEST(McapConformance, McapCoreReadsThisWritersLz4AndZstdChunks) {
  PERSPECTA_REQUIRE_DATA(suite, "mcap-conformance");
  PERSPECTA_REQUIRE_NODE_PACKAGE("@mcap/core");
  const fs::path out = perspecta::testing::fresh_test_dir("mcap", "compressed");
  const fs::path list = suite / "TenMessages" / "TenMessages-ch-chx-mx-rch-rsh-st-sum.json";
  ASSERT_TRUE(fs::exists(list)) << list;
  const json expected = load(list)["records"];
  for (const std::string compression : {"lz4", "zstd"}) {
    write_conformance_list(expected, features_of(list.filename().string()),
                           (out / ("compressed_" + compression + "_" + list.stem().string() + ".mcap")).string(),
                           compression);
  }
  ASSERT_EQ(perspecta::testing::run_node("mcap_conformance.mjs", "read " + out.string()), 0);
  for (const std::string compression : {"lz4", "zstd"}) {
    SCOPED_TRACE(compression);
    const std::string base = (out / ("compressed_" + compression + "_" + list.stem().string())).string();
    ASSERT_FALSE(fs::exists(base + ".error.txt")) << std::ifstream(base + ".error.txt").rdbuf();
    // Offsets and sizes change with compression; the content does not.
    json got = load(base + ".indexed.json");
    EXPECT_EQ(got, indexed_view(expected));
    EXPECT_EQ(got["messages"].size(), 10u);
  }
}
