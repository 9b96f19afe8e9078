// The bounded MAT-file reader on corrupt copies of the real LASA files (issue 16, items 1,
// 9 and 11): every reproducer is made here from ../shared/data/lasa-handwriting/GShape.mat.
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/lasa.hpp"
#include "perspecta/learning/mat5.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/file_bytes.hpp"
#include "perspecta/testing/peak_memory.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace fs = std::filesystem;
using perspecta::learning::MatArray;
using perspecta::learning::parse_mat5;
using perspecta::learning::read_lasa;
using perspecta::testing::expect_invalid;

namespace {

fs::path write(const std::string& name, const std::string& bytes) {
  static const fs::path dir = perspecta::testing::fresh_test_dir("mat5", "files");
  return perspecta::testing::write_bytes(dir / name, bytes);
}
std::uint32_t u32(const std::string& s, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
void put32(std::string& s, std::size_t at, std::uint32_t v) { std::memcpy(&s[at], &v, 4); }

std::string inflate_all(const std::string& z) {
  z_stream zs{};
  inflateInit(&zs);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(z.data()));
  zs.avail_in = uInt(z.size());
  std::string out;
  char buf[65536];
  int rc = Z_OK;
  while (rc == Z_OK) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof(buf) - zs.avail_out);
  }
  inflateEnd(&zs);
  EXPECT_EQ(rc, Z_STREAM_END);
  return out;
}
std::string deflate_all(const std::string& raw) {
  uLongf n = compressBound(uLong(raw.size()));
  std::string out(n, '\0');
  compress(reinterpret_cast<Bytef*>(&out[0]), &n, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()));
  out.resize(n);
  return out;
}

// The file with every top-level compressed element (type 15) replaced by what it holds:
// the same variables, written uncompressed as MATLAB's `save -v6` would.
std::string uncompressed(const std::string& mat) {
  std::string out = mat.substr(0, 128);
  for (std::size_t pos = 128; pos + 8 <= mat.size();) {
    const std::uint32_t type = u32(mat, pos), n = u32(mat, pos + 4);
    if (type == 15) {
      std::string m = inflate_all(mat.substr(pos + 8, n));
      m.resize((m.size() + 7) & ~std::size_t(7), '\0');
      out += m;
      pos += 8 + n;
    } else {
      out += mat.substr(pos, 8 + ((n + 7) & ~7u));
      pos += 8 + ((n + 7) & ~7u);
    }
  }
  return out;
}

// Offset of the dimensions (two int32) of the first 1x1 struct in an uncompressed file:
// array flags [miUINT32, 8, mxSTRUCT_CLASS, 0] then the tag [miINT32, 8].
std::size_t first_struct_dims(const std::string& raw) {
  const std::uint32_t pattern[6] = {6, 8, 2, 0, 5, 8};
  std::string p(reinterpret_cast<const char*>(pattern), sizeof(pattern));
  const std::size_t at = raw.find(p);
  EXPECT_NE(at, std::string::npos);
  return at + sizeof(pattern);
}

struct Gshape {
  fs::path file;
  std::string bytes, raw;  // as released, and uncompressed
};

}  // namespace

#define PERSPECTA_GSHAPE(g)                                  \
  PERSPECTA_REQUIRE_DATA(lasa_dir, "lasa-handwriting");      \
  Gshape g;                                                  \
  g.file = lasa_dir / "GShape.mat";                          \
  g.bytes = perspecta::testing::read_bytes(g.file);                                   \
  ASSERT_EQ(g.bytes.size(), 357293u) << "GShape.mat changed"; \
  g.raw = uncompressed(g.bytes)

TEST(Mat5, UncompressedCopyReadsTheSameDemonstrations) {
  PERSPECTA_GSHAPE(g);
  ASSERT_GT(g.raw.size(), g.bytes.size());
  const auto a = read_lasa(g.file);
  const auto b = read_lasa(write("GShape_v6.mat", g.raw));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].samples, b[i].samples);
    EXPECT_EQ(a[i].t, b[i].t);
  }
}

TEST(Mat5, CutAt282192BytesIsRefusedNamingTheFile) {
  PERSPECTA_GSHAPE(g);
  // The crash of issue 16: the uncompressed rewrite cut at 282,192 bytes, and the release cut there.
  for (const auto& [name, bytes] : {std::pair{"cut_v6.mat", g.raw}, std::pair{"cut.mat", g.bytes}}) {
    const fs::path f = write(name, bytes.substr(0, 282192));
    expect_invalid([&] { read_lasa(f); }, {f.string(), "truncated"});
  }
}

TEST(Mat5, EveryCutOfTheUncompressedAndCompressedFileIsRefused) {
  PERSPECTA_GSHAPE(g);
  // Cuts everywhere, also inside fields LASA does not use (vel, acc: issue 16 item 11).
  int refused = 0, cuts = 0;
  for (const std::string* s : {&g.raw, &g.bytes})
    for (std::size_t cut = 0; cut < s->size(); cut += 1237) {
      ++cuts;
      try {
        parse_mat5(reinterpret_cast<const std::uint8_t*>(s->data()), cut, "cut.mat");
      } catch (const perspecta::InvalidInput& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).rfind("cut.mat: ", 0), 0u) << e.what();
      }
    }
  EXPECT_EQ(refused, cuts);
}

TEST(Mat5, StructDimensionMinusOneOrHugeIsRefused) {
  PERSPECTA_GSHAPE(g);
  const std::size_t dims = first_struct_dims(g.raw);
  ASSERT_EQ(u32(g.raw, dims), 1u);
  for (std::uint32_t bad : {0xffffffffu, 2147483647u}) {
    for (std::size_t which : {dims, dims + 4}) {
      std::string m = g.raw;
      put32(m, which, bad);
      const fs::path f = write("dims_" + std::to_string(bad) + ".mat", m);
      expect_invalid([&] { read_lasa(f); }, {f.string(), "byte "});
      EXPECT_LE(perspecta::testing::peak_rss_bytes(), perspecta::testing::refusal_memory_budget(m.size()));
    }
  }
}

TEST(Mat5, TagClaiming2To31BytesIsRefusedBeforeAllocating) {
  PERSPECTA_GSHAPE(g);
  // A top-level tag claiming 2^31 bytes.
  std::string top = g.bytes;
  put32(top, 128 + 4, 0x80000000u);
  const fs::path f1 = write("tag_top.mat", top);
  expect_invalid([&] { read_lasa(f1); }, {f1.string(), "declares 2147483648 bytes"});
  // A compressed element whose inner matrix tag claims 2^31 bytes (recompressed).
  const std::size_t first = 128;
  const std::uint32_t n = u32(g.bytes, first + 4);
  std::string inner = inflate_all(g.bytes.substr(first + 8, n));
  put32(inner, 4, 0x80000000u);
  const std::string z = deflate_all(inner);
  std::string inner_big = g.bytes.substr(0, 128);
  inner_big += std::string("\x0f\0\0\0", 4);
  inner_big.append(4, '\0');
  put32(inner_big, 128 + 4, std::uint32_t(z.size()));
  inner_big += z + g.bytes.substr(first + 8 + n);
  const fs::path f2 = write("tag_inner.mat", inner_big);
  expect_invalid([&] { read_lasa(f2); }, {f2.string(), "compressed element"});
  // And in the uncompressed file: the demos matrix claiming 2^31 bytes.
  std::string raw = g.raw;
  put32(raw, 128 + 4, 0x80000000u);
  const fs::path f3 = write("tag_raw.mat", raw);
  expect_invalid([&] { read_lasa(f3); }, {f3.string(), "declares"});
  EXPECT_LE(perspecta::testing::peak_rss_bytes(), perspecta::testing::refusal_memory_budget(g.raw.size()));
}

TEST(Mat5, ReadsNumericStructAndCellArrays) {
  PERSPECTA_GSHAPE(g);
  const auto vars = perspecta::learning::read_mat5(g.file);
  const MatArray* demos = nullptr;
  for (const auto& v : vars)
    if (v.name == "demos") demos = &v;
  ASSERT_NE(demos, nullptr);
  ASSERT_EQ(demos->kind, MatArray::Kind::cell);
  EXPECT_EQ(demos->dims, (std::vector<std::int64_t>{1, 7}));
  const MatArray& s = demos->cells[0];
  ASSERT_EQ(s.kind, MatArray::Kind::structure);
  for (const char* f : {"pos", "t", "vel", "acc", "dt"}) EXPECT_NE(s.field(f), nullptr) << f;
  EXPECT_EQ(s.field("pos")->dims, (std::vector<std::int64_t>{2, 1000}));
  EXPECT_EQ(s.field("pos")->real.size(), 2000u);
  EXPECT_EQ(s.field("nope"), nullptr);
}

namespace {

std::string element(std::uint32_t type, const std::string& data) {
  std::string out(8, '\0');
  put32(out, 0, type);
  put32(out, 4, std::uint32_t(data.size()));
  out += data;
  out.resize((out.size() + 7) & ~std::size_t(7), '\0');
  return out;
}
std::string u32s(std::initializer_list<std::uint32_t> v) {
  std::string s;
  for (std::uint32_t x : v) s.append(reinterpret_cast<const char*>(&x), 4);
  return s;
}
// A matrix element (type 14): flags of `cls`, dimensions, name "x", then `content`.
std::string matrix(std::uint32_t cls, std::initializer_list<std::uint32_t> dims, const std::string& content) {
  return element(14, element(6, u32s({cls, 0})) + element(5, u32s(dims)) + element(1, "x") + content);
}
std::string mat_file_of(const std::string& elements) {
  std::string header = "MATLAB 5.0 MAT-file, written by test_mat5";
  header.resize(124, ' ');
  return header + std::string("\x00\x01IM", 4) + elements;
}

}  // namespace

TEST(Mat5, TwentyMillionNumbersInASmallFileAreRefusedWithinTheMemoryRule) {
  // 20 M int8 zeros as a double array: 20 MB inflated from about 20 KB, 160 MB as doubles.
  const std::string raw = matrix(6, {20000000, 1}, element(1, std::string(20000000, '\0')));
  const std::string z = deflate_all(raw);
  const std::string file = mat_file_of(element(15, z).substr(0, 8 + z.size()));
  const fs::path f = write("twenty_million.mat", file);
  expect_invalid([&] { read_lasa(f); }, {f.string(), "more than 8388608 numbers"});
  // The test itself holds the 20 MB it compressed.
  EXPECT_LE(perspecta::testing::peak_rss_bytes(),
            perspecta::testing::refusal_memory_budget(file.size()) + raw.size());
}

TEST(Mat5, AMillionEmptyCellsAreRefusedBeforeTheirArraysAreMade) {
  // Each cell an empty matrix: tag [14, 0].
  std::string content;
  content.reserve(8000000);
  for (int i = 0; i < 1000000; ++i) content += std::string("\x0e\0\0\0\0\0\0\0", 8);
  const fs::path f = write("million_cells.mat", mat_file_of(matrix(1, {1000000, 1}, content)));
  expect_invalid([&] { read_lasa(f); }, {f.string(), "1000000 cells, more than the 100000 arrays"});
}
