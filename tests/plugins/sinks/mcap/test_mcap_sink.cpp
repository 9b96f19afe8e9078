// sink.mcap on hand-made messages: channels, chunking and compression, and every Foxglove
// message valid against @foxglove/schemas' JSON schemas.
#include <cstring>
#include <fstream>
#include <limits>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "../../../support/node_client.hpp"
#include "../sink_test_messages.hpp"
#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/summary_reader.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/rosbag2/bag_reader.hpp"
#include "perspecta/sinks/foxglove_json.hpp"
#include "perspecta/sinks/mcap_sink.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace perspecta;

namespace {

void feed_tick(perspecta::testing::Harness& h, int i) {
  const auto t = perspecta_test::sink_tick(i);
  h.push("frame", t.frame).push("cloud", t.cloud).push("heads", t.heads).push("objects", t.objects)
      .push("visibility", t.visibility).push("views", t.views).push("metrics", t.metrics);
  h.tick();
}

fs::path record(const std::string& name, const std::string& compression, int ticks, const std::string& encoding = "json",
              bool threaded = true) {
  const fs::path dir = perspecta::testing::fresh_test_dir("sink-mcap", name);
  fs::create_directories(dir);
  const fs::path file = dir / "run.mcap";
  perspecta::testing::Harness h(std::make_unique<sinks::McapSink>(), "mcap");
  h.param("path", file.string()).param("compression", compression).param("chunk_kb", 4).param("encoding", encoding)
      .param("threaded", threaded).open();
  for (int i = 0; i < ticks; ++i) feed_tick(h, i);
  h.finish();
  return file;
}

}  // namespace

TEST(McapSink, WritesEveryChannelChunkedCompressedAndIndexed) {
  for (const std::string compression : {"zstd", "lz4", "none"}) {
    SCOPED_TRACE(compression);
    const fs::path file = record("channels-" + compression, compression, 5);
    std::map<std::string, int> per_topic;
    mcap::StreamReader reader(file.string());
    while (auto r = reader.next()) {
      if (const auto* m = std::get_if<mcap::Message>(&r->record)) ++per_topic[reader.channels().at(m->channel_id).topic];
    }
    const std::map<std::string, int> expected = {{"/camera/rgb", 5}, {"/camera/depth", 5}, {"/camera/calibration", 5},
                                                 {"/tf", 5}, {"/cloud", 5}, {"/scene", 5}, {"/views/person_3", 5},
                                                 {"/metrics", 5}};
    EXPECT_EQ(per_topic, expected);
    const auto summary = mcap::read_summary(file.string());
    ASSERT_TRUE(summary && summary->statistics);
    EXPECT_EQ(summary->statistics->message_count, 40u);
    ASSERT_GT(summary->chunk_indexes.size(), 1u);  // 4 KiB chunks
    for (const auto& c : summary->chunk_indexes) {
      EXPECT_EQ(c.compression, compression == "none" ? "" : compression);
      EXPECT_FALSE(c.message_index_offsets.empty());
    }
    EXPECT_EQ(summary->channels.size(), 8u);
  }
}

TEST(McapSink, EveryFoxgloveMessageValidatesAgainstFoxgloveSchemas) {
  PERSPECTA_REQUIRE_NODE_PACKAGE("@foxglove/schemas");
  PERSPECTA_REQUIRE_NODE_PACKAGE("ajv");
  const fs::path file = record("schemas", "zstd", 3);
  const fs::path report = file.parent_path() / "report.json";
  EXPECT_EQ(perspecta::testing::run_node("foxglove_validate.mjs", file.string() + " " + report.string()), 0);
  std::ifstream in(report);
  const auto r = nlohmann::json::parse(in);
  EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
  EXPECT_EQ(r["messages"], 24);
  for (const char* s : {"foxglove.RawImage", "foxglove.CameraCalibration", "foxglove.FrameTransforms",
                        "foxglove.PointCloud", "foxglove.SceneUpdate"}) {
    EXPECT_TRUE(r["validated"].contains(s)) << s;
  }
  EXPECT_EQ(r["validated"]["foxglove.RawImage"], 9);  // rgb, depth, one view: 3 ticks
}

TEST(FoxgloveJson, Base64AndTimeAreExact) {
  EXPECT_EQ(sinks::base64("", 0), "");
  EXPECT_EQ(sinks::base64("f", 1), "Zg==");
  EXPECT_EQ(sinks::base64("fo", 2), "Zm8=");
  EXPECT_EQ(sinks::base64("foobar", 6), "Zm9vYmFy");
  EXPECT_EQ(sinks::foxglove_time(1.5), (nlohmann::json{{"sec", 1}, {"nsec", 500000000}}));
  EXPECT_EQ(sinks::foxglove_time(-3), (nlohmann::json{{"sec", 0}, {"nsec", 0}}));
}

namespace {

// RFC 4648 §4, one character at a time: the reference for the table-driven encoder.
std::string reference_base64(const std::uint8_t* p, std::size_t n) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (i + 1 < n ? std::uint32_t(p[i + 1]) << 8 : 0) |
                            (i + 2 < n ? p[i + 2] : 0);
    out += k[v >> 18];
    out += k[(v >> 12) & 63];
    out += i + 1 < n ? k[(v >> 6) & 63] : '=';
    out += i + 2 < n ? k[v & 63] : '=';
  }
  return out;
}

}  // namespace

TEST(FoxgloveJson, Base64EqualsTheRfcEncodingForEveryLength) {
  std::vector<std::uint8_t> bytes(300);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 131 + (i >> 3) * 17);
  for (std::size_t offset : {0u, 1u, 5u}) {
    for (std::size_t n = 0; n + offset <= bytes.size(); ++n) {
      ASSERT_EQ(sinks::base64(bytes.data() + offset, n), reference_base64(bytes.data() + offset, n)) << n;
    }
  }
}

TEST(FoxgloveJson, TextWrittenInPartsIsTheFieldsAndTheBase64OfTheBytes) {
  // An organized cloud with NaN points and colours: the finite points, packed x y z r g b a.
  PointCloud cloud;
  cloud.width = 50;
  cloud.height = 40;
  for (int i = 0; i < 2000; ++i) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    cloud.points.push_back(i % 7 == 3 ? Eigen::Vector3f(nan, nan, nan) : Eigen::Vector3f(0.001f * i, -0.5f * i, 2.0f + i));
    cloud.colors.push_back({std::uint8_t(i), std::uint8_t(i * 3), std::uint8_t(i * 5)});
  }
  for (const int stride : {1, 3}) {
    SCOPED_TRACE(stride);
    std::vector<std::uint8_t> packed;
    for (std::size_t i = 0; i < cloud.size(); i += std::size_t(stride)) {
      if (!cloud.points[i].allFinite()) continue;
      const auto* b = reinterpret_cast<const std::uint8_t*>(cloud.points[i].data());
      packed.insert(packed.end(), b, b + 12);
      packed.insert(packed.end(), {cloud.colors[i][2], cloud.colors[i][1], cloud.colors[i][0], 255});
    }
    const sinks::JsonWithData m = sinks::point_cloud(cloud, 2.5, stride);
    const auto j = nlohmann::json::parse(m.text());
    EXPECT_EQ(j["data"], reference_base64(packed.data(), packed.size()));
    nlohmann::json fields = j;
    fields.erase("data");
    EXPECT_EQ(fields, m.fields);
    EXPECT_EQ(j["point_stride"], 16);
    const sinks::JsonText t = m.json_text();
    EXPECT_EQ(t.size(), m.text().size());
  }
  // An image's pixels, referenced: the same text as the DOM with "data" filled in.
  ColorImage img(7, 5, 0);
  for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<std::uint8_t>(i * 29);
  const sinks::JsonWithData im = sinks::raw_image(img, 1.0, "K_optical");
  nlohmann::json dom = im.fields;
  dom["data"] = reference_base64(img.data.data(), img.data.size());
  EXPECT_EQ(nlohmann::json::parse(im.text()), dom);
  // Blocks that break the multiple-of-3 rule, or more bytes than announced, are refused.
  sinks::JsonText bad;
  bad.data_size = 4;
  bad.blocks = [](const std::function<void(const std::uint8_t*, std::size_t)>& emit) {
    const std::uint8_t b[4] = {1, 2, 3, 4};
    emit(b, 2);
    emit(b, 2);
  };
  EXPECT_THROW(bad.str(), std::logic_error);
  bad.data_size = 1;
  EXPECT_THROW(bad.str(), std::logic_error);
}

TEST(McapSink, Ros2EncodingWritesABagThatTheRosbag2ReaderDecodes) {
  for (const bool threaded : {true, false}) {
    SCOPED_TRACE(threaded ? "threaded" : "inline");
    const fs::path file = record(std::string("ros2-") + (threaded ? "threaded" : "inline"), "zstd", 4, "ros2", threaded);
    mcap::StreamReader reader(file.string());
    std::string profile;
    while (auto r = reader.next()) {
      if (const auto* h = std::get_if<mcap::Header>(&r->record)) profile = h->profile;
    }
    EXPECT_EQ(profile, "ros2");
    const std::map<std::string, std::pair<std::string, std::string>> expected = {
        {"/camera/rgb", {"sensor_msgs/msg/Image", "cdr"}},       {"/camera/depth", {"sensor_msgs/msg/Image", "cdr"}},
        {"/camera/calibration", {"sensor_msgs/msg/CameraInfo", "cdr"}}, {"/tf", {"tf2_msgs/msg/TFMessage", "cdr"}},
        {"/cloud", {"sensor_msgs/msg/PointCloud2", "cdr"}},      {"/views/person_3", {"sensor_msgs/msg/Image", "cdr"}},
        {"/scene", {"foxglove.SceneUpdate", "json"}},            {"/metrics", {"perspecta.Metrics", "json"}}};
    std::map<std::string, std::pair<std::string, std::string>> channels;
    for (const auto& [id, c] : reader.channels()) {
      const auto& schema = reader.schemas().at(c.schema_id);
      channels[c.topic] = {schema.name, c.message_encoding};
      EXPECT_EQ(schema.encoding, c.message_encoding == "cdr" ? "ros2msg" : "jsonschema") << c.topic;
    }
    EXPECT_EQ(channels, expected);

    // perspecta_rosbag2 reads it as a bag: every CDR message decodes from the file's schemas.
    rosbag2::BagReader bag(file.string());
    std::map<std::string, int> decoded;
    while (auto m = bag.next()) {
      const auto& topic = bag.topics()[m->topic];
      if (topic.serialization_format != "cdr") continue;
      const cdr::Value v = bag.decode(*m);
      ++decoded[topic.name];
      if (topic.name == "/camera/depth") {
        EXPECT_EQ(v["encoding"].text(), "32FC1");
        float z;
        std::memcpy(&z, v["data"].bytes.data(), 4);
        EXPECT_EQ(z, 1.5f);
      }
      if (topic.name == "/camera/rgb") {
        EXPECT_EQ(v["encoding"].text(), "rgb8");
        EXPECT_EQ(v["data"].bytes.size(), 8u * 6 * 3);
      }
    }
    EXPECT_EQ(decoded, (std::map<std::string, int>{{"/camera/rgb", 4}, {"/camera/depth", 4}, {"/camera/calibration", 4},
                                                   {"/tf", 4}, {"/cloud", 4}, {"/views/person_3", 4}}));
  }
}

TEST(McapSink, Ros2MessagesDecodeWithFoxgloveRos2Serialization) {
  PERSPECTA_REQUIRE_NODE_PACKAGE("@foxglove/rosmsg");
  PERSPECTA_REQUIRE_NODE_PACKAGE("@foxglove/rosmsg2-serialization");
  for (const std::string compression : {"zstd", "lz4", "none"}) {
    SCOPED_TRACE(compression);
    const fs::path file = record("ros2-js-" + compression, compression, 3, "ros2");
    const fs::path report = file.parent_path() / "ros2_report.json";
    EXPECT_EQ(perspecta::testing::run_node("ros2_validate.mjs", file.string() + " " + report.string()), 0);
    std::ifstream in(report);
    const auto r = nlohmann::json::parse(in);
    EXPECT_TRUE(r["failures"].empty()) << r["failures"].dump(1);
    EXPECT_EQ(r["profile"], "ros2");
    EXPECT_EQ(r["messages"], 24);
    for (const char* topic : {"/camera/rgb", "/camera/depth", "/camera/calibration", "/tf", "/cloud", "/views/person_3"}) {
      EXPECT_EQ(r["topics"][topic]["count"], 3) << topic;
      EXPECT_EQ(r["topics"][topic]["reencoded_equal"], 3) << topic;
    }
    const auto& rgb = r["topics"]["/camera/rgb"]["first"];
    EXPECT_EQ(rgb["encoding"], "rgb8");
    EXPECT_EQ(rgb["width"], 8);
    EXPECT_EQ(rgb["step"], 24);
    EXPECT_EQ(rgb["data_length"], 8 * 6 * 3);
    EXPECT_EQ(rgb["first_bytes"], nlohmann::json({100, 100, 100, 100, 100, 100}));
    EXPECT_EQ(rgb["stamp"]["sec"], 10);
    const auto& depth = r["topics"]["/camera/depth"]["first"];
    EXPECT_EQ(depth["encoding"], "32FC1");
    EXPECT_EQ(depth["first_float"], 1.5);
    const auto& info = r["topics"]["/camera/calibration"]["first"];
    EXPECT_EQ(info["k"], nlohmann::json({6.0, 0.0, 3.5, 0.0, 6.0, 2.5, 0.0, 0.0, 1.0}));
    const auto& cloud = r["topics"]["/cloud"]["first"];
    EXPECT_EQ(cloud["width"], 48);  // every pixel of the 8x6 frame has depth
    EXPECT_EQ(cloud["point_step"], 16);
    EXPECT_EQ(cloud["fields"].size(), 4u);
    std::vector<std::string> children;
    for (const auto& t : r["topics"]["/tf"]["first"]["transforms"]) children.push_back(t["child"]);
    EXPECT_EQ(children, (std::vector<std::string>{"K", "K_optical", "R", "H3"}));
  }
}

TEST(McapSink, AWriteFailureOnTheWriterThreadIsReportedNamingTheFile) {
  // /dev/full opens, and every write to it fails (ENOSPC): the writer thread's error reaches the
  // graph at the next tick or at finish, naming the node and the file.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  for (const bool threaded : {true, false}) {
    SCOPED_TRACE(threaded ? "threaded" : "inline");
    perspecta::testing::Harness h(std::make_unique<sinks::McapSink>(), "mcap");
    h.param("path", "/dev/full").param("encoding", "ros2").param("chunk_kb", 4).param("threaded", threaded).open();
    std::string error;
    try {
      for (int i = 0; i < 20; ++i) feed_tick(h, i);
      h.finish();
    } catch (const RuntimeFailure& e) {
      error = e.what();
    }
    EXPECT_NE(error.find("mcap"), std::string::npos) << error;
    EXPECT_NE(error.find("/dev/full"), std::string::npos) << error;
  }
}

namespace {
// The keys of a rosbag2 `offered_qos_profiles` YAML, nested keys as "deadline.sec".
std::set<std::string> qos_keys(const std::string& yaml) {
  const YAML::Node list = YAML::Load(yaml);
  std::set<std::string> keys;
  if (!list.IsSequence() || list.size() == 0) return keys;
  for (const auto& kv : list[0]) {
    const std::string k = kv.first.as<std::string>();
    if (kv.second.IsMap())
      for (const auto& sub : kv.second) keys.insert(k + "." + sub.first.as<std::string>());
    else
      keys.insert(k);
  }
  return keys;
}
}  // namespace

TEST(McapSink, Ros2ChannelsOfferTheirQosAsRosbag2RecordsIt) {
  const fs::path file = record("ros2-qos", "zstd", 2, "ros2");
  const auto summary = mcap::read_summary(file.string());
  ASSERT_TRUE(summary);
  ASSERT_FALSE(summary->channels.empty());
  std::set<std::string> ours;
  int cdr_channels = 0;
  for (const auto& [id, channel] : summary->channels) {
    SCOPED_TRACE(channel.topic);
    if (channel.message_encoding != "cdr") {   // the JSON channels (scene, views, metrics) are not ROS 2 topics
      EXPECT_EQ(channel.metadata.count("offered_qos_profiles"), 0u);
      continue;
    }
    ++cdr_channels;
    ASSERT_EQ(channel.metadata.count("offered_qos_profiles"), 1u);
    const YAML::Node qos = YAML::Load(channel.metadata.at("offered_qos_profiles"));
    ASSERT_TRUE(qos.IsSequence());
    ASSERT_EQ(qos.size(), 1u);
    EXPECT_EQ(qos[0]["reliability"].as<int>(), 1);   // RELIABLE
    EXPECT_EQ(qos[0]["durability"].as<int>(), 2);    // VOLATILE
    EXPECT_EQ(qos[0]["history"].as<int>(), 1);       // KEEP_LAST
    EXPECT_EQ(qos[0]["depth"].as<int>(), 10);
    ours = qos_keys(channel.metadata.at("offered_qos_profiles"));
  }
  EXPECT_GE(cdr_channels, 5);   // /tf, /camera/calibration, /camera/rgb, /camera/depth, /cloud, views
  // The same fields as a bag that rosbag2 itself recorded (its mcap-cdr_test bag).
  PERSPECTA_REQUIRE_DATA(bags, "ros2-bags");
  const auto theirs_summary = mcap::read_summary((bags / "mcap-cdr_test" / "cdr_test_0.mcap").string());
  ASSERT_TRUE(theirs_summary);
  ASSERT_FALSE(theirs_summary->channels.empty());
  for (const auto& [id, channel] : theirs_summary->channels) {
    SCOPED_TRACE(channel.topic);
    ASSERT_EQ(channel.metadata.count("offered_qos_profiles"), 1u);
    EXPECT_EQ(qos_keys(channel.metadata.at("offered_qos_profiles")), ours);
  }
}
