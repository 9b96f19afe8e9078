// Checked PNG/JPEG reading (issue 16, items 7 and 9) on the ICL-NUIM frames in
// ../shared/data/icl-nuim-rgbd and on broken copies the test makes from them.
#include <zlib.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "perspecta/errors.hpp"
#include "perspecta/sensors/image_files.hpp"
#include "perspecta/sensors/image_layout.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/file_bytes.hpp"
#include "perspecta/testing/peak_memory.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sensors;
using perspecta::testing::expect_invalid;

fs::path write(const std::string& name, const std::string& bytes) {
  static const fs::path dir = perspecta::testing::fresh_test_dir("image-files", "files");
  return perspecta::testing::write_bytes(dir / name, bytes);
}
ImageLayout layout_of(const std::string& bytes) {
  return check_image_layout(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "test");
}
std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}
// A PNG chunk with a correct CRC.
std::string chunk(const std::string& type, const std::string& data) {
  const std::string td = type + data;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size()));
  return be32(std::uint32_t(data.size())) + td + be32(std::uint32_t(crc));
}

}  // namespace

TEST(ImageLayout, TheRealFramesPass) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  for (int i = 0; i < 5; ++i) {
    char stem[16];
    std::snprintf(stem, sizeof(stem), "%05d", i);
    const ImageLayout j = layout_of(perspecta::testing::read_bytes(data / "color" / (std::string(stem) + ".jpg")));
    EXPECT_EQ(j.format, ImageLayout::Format::jpeg);
    EXPECT_EQ(j.width, 640);
    EXPECT_EQ(j.height, 480);
    EXPECT_EQ(j.channels, 3);
    const ImageLayout p = layout_of(perspecta::testing::read_bytes(data / "depth" / (std::string(stem) + ".png")));
    EXPECT_EQ(p.format, ImageLayout::Format::png);
    EXPECT_EQ(p.width, 640);
    EXPECT_EQ(p.channels, 1);
    EXPECT_EQ(p.bit_depth, 16);
    EXPECT_EQ(read_depth_png(data / "depth" / (std::string(stem) + ".png"), 1000.0).width, 640);
    EXPECT_EQ(read_color_image(data / "color" / (std::string(stem) + ".jpg")).height, 480);
  }
}

TEST(ImageLayout, JpegCutAnywhereFrom10To99PercentIsRefused) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  const std::string jpg = perspecta::testing::read_bytes(data / "color" / "00002.jpg");
  for (int percent = 10; percent <= 99; ++percent) {
    const std::size_t cut = jpg.size() * std::size_t(percent) / 100;
    expect_invalid([&] { layout_of(jpg.substr(0, cut)); }, {"test", "truncated JPEG"});
  }
  // Every byte count in the last 64 bytes, where a cut leaves most of the image.
  for (std::size_t cut = jpg.size() - 64; cut < jpg.size(); ++cut)
    expect_invalid([&] { layout_of(jpg.substr(0, cut)); }, {"truncated JPEG"});
  const fs::path f = write("cut.jpg", jpg.substr(0, jpg.size() / 2));
  expect_invalid([&] { read_color_image(f); }, {f.string(), "cannot decode", "truncated JPEG"});
}

TEST(ImageLayout, PngCutOrCorruptedIsRefused) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  const std::string png = perspecta::testing::read_bytes(data / "depth" / "00001.png");
  for (int percent = 1; percent <= 99; ++percent)
    expect_invalid([&] { layout_of(png.substr(0, png.size() * std::size_t(percent) / 100)); }, {"PNG"});
  for (std::size_t cut = png.size() - 16; cut < png.size(); ++cut)
    expect_invalid([&] { layout_of(png.substr(0, cut)); }, {"PNG"});
  std::string flipped = png;
  flipped[png.size() / 2] = char(flipped[png.size() / 2] ^ 0x10);
  expect_invalid([&] { layout_of(flipped); }, {"CRC mismatch"});
  const fs::path f = write("cut.png", png.substr(0, png.size() - 20));
  expect_invalid([&] { read_depth_png(f, 1000.0); }, {f.string(), "cannot decode", "truncated"});
}

TEST(ImageLayout, PngClaimingA2GBTextChunkIsRefusedBeforeAllocating) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  const std::string png = perspecta::testing::read_bytes(data / "depth" / "00000.png");
  // After the signature (8) and IHDR (25 bytes): a tEXt chunk whose length claims 2^31 - 1.
  const std::string text = be32(0x7fffffffu) + "tEXt" + "Comment\0hello" + be32(0);
  const std::string bad = png.substr(0, 33) + text + png.substr(33);
  const fs::path f = write("text_chunk.png", bad);
  expect_invalid([&] { read_depth_png(f, 1000.0); }, {f.string(), "tEXt", "claims 2147483647 bytes"});
  EXPECT_LE(perspecta::testing::peak_rss_bytes(), perspecta::testing::refusal_memory_budget(bad.size()));
  // A well-formed but unusual chunk is fine.
  const std::string ok = png.substr(0, 33) + chunk("tEXt", std::string("Comment\0hello", 13)) + png.substr(33);
  EXPECT_EQ(read_depth_png(write("text_ok.png", ok), 1000.0).width, 640);
}

TEST(ImageLayout, HugeDeclaredSizesAreRefusedBeforeDecoding) {
  // A PNG header for 100000 x 100000 pixels, and one whose image data is far too short.
  const std::string sig = "\x89PNG\r\n\x1a\n";
  const std::string big = sig + chunk("IHDR", be32(100000) + be32(100000) + std::string("\x10\x00\x00\x00\x00", 5));
  expect_invalid([&] { layout_of(big); }, {"larger than the"});
  const std::string idat = [] {
    std::string raw(3 * (1 + 2 * 4), '\0');  // 4x3 pixels of 16-bit grey, filter bytes 0
    uLongf n = compressBound(uLong(raw.size()));
    std::string z(n, '\0');
    compress(reinterpret_cast<Bytef*>(&z[0]), &n, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()));
    z.resize(n);
    return z;
  }();
  auto png_of = [&](std::uint32_t w, std::uint32_t h) {
    return sig + chunk("IHDR", be32(w) + be32(h) + std::string("\x10\x00\x00\x00\x00", 5)) + chunk("IDAT", idat) +
           chunk("IEND", "");
  };
  EXPECT_EQ(layout_of(png_of(4, 3)).width, 4);
  expect_invalid([&] { layout_of(png_of(4000, 3000)); }, {"inflates to 27 of the"});
  expect_invalid([&] { layout_of(png_of(2, 3)); }, {"inflates to more than"});
  expect_invalid([&] { layout_of("GIF89a........"); }, {"not a PNG or JPEG"});
}
