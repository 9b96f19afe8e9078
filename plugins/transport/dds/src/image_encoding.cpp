#include "perspecta/dds/image_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "perspecta/dds/received_text.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::dds {

namespace {

void set_shape(sensor_msgs_msg_dds__Image_& out, int w, int h, std::uint32_t bytes_per_pixel, const char* enc) {
  out.width = static_cast<std::uint32_t>(w);
  out.height = static_cast<std::uint32_t>(h);
  out.encoding = const_cast<char*>(enc);
  out.is_bigendian = 0;
  out.step = out.width * bytes_per_pixel;
}

// Checks a received image's geometry; returns the bytes per pixel of the encoding.
void check_shape(const sensor_msgs_msg_dds__Image_& in, std::uint32_t bytes_per_pixel, const std::string& topic) {
  const std::string enc = received_text(in.encoding);
  auto bad = [&](const std::string& why) {
    return InvalidInput("topic '" + topic + "': malformed sensor_msgs/msg/Image (" + enc + ", " +
                        std::to_string(in.width) + "x" + std::to_string(in.height) + "): " + why);
  };
  if (in.step < in.width * bytes_per_pixel)
    throw bad("step " + std::to_string(in.step) + " is below width * " + std::to_string(bytes_per_pixel) +
              " bytes per pixel");
  if (std::uint64_t(in.data._length) != std::uint64_t(in.step) * in.height)
    throw bad("data has " + std::to_string(in.data._length) + " bytes, expected step * height = " +
              std::to_string(std::uint64_t(in.step) * in.height));
  if (bytes_per_pixel > 1 && in.is_bigendian) throw bad("big-endian pixels are not supported");
  if (in.width > 100000 || in.height > 100000) throw bad("implausible size");
}

}  // namespace

void fill_color(sensor_msgs_msg_dds__Image_& out, const ColorImage& img, const std::string& encoding, Arena& arena) {
  const std::size_t n = img.data.size();
  if (encoding == "bgr8") {
    set_shape(out, img.width, img.height, 3, "bgr8");
    borrow(out.data, img.data.data(), n);
  } else if (encoding == "rgb8") {
    set_shape(out, img.width, img.height, 3, "rgb8");
    std::uint8_t* p = arena.array<std::uint8_t>(n);
    for (std::size_t i = 0; i + 2 < n; i += 3) {
      p[i] = img.data[i + 2];
      p[i + 1] = img.data[i + 1];
      p[i + 2] = img.data[i];
    }
    borrow(out.data, p, n);
  } else {
    throw InvalidInput("colour encoding '" + encoding + "' is not supported (expected bgr8 or rgb8)");
  }
}

void fill_depth(sensor_msgs_msg_dds__Image_& out, const DepthImage& img, const std::string& encoding, Arena& arena) {
  const std::size_t n = img.data.size();
  if (encoding == "32FC1") {
    set_shape(out, img.width, img.height, 4, "32FC1");
    borrow(out.data, reinterpret_cast<const std::uint8_t*>(img.data.data()), n * 4);
  } else if (encoding == "16UC1") {
    // ROS 2's depth convention for 16-bit images: millimetres, 0 = no reading.
    set_shape(out, img.width, img.height, 2, "16UC1");
    std::uint16_t* p = arena.array<std::uint16_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double mm = std::round(double(img.data[i]) * 1000.0);
      p[i] = std::isfinite(mm) && mm > 0 ? static_cast<std::uint16_t>(std::min(mm, 65535.0)) : 0;
    }
    borrow(out.data, reinterpret_cast<const std::uint8_t*>(p), n * 2);
  } else {
    throw InvalidInput("depth encoding '" + encoding + "' is not supported (expected 32FC1 or 16UC1)");
  }
}

void prime_color(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last) {
  if (last.bytes == 0 || last.bytes > 0xFFFFFFFFu) return;
  b.bytes.resize(last.bytes);
  s.data._buffer = b.bytes.data();
  s.data._maximum = static_cast<std::uint32_t>(last.bytes);
  s.data._length = 0;
  s.data._release = false;
}

void prime_depth(sensor_msgs_msg_dds__Image_& s, PixelBuffer& b, PixelSize last) {
  if (last.bytes == 0 || last.bytes > 0xFFFFFFFFu) return;
  // A float per pixel (16UC1 is widened in place), and room for all the bytes Cyclone writes.
  b.floats.resize(std::max(last.pixels, (last.bytes + 3) / 4));
  s.data._buffer = reinterpret_cast<std::uint8_t*>(b.floats.data());
  s.data._maximum = static_cast<std::uint32_t>(last.bytes);
  s.data._length = 0;
  s.data._release = false;
}

bool unprime_if_cut_short(sensor_msgs_msg_dds__Image_& s, const PixelBuffer& b) {
  const auto* primed_bytes = b.bytes.empty() ? nullptr : b.bytes.data();
  const auto* primed_floats = b.floats.empty() ? nullptr : reinterpret_cast<const std::uint8_t*>(b.floats.data());
  if (s.data._release || !s.data._buffer || (s.data._buffer != primed_bytes && s.data._buffer != primed_floats))
    return false;
  if (std::uint64_t(s.step) * s.height <= s.data._length) return false;
  s.data._buffer = nullptr;
  s.data._maximum = 0;
  s.data._length = 0;
  return true;
}

PixelSize pixel_size(const sensor_msgs_msg_dds__Image_& s) {
  return {s.data._length, std::size_t(s.width) * s.height};
}

namespace {

// Rows of `row_bytes` at a stride of `step` moved together at the front of `p` (in place: each
// row moves towards the front, over rows already moved).
void pack_rows(std::uint8_t* p, std::uint32_t height, std::size_t row_bytes, std::size_t step) {
  if (step == row_bytes) return;
  for (std::uint32_t v = 1; v < height; ++v) std::memmove(p + v * row_bytes, p + v * step, row_bytes);
}

// perspecta's convention: invalid depth is 0, never NaN, infinite or negative. Written as a
// select on every pixel (not a store under a branch) so that the compiler vectorises it: a frame
// is decoded 0.04 ms after its last part instead of 0.17 (bench_dds_latency's stages, idle).
void zero_invalid_depth(float* f, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const float v = f[i];
    f[i] = (v >= 0.f && v < INFINITY) ? v : 0.f;   // false for NaN
  }
}

}  // namespace

ColorImage read_color(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b) {
  const std::string enc = received_text(in.encoding);
  if (enc != "bgr8" && enc != "rgb8")
    throw InvalidInput("topic '" + topic + "': colour image encoding '" + enc + "' is not supported (expected bgr8 or rgb8)");
  check_shape(in, 3, topic);
  ColorImage img;
  if (in.width == 0 || in.height == 0) return img;
  img.width = int(in.width);
  img.height = int(in.height);
  const bool swap = enc == "rgb8";
  const std::size_t row = std::size_t(in.width) * 3;
  if (b && !b->bytes.empty() && in.data._buffer == b->bytes.data()) {
    // The pixels are in our storage already: pack, swap, and hand it to the image.
    std::uint8_t* p = b->bytes.data();
    pack_rows(p, in.height, row, in.step);
    const std::size_t n = row * in.height;
    if (swap)
      for (std::size_t i = 0; i < n; i += 3) std::swap(p[i], p[i + 2]);
    b->bytes.resize(n);
    img.data = std::move(b->bytes);
    b->taken = true;
    return img;
  }
  img.data.resize(row * in.height);
  for (std::uint32_t v = 0; v < in.height; ++v) {
    const std::uint8_t* src = in.data._buffer + std::size_t(v) * in.step;
    std::uint8_t* dst = img.row(int(v));
    if (!swap) {
      std::memcpy(dst, src, row);
      continue;
    }
    for (std::uint32_t u = 0; u < in.width; ++u) {
      dst[3 * u] = src[3 * u + 2];
      dst[3 * u + 1] = src[3 * u + 1];
      dst[3 * u + 2] = src[3 * u];
    }
  }
  return img;
}

DepthImage read_depth(const sensor_msgs_msg_dds__Image_& in, const std::string& topic, PixelBuffer* b) {
  const std::string enc = received_text(in.encoding);
  const bool mm = enc == "16UC1" || enc == "mono16";
  if (!mm && enc != "32FC1")
    throw InvalidInput("topic '" + topic + "': depth image encoding '" + enc + "' is not supported (expected 32FC1 or 16UC1)");
  check_shape(in, mm ? 2 : 4, topic);
  DepthImage img;
  if (in.width == 0 || in.height == 0) return img;
  img.width = int(in.width);
  img.height = int(in.height);
  const std::size_t n = std::size_t(in.width) * in.height;
  if (b && !b->floats.empty() && in.data._buffer == reinterpret_cast<const std::uint8_t*>(b->floats.data()) &&
      b->floats.size() >= n) {
    auto* p = reinterpret_cast<std::uint8_t*>(b->floats.data());
    float* f = b->floats.data();
    if (mm) {
      pack_rows(p, in.height, std::size_t(in.width) * 2, in.step);
      // Widened from the last pixel backwards: pixel i's float (bytes 4i..4i+3) only covers
      // 16-bit pixels at index >= 2i, which are converted already.
      for (std::size_t i = n; i-- > 0;) {
        std::uint16_t d;
        std::memcpy(&d, p + 2 * i, 2);
        f[i] = float(d) * 0.001f;
      }
    } else {
      pack_rows(p, in.height, std::size_t(in.width) * 4, in.step);
      zero_invalid_depth(f, n);
    }
    b->floats.resize(n);
    img.data = std::move(b->floats);
    b->taken = true;
    return img;
  }
  img.data.resize(n);
  for (std::uint32_t v = 0; v < in.height; ++v) {
    const std::uint8_t* src = in.data._buffer + std::size_t(v) * in.step;
    float* dst = img.row(int(v));
    if (mm) {
      for (std::uint32_t u = 0; u < in.width; ++u) {
        std::uint16_t d;
        std::memcpy(&d, src + 2 * u, 2);
        dst[u] = float(d) * 0.001f;
      }
    } else {
      std::memcpy(dst, src, std::size_t(in.width) * 4);
      zero_invalid_depth(dst, in.width);
    }
  }
  return img;
}

}  // namespace perspecta::dds
