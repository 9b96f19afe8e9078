// Structure checks of PNG and JPEG files before they are decoded (issue 16, items 7 and 9):
// OpenCV decodes a JPEG cut anywhere with only a libjpeg warning on stderr, and libpng
// allocates whatever a chunk length claims. These checks walk the file's own structure
// (PNG chunks with their CRCs and the complete zlib stream of the image data; JPEG
// segments up to the end-of-image marker) without allocating more than the file, and
// bound the image size, so decoding a file that passed cannot run out of memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace perspecta::sensors {

struct ImageLayout {
  enum class Format { png, jpeg };
  Format format = Format::png;
  int width = 0, height = 0;
  int channels = 0;   // samples per pixel as stored (PNG palette: 1)
  int bit_depth = 0;  // bits per sample
};

// Largest image accepted, in pixels (8192 x 8192: 192 MB as 8-bit BGR).
constexpr std::int64_t kMaxImagePixels = std::int64_t(8192) * 8192;

// Checks the bytes of a PNG or JPEG file (told apart by their signature) and returns the
// layout. Throws InvalidInput "<what>: <problem>" for anything else, a truncated or corrupt
// file, or an image larger than kMaxImagePixels.
ImageLayout check_image_layout(const std::uint8_t* data, std::size_t size, const std::string& what);

}  // namespace perspecta::sensors
