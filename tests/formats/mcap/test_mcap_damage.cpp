// Bad input: bad magic, bad CRC, chunk length past the end, unknown compression, truncation.
// Every error names the file and the offset; a truncated file still yields every complete
// message before the damage.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/summary_reader.hpp"
#include "perspecta/mcap/writer.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace perspecta::mcap;

namespace {

Bytes read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}
void write_all(const fs::path& p, const Bytes& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// 40 messages of 100 bytes on one channel, in chunks of about 1 kB.
fs::path make_file(const fs::path& dir, const std::string& compression, bool chunks = true) {
  const fs::path p = dir / ("sample-" + (compression.empty() ? std::string("none") : compression) +
                            (chunks ? "" : "-flat") + ".mcap");
  WriterOptions o;
  o.compression = compression;
  o.use_chunks = chunks;
  o.chunk_size = 1000;
  Writer w(p.string(), {"", "test"}, o);
  w.add_schema({1, "Blob", "jsonschema", Bytes{'{', '}'}});
  w.add_channel({1, 1, "/blob", "json", {}});
  for (std::uint32_t i = 0; i < 40; ++i) {
    Bytes data(100, static_cast<std::uint8_t>(i));
    w.add_message(1, i, 1000 + i, 1000 + i, data.data(), data.size());
  }
  w.close();
  return p;
}

std::vector<std::uint32_t> read_sequences(const fs::path& p, ReadOptions o, std::optional<McapError>* damage = nullptr) {
  StreamReader reader(p.string(), o);
  std::vector<std::uint32_t> seq;
  while (auto r = reader.next()) {
    if (const auto* m = std::get_if<Message>(&r->record)) seq.push_back(m->sequence);
  }
  if (damage) *damage = reader.damage();
  return seq;
}

// Expects reading to throw a McapError naming the file and `offset`, with `text` in its message.
void expect_error(const fs::path& p, std::uint64_t offset, const std::string& text) {
  try {
    read_sequences(p, {});
    ADD_FAILURE() << "no error for " << p;
  } catch (const McapError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(e.offset(), offset) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

std::uint64_t first_chunk_offset(const fs::path& p) {
  const auto summary = read_summary(p.string());
  return summary->chunk_indexes.at(0).chunk_start_offset;
}

}  // namespace

TEST(McapDamage, BadMagicIsNamed) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "magic");
  const auto p = make_file(dir, "zstd");
  Bytes b = read_all(p);
  b[1] = 'X';
  write_all(p, b);
  expect_error(p, 0, "bad magic");
  EXPECT_THROW(read_summary(p.string()), McapError);
}

TEST(McapDamage, BadChunkCrcIsNamedWithTheChunkOffset) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "crc");
  const auto p = make_file(dir, "");  // uncompressed: a flipped byte reaches the CRC check
  const std::uint64_t chunk = first_chunk_offset(p);
  Bytes b = read_all(p);
  b[chunk + 200] ^= 0x01;
  write_all(p, b);
  expect_error(p, chunk, "CRC mismatch");
}

TEST(McapDamage, BadDataSectionCrcIsNamed) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "datacrc");
  const auto p = make_file(dir, "zstd");
  const auto summary = read_summary(p.string());
  const std::uint64_t data_end = summary->footer.summary_start - 13;  // DataEnd: 9 + 4 bytes
  Bytes b = read_all(p);
  ASSERT_EQ(b[data_end], 0x0F);
  b[data_end + 9] ^= 0xFF;
  write_all(p, b);
  expect_error(p, data_end, "data section CRC mismatch");
}

TEST(McapDamage, ChunkLengthPastTheEndIsNamed) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "length");
  const auto p = make_file(dir, "lz4");
  const std::uint64_t chunk = first_chunk_offset(p);
  Bytes b = read_all(p);
  b[chunk + 8] = 0x7F;  // the top byte of the chunk's uint64 length
  write_all(p, b);
  expect_error(p, chunk, "Chunk record of length");
  expect_error(p, chunk, "runs past the end of the file");
}

TEST(McapDamage, UnknownCompressionIsNamed) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "compression");
  const auto p = make_file(dir, "zstd");
  const std::uint64_t chunk = first_chunk_offset(p);
  Bytes b = read_all(p);
  // Chunk body: start, end, uncompressed size (3 x 8), crc (4), then the compression string.
  const std::size_t name_at = chunk + 9 + 28 + 4;
  ASSERT_EQ(std::string(b.begin() + name_at, b.begin() + name_at + 4), "zstd");
  std::copy_n("brot", 4, b.begin() + name_at);
  write_all(p, b);
  expect_error(p, chunk, "unknown compression 'brot'");
}

TEST(McapDamage, TruncatedFileYieldsEveryCompleteMessageBeforeTheDamage) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "truncated");
  for (const bool chunks : {true, false}) {
    const auto p = make_file(dir, chunks ? "zstd" : "", chunks);
    const Bytes full = read_all(p);
    const auto summary = read_summary(p.string());
    std::vector<std::uint64_t> message_ends;  // end offset of each message's container
    if (chunks) {
      std::uint32_t before = 0;
      for (const auto& c : summary->chunk_indexes) {
        // Messages per chunk from its message index length: 9 + 2 + 4 + 16 per message.
        const std::uint64_t count = (c.message_index_length - 15) / 16;
        for (std::uint64_t i = 0; i < count; ++i) message_ends.push_back(c.chunk_start_offset + c.chunk_length);
        before += static_cast<std::uint32_t>(count);
      }
      ASSERT_EQ(before, 40u);
    } else {
      StreamReader reader(p.string());
      while (auto r = reader.next()) {
        if (std::holds_alternative<Message>(r->record)) message_ends.push_back(r->offset + 9 + 22 + 100);
      }
    }
    ASSERT_EQ(message_ends.size(), 40u);
    int cuts = 0;
    for (std::uint64_t size = 0; size < full.size(); size += 7) {
      write_all(dir / "cut.mcap", Bytes(full.begin(), full.begin() + size));
      std::optional<McapError> damage;
      ReadOptions o;
      o.recover = true;
      const auto seq = read_sequences(dir / "cut.mcap", o, &damage);
      const auto expected = static_cast<std::size_t>(
          std::count_if(message_ends.begin(), message_ends.end(), [&](std::uint64_t end) { return end <= size; }));
      ASSERT_EQ(seq.size(), expected) << "cut at " << size << (chunks ? " (chunked)" : " (flat)");
      for (std::size_t i = 0; i < seq.size(); ++i) ASSERT_EQ(seq[i], i);
      ASSERT_TRUE(damage.has_value()) << "cut at " << size;
      EXPECT_EQ(damage->file(), (dir / "cut.mcap").string());
      ++cuts;
    }
    EXPECT_GT(cuts, 100);
  }
}
