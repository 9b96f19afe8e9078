#include "perspecta/sensors/ros_image.hpp"

#include <cmath>
#include <cstring>

#include "perspecta/errors.hpp"

namespace perspecta::sensors {
namespace {

struct Layout {
  int width, height;
  std::size_t step;
  const std::vector<std::uint8_t>* data;
  bool big_endian;
};

// Checks that the data hold height rows of `step` bytes, each at least width * pixel bytes.
Layout layout_of(const cdr::Value& image, std::size_t pixel_bytes, const std::string& what) {
  Layout l;
  l.width = static_cast<int>(image["width"].integer());
  l.height = static_cast<int>(image["height"].integer());
  l.step = static_cast<std::size_t>(image["step"].integer());
  l.data = &image["data"].bytes;
  l.big_endian = image["is_bigendian"].integer() != 0;
  if (l.width <= 0 || l.height <= 0) throw InvalidInput(what + ": image of " + std::to_string(l.width) + "x" + std::to_string(l.height));
  if (l.step < std::size_t(l.width) * pixel_bytes || l.data->size() < l.step * std::size_t(l.height)) {
    throw InvalidInput(what + ": image data of " + std::to_string(l.data->size()) + " bytes do not hold " +
                       std::to_string(l.height) + " rows of step " + std::to_string(l.step) + " for width " +
                       std::to_string(l.width) + " (" + image["encoding"].text() + ")");
  }
  return l;
}

}  // namespace

ColorImage color_from_ros(const cdr::Value& image, const std::string& what) {
  const std::string& enc = image["encoding"].text();
  const bool rgb = enc == "rgb8", bgr = enc == "bgr8", mono = enc == "mono8";
  if (!rgb && !bgr && !mono) {
    throw InvalidInput(what + ": colour image encoding '" + enc + "' (expected rgb8, bgr8 or mono8)");
  }
  const Layout l = layout_of(image, mono ? 1 : 3, what);
  ColorImage out(l.width, l.height);
  for (int v = 0; v < l.height; ++v) {
    const std::uint8_t* src = l.data->data() + l.step * v;
    std::uint8_t* dst = out.row(v);
    for (int u = 0; u < l.width; ++u, dst += 3) {
      if (mono) {
        dst[0] = dst[1] = dst[2] = src[u];
      } else if (bgr) {
        std::memcpy(dst, src + 3 * u, 3);
      } else {
        dst[0] = src[3 * u + 2];
        dst[1] = src[3 * u + 1];
        dst[2] = src[3 * u];
      }
    }
  }
  return out;
}

DepthImage depth_from_ros(const cdr::Value& image, double depth_scale_m, const std::string& what) {
  const std::string& enc = image["encoding"].text();
  const bool u16 = enc == "16UC1" || enc == "mono16", f32 = enc == "32FC1";
  if (!u16 && !f32) throw InvalidInput(what + ": depth image encoding '" + enc + "' (expected 16UC1 or 32FC1)");
  const Layout l = layout_of(image, u16 ? 2 : 4, what);
  DepthImage out(l.width, l.height);
  for (int v = 0; v < l.height; ++v) {
    const std::uint8_t* src = l.data->data() + l.step * v;
    float* dst = out.row(v);
    for (int u = 0; u < l.width; ++u) {
      if (u16) {
        const std::uint8_t* p = src + 2 * u;
        const unsigned raw = l.big_endian ? (p[0] << 8 | p[1]) : (p[1] << 8 | p[0]);
        dst[u] = static_cast<float>(raw * depth_scale_m);
      } else {
        std::uint8_t b[4];
        std::memcpy(b, src + 4 * u, 4);
        if (l.big_endian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
        float z;
        std::memcpy(&z, b, 4);
        dst[u] = std::isfinite(z) && z > 0 ? z : 0.0f;  // perspecta: invalid depth is 0, never NaN
      }
    }
  }
  return out;
}

Intrinsics intrinsics_from_ros(const cdr::Value& info, const std::string& what) {
  const auto& k = info["k"].items;
  if (k.size() != 9) throw InvalidInput(what + ": CameraInfo k has " + std::to_string(k.size()) + " values, expected 9");
  Intrinsics in;
  in.fx = k[0].number();
  in.fy = k[4].number();
  in.cx = k[2].number();
  in.cy = k[5].number();
  in.width = static_cast<int>(info["width"].integer());
  in.height = static_cast<int>(info["height"].integer());
  if (!(in.fx > 0) || !(in.fy > 0)) {
    throw InvalidInput(what + ": CameraInfo focal lengths fx " + std::to_string(in.fx) + ", fy " + std::to_string(in.fy) +
                       " (expected > 0: an uncalibrated camera)");
  }
  return in;
}

double stamp_of(const cdr::Value& message) {
  const auto& s = message["header"]["stamp"];
  return static_cast<double>(s["sec"].integer()) + 1e-9 * static_cast<double>(s["nanosec"].integer());
}

}  // namespace perspecta::sensors
