#include "perspecta/sensors/image_layout.hpp"

#include <algorithm>
#include <cstring>

#include <zlib.h>

#include "perspecta/errors.hpp"

namespace perspecta::sensors {

namespace {

std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}
std::uint16_t be16(const std::uint8_t* p) { return std::uint16_t(p[0] << 8 | p[1]); }

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw InvalidInput(what + ": " + problem);
}

void check_size(const std::string& what, const char* format, std::int64_t w, std::int64_t h) {
  if (w <= 0 || h <= 0) fail(what, std::string("corrupt ") + format + ": image size " + std::to_string(w) + "x" +
                                       std::to_string(h));
  if (w * h > kMaxImagePixels)
    fail(what, std::string(format) + " image of " + std::to_string(w) + "x" + std::to_string(h) +
                   " pixels is larger than the " + std::to_string(kMaxImagePixels) + " pixels accepted");
}

// Bytes of the filtered image data of one PNG pass: a filter byte, then the packed row.
std::uint64_t png_pass_bytes(std::uint64_t w, std::uint64_t h, std::uint64_t bits_per_pixel) {
  if (w == 0 || h == 0) return 0;
  return h * (1 + (w * bits_per_pixel + 7) / 8);
}

// PNG (ISO/IEC 15948): signature, IHDR first, chunks whose lengths fit the file and whose
// CRCs match, IDAT data that inflates to exactly the image's filtered bytes, IEND last.
ImageLayout check_png(const std::uint8_t* d, std::size_t n, const std::string& what) {
  ImageLayout L;
  L.format = ImageLayout::Format::png;
  std::size_t pos = 8;
  bool seen_ihdr = false, seen_iend = false, idat_done = false, in_idat = false;
  std::uint64_t expected = 0, inflated = 0;
  z_stream z{};
  bool z_open = false, z_end = false;
  struct Close {
    z_stream* z;
    bool* open;
    ~Close() {
      if (*open) inflateEnd(z);
    }
  } close{&z, &z_open};
  std::uint8_t sink[16384];
  while (!seen_iend) {
    if (pos + 12 > n)
      fail(what, "cannot decode: truncated PNG: the data stops at byte " + std::to_string(n) +
                     " before the IEND chunk");
    const std::uint32_t len = be32(d + pos);
    const std::uint8_t* type = d + pos + 4;
    const std::string name(reinterpret_cast<const char*>(type), 4);
    const bool letters = std::all_of(type, type + 4, [](std::uint8_t c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    });
    if (!letters) fail(what, "cannot decode: corrupt PNG: no chunk type at byte " + std::to_string(pos + 4));
    if (len > 0x7fffffffu || len > n - pos - 12)
      fail(what, "cannot decode: truncated or corrupt PNG: chunk " + name + " at byte " + std::to_string(pos) +
                     " claims " + std::to_string(len) + " bytes, " + std::to_string(n - pos - 12) + " remain");
    const std::uint8_t* data = d + pos + 8;
    const uLong crc = crc32(crc32(0L, Z_NULL, 0), type, uInt(4 + len));
    if (crc != be32(data + len))
      fail(what, "cannot decode: corrupt PNG: CRC mismatch in chunk " + name + " at byte " + std::to_string(pos));
    if (!seen_ihdr) {
      if (name != "IHDR" || len != 13)
        fail(what, "cannot decode: corrupt PNG: the first chunk is not a 13-byte IHDR");
      seen_ihdr = true;
      const std::uint32_t w = be32(data), h = be32(data + 4);
      const int depth = data[8], colour = data[9];
      if (w > 0x7fffffffu || h > 0x7fffffffu) fail(what, "cannot decode: corrupt PNG: image size out of range");
      check_size(what, "PNG", std::int64_t(w), std::int64_t(h));
      static const int channels_of[7] = {1, 0, 3, 1, 2, 0, 4};
      const bool depth_ok = (colour == 0 && (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)) ||
                            (colour == 3 && (depth == 1 || depth == 2 || depth == 4 || depth == 8)) ||
                            ((colour == 2 || colour == 4 || colour == 6) && (depth == 8 || depth == 16));
      if (!depth_ok || data[10] != 0 || data[11] != 0 || data[12] > 1)
        fail(what, "cannot decode: corrupt PNG header (bit depth " + std::to_string(depth) + ", colour type " +
                       std::to_string(colour) + ")");
      L.width = int(w);
      L.height = int(h);
      L.channels = channels_of[colour];
      L.bit_depth = depth;
      const std::uint64_t bpp = std::uint64_t(L.channels) * std::uint64_t(depth);
      if (data[12] == 0) {
        expected = png_pass_bytes(w, h, bpp);
      } else {  // Adam7: seven passes of sub-images
        static const int x0[7] = {0, 4, 0, 2, 0, 1, 0}, y0[7] = {0, 0, 4, 0, 2, 0, 1};
        static const int dx[7] = {8, 8, 4, 4, 2, 2, 1}, dy[7] = {8, 8, 8, 4, 4, 2, 2};
        for (int p = 0; p < 7; ++p)
          expected += png_pass_bytes((w + dx[p] - 1 - x0[p]) / dx[p], (h + dy[p] - 1 - y0[p]) / dy[p], bpp);
      }
    } else if (name == "IDAT") {
      if (idat_done) fail(what, "cannot decode: corrupt PNG: IDAT chunks are not consecutive");
      if (!z_open) {
        if (inflateInit(&z) != Z_OK) fail(what, "zlib cannot be initialised");
        z_open = true;
      }
      in_idat = true;
      if (z_end && len > 0) fail(what, "cannot decode: corrupt PNG: image data after the end of its zlib stream");
      z.next_in = const_cast<Bytef*>(data);
      z.avail_in = len;
      while (z.avail_in > 0 && !z_end) {
        z.next_out = sink;
        z.avail_out = sizeof(sink);
        const int rc = inflate(&z, Z_NO_FLUSH);
        inflated += sizeof(sink) - z.avail_out;
        if (rc == Z_STREAM_END) {
          z_end = true;
          if (z.avail_in > 0)
            fail(what, "cannot decode: corrupt PNG: image data after the end of its zlib stream");
        } else if (rc != Z_OK) {
          fail(what, "cannot decode: corrupt PNG image data (zlib: " + std::string(z.msg ? z.msg : "error") + ")");
        }
        if (inflated > expected)
          fail(what, "cannot decode: corrupt PNG: the image data inflates to more than the " +
                         std::to_string(expected) + " bytes a " + std::to_string(L.width) + "x" +
                         std::to_string(L.height) + " image holds");
      }
    } else {
      if (in_idat) idat_done = true;
      if (name == "IEND") seen_iend = true;
      if (name == "IHDR") fail(what, "cannot decode: corrupt PNG: a second IHDR chunk");
    }
    pos += 12 + len;
  }
  if (!z_open) fail(what, "cannot decode: corrupt PNG: no IDAT (image data) chunk");
  if (!z_end || inflated != expected)
    fail(what, "cannot decode: truncated or corrupt PNG: the image data inflates to " + std::to_string(inflated) +
                   " of the " + std::to_string(expected) + " bytes a " + std::to_string(L.width) + "x" +
                   std::to_string(L.height) + " image needs");
  if (pos != n)
    fail(what, "cannot decode: corrupt PNG: " + std::to_string(n - pos) + " bytes after the IEND chunk");
  return L;
}

// JPEG (ITU T.81, JFIF/EXIF): SOI, marker segments whose lengths fit the file, a frame
// header (SOF) before the first scan, entropy-coded data after each SOS, and EOI. A cut
// file has no EOI: libjpeg would decode it, grey below the cut, with only a warning.
ImageLayout check_jpeg(const std::uint8_t* d, std::size_t n, const std::string& what) {
  ImageLayout L;
  L.format = ImageLayout::Format::jpeg;
  L.bit_depth = 8;
  std::size_t pos = 2;
  bool seen_sof = false, seen_sos = false;
  auto truncated = [&](const std::string& where) {
    fail(what, "cannot decode: truncated JPEG: the data stops at byte " + std::to_string(n) + " " + where +
                   " (no end-of-image marker)");
  };
  while (true) {
    if (pos >= n) truncated("before the next marker");
    if (d[pos] != 0xff)
      fail(what, "cannot decode: corrupt JPEG: no marker at byte " + std::to_string(pos));
    while (pos < n && d[pos] == 0xff) ++pos;  // fill bytes
    if (pos >= n) truncated("inside a marker");
    const std::uint8_t m = d[pos++];
    if (m == 0xd9) {  // EOI
      if (!seen_sos) fail(what, "cannot decode: corrupt JPEG: end-of-image before any scan");
      return L;
    }
    if ((m >= 0xd0 && m <= 0xd7) || m == 0x01) continue;  // restart markers, TEM: no length
    if (m == 0xd8 || m == 0x00) fail(what, "cannot decode: corrupt JPEG: unexpected marker at byte " + std::to_string(pos - 1));
    if (pos + 2 > n) truncated("inside a segment length");
    const std::size_t len = be16(d + pos);
    if (len < 2 || pos + len > n) {
      if (len >= 2) truncated("inside a segment of " + std::to_string(len) + " bytes at byte " + std::to_string(pos - 2));
      fail(what, "cannot decode: corrupt JPEG: segment length " + std::to_string(len) + " at byte " + std::to_string(pos));
    }
    const std::uint8_t* seg = d + pos + 2;
    const bool sof = m >= 0xc0 && m <= 0xcf && m != 0xc4 && m != 0xc8 && m != 0xcc;
    if (sof) {
      if (len < 8) fail(what, "cannot decode: corrupt JPEG: frame header of " + std::to_string(len) + " bytes");
      if (seen_sof) fail(what, "cannot decode: corrupt JPEG: a second frame header");
      seen_sof = true;
      if (seg[0] != 8) fail(what, "cannot decode: a " + std::to_string(seg[0]) + "-bit JPEG (8-bit expected)");
      const int h = be16(seg + 1), w = be16(seg + 3);
      L.channels = seg[5];
      if (L.channels != 1 && L.channels != 3 && L.channels != 4)
        fail(what, "cannot decode: corrupt JPEG: " + std::to_string(L.channels) + " components");
      if (len < 8 + 3 * std::size_t(L.channels)) fail(what, "cannot decode: corrupt JPEG: short frame header");
      check_size(what, "JPEG", w, h);
      L.width = w;
      L.height = h;
    }
    pos += len;
    if (m == 0xda) {  // SOS: entropy-coded data follows, up to the next marker that is not RSTn or stuffing
      if (!seen_sof) fail(what, "cannot decode: corrupt JPEG: a scan before the frame header");
      seen_sos = true;
      while (true) {
        if (pos + 1 >= n) truncated("inside the entropy-coded data");
        if (d[pos] == 0xff && d[pos + 1] != 0x00 && !(d[pos + 1] >= 0xd0 && d[pos + 1] <= 0xd7) && d[pos + 1] != 0xff)
          break;
        ++pos;
      }
    }
  }
}

}  // namespace

ImageLayout check_image_layout(const std::uint8_t* data, std::size_t size, const std::string& what) {
  static const std::uint8_t png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(data, png_signature, 8) == 0) return check_png(data, size, what);
  if (size >= 3 && data[0] == 0xff && data[1] == 0xd8 && data[2] == 0xff) return check_jpeg(data, size, what);
  fail(what, "cannot decode: not a PNG or JPEG file (no PNG signature or JPEG start-of-image marker)");
}

}  // namespace perspecta::sensors
