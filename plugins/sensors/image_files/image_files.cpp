#include "perspecta/sensors/image_files.hpp"

#include <algorithm>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/sensors/image_layout.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

namespace {

// The file's bytes, checked (image_layout.hpp), decoded by OpenCV from memory.
cv::Mat decode_checked(const fs::path& file, int flags, const char* expected, ImageLayout* layout) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InvalidInput(name + ": image file missing");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throw InvalidInput(name + ": cannot read the size of the image file: " + ec.message());
  if (size == 0) throw InvalidInput(name + ": empty image file (0 bytes)");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  std::ifstream in(file, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
    throw InvalidInput(name + ": cannot read the image file");
  *layout = check_image_layout(bytes.data(), bytes.size(), name + " (" + expected + ")");
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, bytes.data()), flags);
  } catch (const cv::Exception& e) {
    throw InvalidInput(name + ": cannot decode " + expected + ": " + e.what());
  }
  if (m.empty()) throw InvalidInput(name + ": cannot decode " + expected + " (corrupt image data)");
  if (m.cols != layout->width || m.rows != layout->height)
    throw InvalidInput(name + ": decoded " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                       " pixels, the file's header says " + std::to_string(layout->width) + "x" +
                       std::to_string(layout->height));
  return m;
}

}  // namespace

DepthImage read_depth_png(const fs::path& file, double units_per_metre) {
  ImageLayout layout;
  const cv::Mat m = decode_checked(file, cv::IMREAD_UNCHANGED, "a 16-bit depth image", &layout);
  if (layout.format != ImageLayout::Format::png || m.type() != CV_16UC1)
    throw InvalidInput(file.string() + ": depth image must be a 16-bit single-channel PNG, got " +
                       (layout.format == ImageLayout::Format::png ? "a PNG" : "a JPEG") + " of " +
                       std::to_string(m.channels()) + " channel(s) of " +
                       (m.depth() == CV_8U    ? "8-bit"
                        : m.depth() == CV_16U ? "16-bit"
                                              : "other") +
                       " values");
  DepthImage d(m.cols, m.rows, 0.0f);
  const float scale = float(1.0 / units_per_metre);
  for (int v = 0; v < m.rows; ++v) {
    const std::uint16_t* src = m.ptr<std::uint16_t>(v);
    float* dst = d.row(v);
    for (int u = 0; u < m.cols; ++u) dst[u] = float(src[u]) * scale;  // 0 stays 0 = invalid
  }
  return d;
}

ColorImage read_color_image(const fs::path& file) {
  ImageLayout layout;
  cv::Mat m = decode_checked(file, cv::IMREAD_UNCHANGED, "a colour image", &layout);
  if (m.depth() != CV_8U) throw InvalidInput(file.string() + ": colour image must have 8-bit channels");
  if (m.channels() == 1)
    cv::cvtColor(m, m, cv::COLOR_GRAY2BGR);
  else if (m.channels() == 4)
    cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  else if (m.channels() != 3)
    throw InvalidInput(file.string() + ": colour image has " + std::to_string(m.channels()) + " channels");
  ColorImage c(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v) std::copy_n(m.ptr<std::uint8_t>(v), std::size_t(m.cols) * 3, c.row(v));
  return c;
}

}  // namespace perspecta::sensors
