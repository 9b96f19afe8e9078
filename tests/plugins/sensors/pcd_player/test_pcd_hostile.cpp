// sensor.pcd_player on the hostile PCD files of issue 16 (items 8, 9 and 11), each made
// here from PCL's real clouds in ../shared/data/pcl-clouds.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/pcd_player.hpp"
#include "perspecta/sensors/pcd_reader.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/file_bytes.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/peak_memory.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sensors;
using perspecta::testing::expect_invalid;

fs::path write(const std::string& name, const std::string& bytes) {
  static const fs::path dir = perspecta::testing::fresh_test_dir("pcd-hostile", "files");
  return perspecta::testing::write_bytes(dir / name, bytes);
}
// `text` with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}
void expect_within_refusal_budget(std::size_t file_bytes) {
  EXPECT_LE(perspecta::testing::peak_rss_bytes(), perspecta::testing::refusal_memory_budget(file_bytes));
}

// sac_plane_test.pcd: ascii, 3283 points of x y z normal_x normal_y normal_z curvature.
#define PERSPECTA_PLANE(text)                                   \
  PERSPECTA_REQUIRE_DATA(pcl_dir, "pcl-clouds");                \
  const std::string text = perspecta::testing::read_bytes(pcl_dir / "sac_plane_test.pcd"); \
  ASSERT_NE(text.find("DATA ascii\n"), std::string::npos)

std::size_t data_start(const std::string& text) { return text.find("DATA ascii\n") + 11; }

}  // namespace

TEST(PcdHostile, TheRealAsciiCloudPasses) {
  PERSPECTA_PLANE(text);
  const fs::path f = write("plane.pcd", text);
  EXPECT_NO_THROW(check_pcd_ascii_data(f, read_pcd_header(f)));
  EXPECT_EQ(load_pcd_cloud(f).size(), 3283u);
}

TEST(PcdHostile, NonNumericTokenIsRefusedNamingTheLine) {
  PERSPECTA_PLANE(text);
  // The 3rd value of the 5th data line becomes "abc"; and a value with trailing garbage.
  std::string t = text;
  std::size_t line = data_start(t);
  for (int i = 0; i < 4; ++i) line = t.find('\n', line) + 1;
  const std::size_t third = t.find(' ', t.find(' ', line) + 1) + 1;
  const std::string bad = t.substr(0, third) + "abc" + t.substr(t.find(' ', third));
  const fs::path f = write("abc.pcd", bad);
  const int header_lines = read_pcd_header(f).header_lines;
  expect_invalid([&] { load_pcd_cloud(f); },
                 {f.string() + ":" + std::to_string(header_lines + 5), "value 3 'abc'", "field 'z'"});
  const std::string suffix = t.substr(0, third) + "1.5x" + t.substr(t.find(' ', third));
  const fs::path g = write("suffix.pcd", suffix);
  expect_invalid([&] { load_pcd_cloud(g); }, {g.string(), "'1.5x'"});
  // Invalid UTF-8 in the data: quoted as \xNN, the message stays UTF-8.
  const fs::path u = write("utf8.pcd", t.substr(0, third) + "\xff\xfe" + t.substr(t.find(' ', third)));
  try {
    load_pcd_cloud(u);
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_FALSE(invalid_utf8_at(e.what())) << e.what();
    EXPECT_NE(std::string(e.what()).find("\\xFF\\xFE"), std::string::npos) << e.what();
  }
}

TEST(PcdHostile, ShortLineAndCountMismatchAreRefused) {
  PERSPECTA_PLANE(text);
  // The last value of the first data line removed.
  std::string t = text;
  const std::size_t first = data_start(t);
  const std::size_t eol = t.find('\n', first);
  const std::size_t last_space = t.rfind(' ', eol - 1);
  const fs::path f = write("short.pcd", t.substr(0, last_space) + t.substr(eol));
  expect_invalid([&] { load_pcd_cloud(f); }, {f.string(), "6 values, the header declares 7"});
  // COUNT 2 for curvature: 8 values per point declared, 7 on every line.
  const fs::path g = write("count.pcd", replaced(text, "COUNT 1 1 1 1 1 1 1", "COUNT 1 1 1 1 1 1 2"));
  expect_invalid([&] { load_pcd_cloud(g); }, {g.string(), "7 values, the header declares 8"});
  // One point too many, and the last 100 lines missing.
  const fs::path h = write("extra.pcd", text + "0 0 1 0 0 1 0\n");
  expect_invalid([&] { load_pcd_cloud(h); }, {h.string(), "more data lines"});
  std::size_t cut = text.size() - 1;
  for (int i = 0; i < 100; ++i) cut = text.rfind('\n', cut - 1);
  const fs::path k = write("cut.pcd", text.substr(0, cut + 1));
  expect_invalid([&] { load_pcd_cloud(k); }, {k.string(), "holds 3183 points, the header declares 3283"});
}

TEST(PcdHostile, AsciiDeclaring10To8PointsIsRefusedBeforeAllocating) {
  PERSPECTA_PLANE(text);
  std::string t = replaced(text, "WIDTH 3283", "WIDTH 100000000");
  t = replaced(t, "POINTS 3283", "POINTS 100000000");
  const fs::path f = write("huge_ascii.pcd", t);
  expect_invalid([&] { load_pcd_cloud(f); }, {f.string(), "truncated", "100000000 points"});
  expect_within_refusal_budget(t.size());
}

TEST(PcdHostile, CompressedFileDeclaring250MPointsIsRefusedBeforeAllocating) {
  PERSPECTA_REQUIRE_DATA(pcl_dir, "pcl-clouds");
  // five_people.pcd cut to 50 KB, its header and size fields rewritten to 250 M points of
  // 16 bytes (4,000,000,000 bytes, which the 32-bit uncompressed-size field can hold).
  const fs::path real = pcl_dir / "five_people.pcd";
  const PcdHeader h = read_pcd_header(real);
  std::string t = perspecta::testing::read_bytes(real).substr(0, 50 * 1024);
  std::string header = t.substr(0, h.data_offset);
  header = replaced(header, "WIDTH 640", "WIDTH 15625000");
  header = replaced(header, "HEIGHT 480", "HEIGHT 16");
  header = replaced(header, "POINTS 307200", "POINTS 250000000");
  std::string body = t.substr(h.data_offset);
  const std::uint32_t sizes[2] = {std::uint32_t(body.size() - 8), 4000000000u};
  std::memcpy(&body[0], sizes, sizeof(sizes));
  const fs::path f = write("huge_compressed.pcd", header + body);
  expect_invalid([&] { load_pcd_cloud(f); }, {f.string(), "cannot hold", "LZF"});
  expect_within_refusal_budget(header.size() + body.size());
}

TEST(PcdHostile, OneColumnOrganizedCloudNamesTheFileWhenFittingIntrinsics) {
  PERSPECTA_PLANE(text);
  std::string t = replaced(text, "WIDTH 3283", "WIDTH 1");
  t = replaced(t, "HEIGHT 1", "HEIGHT 3283");
  const fs::path f = write("column.pcd", t);
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", f.string()).open();
  expect_invalid([&] { h.tick(); }, {f.string(), "not organized", "width 1"});
}

TEST(PcdHostile, CorruptLzfStreamIsRefusedBeforePclAllocates) {
  PERSPECTA_REQUIRE_DATA(pcl_dir, "pcl-clouds");
  const fs::path real = pcl_dir / "five_people.pcd";
  const PcdHeader h = read_pcd_header(real);
  const std::string bytes = perspecta::testing::read_bytes(real);
  // The first control byte made a back reference: it points before the start of the output.
  std::string back = bytes;
  back[h.data_offset + 8] = char(0xe0);
  const fs::path f = write("lzf_back.pcd", back);
  expect_invalid([&] { read_pcd_header(f); }, {f.string(), "points before the start"});
  // The compressed size field one byte short: the stream decodes to fewer bytes than declared
  // or cuts a run.
  std::string shorter = bytes;
  std::uint32_t compressed = 0;
  std::memcpy(&compressed, &shorter[h.data_offset], 4);
  compressed -= 1;
  std::memcpy(&shorter[h.data_offset], &compressed, 4);
  const fs::path g = write("lzf_short.pcd", shorter);
  expect_invalid([&] { load_pcd_cloud(g); }, {g.string(), "corrupt binary_compressed data"});
}

// The pcd fuzz target's finding (session 7): PCL reads header lines on past DATA, so binary data
// whose first bytes read like one ("COLUMNS...\n") redefined the fields and crashed inside
// pcl::PCDReader::read. Refused before PCL sees it; binary data that does not look like a header
// line still loads.
TEST(PcdHostile, DataThatReadsLikeAHeaderLineIsRefused) {
  const std::string header =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 8\nTYPE F F F\n"
      "COUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n";
  const std::string point("COLUMNS\xb8\xb8inary\n9", 16);
  const fs::path f = write("data_like_header.pcd", header + point);
  expect_invalid([&] { load_pcd_cloud(f); }, {f.string(), "begins like a header line", "COLUMNS"});
  for (const std::string& first : {std::string("SIZE 4\n"), std::string("\n\n# x\nPOINTS")}) {
    std::string p = first + std::string(16, 'a');
    const fs::path g = write("data_like_header_2.pcd", header + p.substr(0, 16));
    expect_invalid([&] { load_pcd_cloud(g); }, {g.string(), "begins like a header line"});
  }
  std::string fine(16, '\0');
  const float x = 1.f, y = 2.f;
  const double z = 3.0;
  std::memcpy(&fine[0], &x, 4);
  std::memcpy(&fine[4], &y, 4);
  std::memcpy(&fine[8], &z, 8);
  const fs::path h = write("binary_fine.pcd", header + fine);
  EXPECT_EQ(load_pcd_cloud(h).points.size(), 1u);
  // The fuzz target's second finding: a line of only whitespace ends PCL's header (a crash
  // inside PCL when it then reads a cloud without fields); an empty line it skips, as here.
  const fs::path w = write("whitespace_line.pcd", "\r\r\n" + header + fine);
  expect_invalid([&] { load_pcd_cloud(w); }, {w.string(), "a header line of only whitespace"});
  const fs::path e = write("empty_line.pcd", "\n" + header + fine);
  EXPECT_EQ(load_pcd_cloud(e).points.size(), 1u);
}
