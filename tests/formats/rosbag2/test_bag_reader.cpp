// The rosbag2 project's own test bags (cdr_test in .mcap and .db3, talker in .mcap): every
// message decodes, and bag_info matches their metadata.yaml.
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "perspecta/data_text.hpp"

#include "perspecta/cdr/cdr_decoder.hpp"
#include "perspecta/rosbag2/bag_info.hpp"
#include "perspecta/rosbag2/bag_reader.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace perspecta::rosbag2;

namespace {

void expect_info_matches_metadata(const fs::path& bag) {
  SCOPED_TRACE(bag.string());
  const YAML::Node meta = YAML::LoadFile((bag / "metadata.yaml").string())["rosbag2_bagfile_information"];
  const BagInfo info = bag_info(bag.string());
  EXPECT_EQ(info.message_count, meta["message_count"].as<std::uint64_t>());
  EXPECT_EQ(info.start_ns, meta["starting_time"]["nanoseconds_since_epoch"].as<std::uint64_t>());
  EXPECT_EQ(info.end_ns - info.start_ns, meta["duration"]["nanoseconds"].as<std::uint64_t>());
  EXPECT_EQ(info.storage_identifier, meta["storage_identifier"].as<std::string>());
  std::size_t listed = 0;
  for (const auto& t : meta["topics_with_message_count"]) {
    const std::string name = t["topic_metadata"]["name"].as<std::string>();
    const auto count = t["message_count"].as<std::uint64_t>();
    const auto it = std::find_if(info.topics.begin(), info.topics.end(), [&](const TopicInfo& x) { return x.name == name; });
    if (it == info.topics.end()) {
      // rosbag2 lists topics it subscribed to; a storage file only declares topics with messages.
      EXPECT_EQ(count, 0u) << name;
      continue;
    }
    ++listed;
    EXPECT_EQ(it->message_count, count) << name;
    EXPECT_EQ(it->type, t["topic_metadata"]["type"].as<std::string>()) << name;
    EXPECT_EQ(it->serialization_format, "cdr") << name;
  }
  EXPECT_EQ(listed, info.topics.size());
  EXPECT_TRUE(info.unknown_types.empty());
}

// Decodes every message; returns the count. The decoder must consume each message exactly
// (up to the CDR end padding to 4 bytes).
std::size_t decode_all(const fs::path& bag, std::vector<perspecta::cdr::Value>* values = nullptr) {
  BagReader reader(bag.string());
  std::size_t n = 0;
  while (auto m = reader.next()) {
    const auto& topic = reader.topics().at(m->topic);
    SCOPED_TRACE(topic.name);
    const auto v = reader.decode(*m);
    const std::size_t used = perspecta::cdr::cdr_consumed(reader.registry(), topic.type, m->data.data(), m->data.size());
    EXPECT_LE(used, m->data.size());
    EXPECT_LT(m->data.size() - used, 4u) << "undecoded bytes after the message";
    if (values) values->push_back(v);
    ++n;
  }
  return n;
}

// A writable copy of the rosbag2 project's cdr_test .db3 in a fresh folder, changed by `sql`.
fs::path edited_cdr_test_db3(const fs::path& bags, const std::string& test, const std::string& sql) {
  const auto dir = perspecta::testing::fresh_test_dir("rosbag2", test);
  const fs::path db = dir / (test + ".db3");
  fs::copy_file(bags / "sqlite3-cdr_test" / "cdr_test_0.db3", db);
  fs::permissions(db, fs::perms::owner_read | fs::perms::owner_write);
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(h, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(h);
  sqlite3_close(h);
  return db;
}

}  // namespace

TEST(Rosbag2, BagInfoMatchesMetadataOfEveryTestBag) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  for (const char* b : {"mcap-cdr_test", "sqlite3-cdr_test", "mcap-talker"}) expect_info_matches_metadata(bags / b);
}

TEST(Rosbag2, EveryMessageOfEveryTestBagDecodes) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  std::vector<perspecta::cdr::Value> mcap_values, db3_values, talker;
  EXPECT_EQ(decode_all(bags / "mcap-cdr_test", &mcap_values), 7u);
  EXPECT_EQ(decode_all(bags / "sqlite3-cdr_test", &db3_values), 7u);
  EXPECT_EQ(decode_all(bags / "mcap-talker", &talker), 20u);
  // The two storages of cdr_test hold the same messages: same decoded values.
  ASSERT_EQ(mcap_values.size(), db3_values.size());
  for (std::size_t i = 0; i < mcap_values.size(); ++i) {
    ASSERT_EQ(mcap_values[i].fields.size(), db3_values[i].fields.size());
    for (std::size_t k = 0; k < mcap_values[i].fields.size(); ++k) {
      EXPECT_EQ(mcap_values[i].fields[k].first, db3_values[i].fields[k].first);
    }
  }
  // talker: std_msgs/String "Hello, world! N" on /topic, N = 0, 1, ... in order, and the
  // matching rcl_interfaces/Log "Publishing: 'Hello, world! N'" on /rosout.
  int hello = 0, logs = 0;
  for (const auto& v : talker) {
    if (v.has("data")) {
      EXPECT_EQ(v["data"].text(), "Hello, world! " + std::to_string(hello++));
    }
    if (v.has("msg")) {
      EXPECT_EQ(v["msg"].text(), "Publishing: 'Hello, world! " + std::to_string(logs++) + "'");
    }
  }
  EXPECT_EQ(hello, 10);
  EXPECT_EQ(logs, 10);
}

TEST(Rosbag2, BasicTypesDecodeToTheValuesOfBothStorages) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  for (const char* b : {"mcap-cdr_test", "sqlite3-cdr_test"}) {
    SCOPED_TRACE(b);
    BagReader reader((bags / b).string());
    int basic = 0;
    while (auto m = reader.next()) {
      if (reader.topics()[m->topic].type != "test_msgs/msg/BasicTypes") continue;
      const auto v = reader.decode(*m);
      EXPECT_EQ(v.fields.size(), 13u);
      EXPECT_EQ(v["bool_value"].kind, perspecta::cdr::Value::Kind::Bool);
      EXPECT_EQ(v["float64_value"].kind, perspecta::cdr::Value::Kind::Float);
      ++basic;
    }
    EXPECT_EQ(basic, 3);
  }
}

TEST(Rosbag2, MissingTopicNamesTheBagAndItsTopics) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  BagReader reader((bags / "mcap-talker").string());
  try {
    reader.topic_index("/camera/image");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mcap-talker"), std::string::npos) << what;
    EXPECT_NE(what.find("'/camera/image'"), std::string::npos) << what;
    EXPECT_NE(what.find("/rosout"), std::string::npos) << what;
  }
  EXPECT_THROW(BagReader((bags / "no-such-bag").string()), std::runtime_error);
}

TEST(Rosbag2, Db3WithAnUnknownTypeIsListedAndItsDecodeNamesFileAndTopic) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  const fs::path db = edited_cdr_test_db3(bags, "unknown-type",
                                          "UPDATE topics SET type='acme_msgs/msg/Gadget' WHERE name='/test_topic';"
                                          "DELETE FROM message_definitions WHERE topic_type='test_msgs/msg/BasicTypes';");
  const BagInfo info = bag_info(db.string());
  EXPECT_EQ(info.unknown_types, std::vector<std::string>{"acme_msgs/msg/Gadget"});
  EXPECT_NE(format_bag_info(info).find("Unknown type:      acme_msgs/msg/Gadget"), std::string::npos);
  BagReader reader(db.string());
  bool named = false;
  while (auto m = reader.next()) {
    if (reader.topics()[m->topic].name != "/test_topic") continue;
    try {
      reader.decode(*m);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      named = what.find(db.string()) != std::string::npos && what.find("'/test_topic'") != std::string::npos &&
              what.find("acme_msgs/msg/Gadget") != std::string::npos;
      EXPECT_TRUE(named) << what;
    }
    break;
  }
  EXPECT_TRUE(named);
}

// fuzz_rosbag2's finding (2026-12-22): sqlite's message quoted a schema name of the file whose
// bytes were not UTF-8. Names read from a bag go into messages escaped (\xNN), so every error
// stays valid UTF-8 (run.json's writer refuses anything else); a topic whose type has invalid
// bytes is the same case through the reader.
TEST(Rosbag2, Db3NamesThatAreNotUtf8AreEscapedInErrors) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  const fs::path db = edited_cdr_test_db3(
      bags, "not-utf8",
      "UPDATE topics SET name=CAST(X'2F746F70FF' AS TEXT), type=CAST(X'61FE2F6D73672F42' AS TEXT) "
      "WHERE name='/test_topic';");
  BagReader reader(db.string());
  bool checked = false;
  while (auto m = reader.next()) {
    if (reader.topics()[m->topic].name != "/top\xFF") continue;
    try {
      reader.decode(*m);
      ADD_FAILURE() << "a type without a definition decoded";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_FALSE(perspecta::invalid_utf8_at(what).has_value()) << perspecta::quoted_text(what, 300);
      EXPECT_NE(what.find("'/top\\xFF'"), std::string::npos) << what;
      EXPECT_NE(what.find("'a\\xFE/msg/B'"), std::string::npos) << what;
      checked = true;
    }
    break;
  }
  EXPECT_TRUE(checked);
  try {
    reader.topic_index("/nowhere");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_FALSE(perspecta::invalid_utf8_at(e.what()).has_value());
  }
}

TEST(Rosbag2, Db3BufferEntryPointCountsMessagesAndRejectsGarbage) {
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  std::ifstream in(bags / "sqlite3-cdr_test" / "cdr_test_0.db3", std::ios::binary);
  const std::vector<std::uint8_t> image(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(count_db3_messages(image.data(), image.size()), 7u);
  std::vector<std::uint8_t> garbage(4096, 0x5A);
  EXPECT_THROW(count_db3_messages(garbage.data(), garbage.size()), std::runtime_error);
}
