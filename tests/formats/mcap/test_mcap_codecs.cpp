// The writer's codecs against the libraries they stand in for: the folded CRC-32 against zlib's,
// the kept compression contexts against one-shot zstd / lz4 frames (the bytes of a file must not
// depend on how the writer got them), and messages written in place by a fill function.
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

#include <gtest/gtest.h>

#include "perspecta/mcap/compression.hpp"
#include "perspecta/mcap/crc32.hpp"
#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/writer.hpp"
#include "perspecta/testing/temp_dir.hpp"

using namespace perspecta::mcap;

namespace {

Bytes random_bytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

// Compressible bytes: a repeated ramp with some noise, like image rows.
Bytes ramp_bytes(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Bytes b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(i % 251 + (rng() % 8 == 0 ? rng() % 3 : 0));
  return b;
}

}  // namespace

TEST(McapCrc32, EqualsZlibForEveryLengthOffsetAndRunningState) {
  const Bytes data = random_bytes(5000, 1);
  for (std::size_t offset : {0u, 1u, 3u, 7u, 15u}) {
    for (std::size_t n = 0; n + offset <= data.size(); n += (n < 300 ? 1 : 97)) {
      const std::uint32_t zlib = static_cast<std::uint32_t>(::crc32_z(0, data.data() + offset, n));
      ASSERT_EQ(crc32(data.data() + offset, n), zlib) << "offset " << offset << ", " << n << " bytes";
    }
  }
  // Fed in pieces of every size, the running state gives the CRC of the whole.
  for (std::size_t piece : {1u, 13u, 64u, 100u, 1024u}) {
    std::uint32_t state = kCrc32Init;
    for (std::size_t at = 0; at < data.size(); at += piece) {
      state = crc32_update(state, data.data() + at, std::min(piece, data.size() - at));
    }
    EXPECT_EQ(crc32_final(state), static_cast<std::uint32_t>(::crc32_z(0, data.data(), data.size()))) << piece;
  }
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);  // the CRC-32 check value
}

TEST(McapCompressor, AKeptContextGivesTheBytesOfOneShotFrames) {
  const std::vector<Bytes> inputs = {ramp_bytes(3 << 20, 2), random_bytes(200000, 3), ramp_bytes(1 << 20, 4),
                                     Bytes{1, 2, 3}, Bytes{}, ramp_bytes(5 << 20, 5)};
  Compressor zstd("zstd"), lz4("lz4");
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE("input " + std::to_string(k));
    const Bytes& in = inputs[k];
    Bytes expected(ZSTD_compressBound(in.size()));
    expected.resize(ZSTD_compress(expected.data(), expected.size(), in.data(), in.size(), 1));
    const auto z = zstd.compress(in.data(), in.size());
    EXPECT_EQ(Bytes(z.data, z.data + z.size), expected) << "zstd";
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = in.size();
    Bytes expected_lz4(LZ4F_compressFrameBound(in.size(), &prefs));
    expected_lz4.resize(LZ4F_compressFrame(expected_lz4.data(), expected_lz4.size(), in.data(), in.size(), &prefs));
    const auto l = lz4.compress(in.data(), in.size());
    EXPECT_EQ(Bytes(l.data, l.data + l.size), expected_lz4) << "lz4";
    EXPECT_EQ(decompress("zstd", z.data, z.size, in.size()), in);
    EXPECT_EQ(decompress("lz4", l.data, l.size, in.size()), in);
  }
  EXPECT_THROW(Compressor("brotli"), std::invalid_argument);
}

TEST(McapWriter, AMessageFilledInPlaceIsTheSameFileAsACopiedOne) {
  const auto dir = perspecta::testing::fresh_test_dir("mcap", "fill");
  const Bytes payload = ramp_bytes(3 << 20, 6);
  for (const std::string compression : {"", "lz4", "zstd"}) {
    SCOPED_TRACE("compression '" + compression + "'");
    WriterOptions o;
    o.compression = compression;
    o.chunk_size = 1 << 20;
    const std::string copied = (dir / ("copied-" + compression + ".mcap")).string();
    const std::string filled = (dir / ("filled-" + compression + ".mcap")).string();
    for (const bool fill : {false, true}) {
      Writer w(fill ? filled : copied, {"", "perspecta"}, o);
      w.add_channel({1, 0, "/a", "json", {}});
      for (std::uint32_t i = 0; i < 4; ++i) {
        const std::size_t n = payload.size() / (i + 1);
        if (fill) {
          w.add_message(1, i, i, i, n, [&](std::uint8_t* out) { std::memcpy(out, payload.data(), n); });
        } else {
          w.add_message(1, i, i, i, payload.data(), n);
        }
      }
      w.close();
    }
    // A fill that throws leaves no trace: the file with one refused message between the others is the same.
    {
      Writer w(filled + ".refused", {"", "perspecta"}, o);
      w.add_channel({1, 0, "/a", "json", {}});
      for (std::uint32_t i = 0; i < 4; ++i) {
        const std::size_t n = payload.size() / (i + 1);
        EXPECT_THROW(w.add_message(1, 99, 99, 99, 1000, [](std::uint8_t* out) {
          out[0] = 1;
          throw std::runtime_error("encoder failed");
        }),
                     std::runtime_error);
        w.add_message(1, i, i, i, payload.data(), n);
      }
      w.close();
    }
    std::ifstream refused(filled + ".refused", std::ios::binary);
    const std::string bytes_refused((std::istreambuf_iterator<char>(refused)), {});
    std::ifstream a(copied, std::ios::binary), b(filled, std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)), {}), bytes_b((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(bytes_a, bytes_b);
    EXPECT_EQ(bytes_refused, bytes_a);
    StreamReader reader(filled);
    std::size_t messages = 0;
    while (auto r = reader.next()) {
      if (const auto* m = std::get_if<Message>(&r->record)) {
        EXPECT_EQ(m->data, Bytes(payload.begin(), payload.begin() + payload.size() / (messages + 1)));
        ++messages;
      }
    }
    EXPECT_EQ(messages, 4u);
  }
}
