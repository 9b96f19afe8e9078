// Writer -> reader round trips with each compression, and the summary a seeking reader uses.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "perspecta/mcap/record_codec.hpp"
#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/summary_reader.hpp"
#include "perspecta/mcap/writer.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace perspecta::mcap;

TEST(McapRoundTrip, EveryCompressionReadsBackEveryMessage) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "roundtrip");
  for (const std::string compression : {"", "lz4", "zstd"}) {
    SCOPED_TRACE("compression '" + compression + "'");
    const fs::path p = dir / ("rt-" + compression + ".mcap");
    WriterOptions o;
    o.compression = compression;
    o.chunk_size = 4096;
    {
      Writer w(p.string(), {"ros2", "perspecta"}, o);
      w.add_schema({1, "std_msgs/msg/String", "ros2msg", Bytes{'s', 't', 'r', 'i', 'n', 'g'}});
      w.add_channel({1, 1, "/a", "cdr", {{"offered_qos_profiles", ""}}});
      w.add_channel({2, 0, "/b", "json", {}});
      for (std::uint32_t i = 0; i < 500; ++i) {
        Bytes data(i % 97, static_cast<std::uint8_t>(i * 7));
        w.add_message(i % 3 == 0 ? 2 : 1, i, 10'000 + 3 * i, 5 + i, data.data(), data.size());
      }
      w.add_metadata({"info", {{"k", "v"}}});
      w.close();
    }
    StreamReader reader(p.string());
    std::uint32_t next = 0;
    while (auto r = reader.next()) {
      if (const auto* m = std::get_if<Message>(&r->record)) {
        ASSERT_EQ(m->sequence, next);
        EXPECT_EQ(m->channel_id, next % 3 == 0 ? 2 : 1);
        EXPECT_EQ(m->log_time, 10'000 + 3 * next);
        EXPECT_EQ(m->publish_time, 5 + next);
        ASSERT_EQ(m->data.size(), next % 97);
        if (!m->data.empty()) {
          EXPECT_EQ(m->data[0], static_cast<std::uint8_t>(next * 7));
        }
        ++next;
      }
    }
    EXPECT_EQ(next, 500u);
    EXPECT_EQ(reader.channels().at(1).topic, "/a");
    EXPECT_EQ(reader.schemas().at(1).name, "std_msgs/msg/String");

    const auto summary = read_summary(p.string());
    ASSERT_TRUE(summary.has_value());
    ASSERT_TRUE(summary->statistics.has_value());
    EXPECT_EQ(summary->statistics->message_count, 500u);
    EXPECT_EQ(summary->statistics->channel_message_counts.at(2), 167u);
    EXPECT_EQ(summary->statistics->message_start_time, 10'000u);
    EXPECT_EQ(summary->statistics->message_end_time, 10'000u + 3 * 499);
    EXPECT_EQ(summary->statistics->metadata_count, 1u);
    EXPECT_EQ(summary->channels.size(), 2u);
    EXPECT_GT(summary->chunk_indexes.size(), 3u);
    EXPECT_EQ(summary->statistics->chunk_count, summary->chunk_indexes.size());
    for (const auto& c : summary->chunk_indexes) EXPECT_EQ(c.compression, compression);
  }
}

TEST(McapRoundTrip, BufferEntryPointCountsRecordsAndRejectsGarbage) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "buffer");
  const fs::path p = dir / "b.mcap";
  {
    Writer w(p.string(), {"", ""}, {});
    w.add_channel({1, 0, "/x", "json", {}});
    const std::uint8_t data[] = {'{', '}'};
    w.add_message(1, 0, 1, 1, data, 2);
    w.close();
  }
  std::ifstream in(p, std::ios::binary);
  const Bytes b(std::istreambuf_iterator<char>(in), {});
  // Header, Channel, Message (from the chunk), MessageIndex, DataEnd, Channel, Statistics,
  // ChunkIndex, 3 SummaryOffsets, Footer.
  EXPECT_EQ(count_records(b.data(), b.size()), 12u);
  const Bytes garbage = {1, 2, 3};
  EXPECT_THROW(count_records(garbage.data(), garbage.size()), McapError);
  // A record body cut short names the field.
  try {
    decode_record(static_cast<std::uint8_t>(Opcode::Channel), garbage.data(), garbage.size());
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("schema_id"), std::string::npos) << e.what();
  }
}

TEST(McapRoundTrip, WriterRejectsUnknownCompressionAndChannel) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "writer-errors");
  WriterOptions o;
  o.compression = "brotli";
  EXPECT_THROW(Writer((dir / "x.mcap").string(), {}, o), std::invalid_argument);
  Writer w((dir / "y.mcap").string(), {}, {});
  EXPECT_THROW(w.add_message(9, 0, 0, 0, nullptr, 0), std::invalid_argument);
  EXPECT_THROW(w.add_channel({1, 5, "/z", "cdr", {}}), std::invalid_argument);
}
