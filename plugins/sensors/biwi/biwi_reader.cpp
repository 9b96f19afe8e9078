#include "perspecta/sensors/biwi_reader.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "perspecta/errors.hpp"
#include "perspecta/data_text.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

namespace {

std::vector<unsigned char> read_all(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InvalidInput(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(file.string() + ": cannot open for reading");
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Little-endian reads with bounds checks that name the file and the offset.
class ByteReader {
 public:
  ByteReader(const fs::path& file, const std::vector<unsigned char>& bytes) : file_(file), bytes_(bytes) {}

  template <class T>
  T read(const char* what) {
    if (pos_ + sizeof(T) > bytes_.size())
      throw InvalidInput(file_.string() + ": truncated at byte " + std::to_string(pos_) + " of " +
                         std::to_string(bytes_.size()) + " while reading " + what);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));  // the files are little-endian, as is the host
    pos_ += sizeof(T);
    return v;
  }
  void read_block(void* out, std::size_t n, const char* what) {
    if (pos_ + n > bytes_.size())
      throw InvalidInput(file_.string() + ": truncated at byte " + std::to_string(pos_) + " of " +
                         std::to_string(bytes_.size()) + " while reading " + what + " (" + std::to_string(n) +
                         " bytes needed)");
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  const fs::path& file_;
  const std::vector<unsigned char>& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

BiwiDepthMm read_biwi_depth_mm(const fs::path& file) {
  const std::vector<unsigned char> bytes = read_all(file);
  if (bytes.empty()) throw InvalidInput(file.string() + ": empty file (expected Biwi compressed depth)");
  ByteReader r(file, bytes);
  BiwiDepthMm d;
  d.width = r.read<std::int32_t>("the image width");
  d.height = r.read<std::int32_t>("the image height");
  if (d.width <= 0 || d.height <= 0 || d.width > 8192 || d.height > 8192)
    throw InvalidInput(file.string() + ": impossible image size " + std::to_string(d.width) + "x" +
                       std::to_string(d.height) + " (not a Biwi compressed depth file?)");
  const std::int64_t total = std::int64_t(d.width) * d.height;
  d.mm.assign(std::size_t(total), 0);
  std::int64_t p = 0;
  while (p < total) {
    const std::size_t at = r.pos();
    const std::int32_t n_empty = r.read<std::int32_t>("a run of empty pixels");
    if (n_empty < 0 || p + n_empty > total)
      throw InvalidInput(file.string() + ": corrupt run at byte " + std::to_string(at) + ": " +
                         std::to_string(n_empty) + " empty pixels after pixel " + std::to_string(p) + " of " +
                         std::to_string(total));
    p += n_empty;  // already zero
    const std::size_t at_full = r.pos();
    const std::int32_t n_full = r.read<std::int32_t>("a run of depth pixels");
    if (n_full < 0 || p + n_full > total)
      throw InvalidInput(file.string() + ": corrupt run at byte " + std::to_string(at_full) + ": " +
                         std::to_string(n_full) + " depth pixels after pixel " + std::to_string(p) + " of " +
                         std::to_string(total));
    r.read_block(d.mm.data() + p, std::size_t(n_full) * sizeof(std::int16_t), "depth values");
    p += n_full;
  }
  if (r.pos() != r.size())
    throw InvalidInput(file.string() + ": " + std::to_string(r.size() - r.pos()) +
                       " unexpected bytes after the last pixel (at byte " + std::to_string(r.pos()) + ")");
  for (std::size_t i = 0; i < d.mm.size(); ++i)
    if (d.mm[i] < 0)
      throw InvalidInput(file.string() + ": negative depth " + std::to_string(d.mm[i]) + " mm at pixel (" +
                         std::to_string(i % std::size_t(d.width)) + ", " + std::to_string(i / std::size_t(d.width)) +
                         ")");
  return d;
}

DepthImage biwi_depth_to_metres(const BiwiDepthMm& d) {
  DepthImage out(d.width, d.height, 0.0f);
  for (std::size_t i = 0; i < d.mm.size(); ++i) out.data[i] = float(d.mm[i]) * 0.001f;
  return out;
}

BiwiPose read_biwi_pose(const fs::path& file) {
  const std::vector<unsigned char> bytes = read_all(file);
  if (bytes.size() != 6 * sizeof(float))
    throw InvalidInput(file.string() + ": " + std::to_string(bytes.size()) +
                       " bytes; a Biwi pose file holds exactly 24 (6 float32: x y z mm, pitch yaw roll deg)");
  float v[6];
  std::memcpy(v, bytes.data(), sizeof(v));
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(v[i])) throw InvalidInput(file.string() + ": value " + std::to_string(i) + " is not finite");
  if (!(v[2] > 0.0f))
    throw InvalidInput(file.string() + ": head centre z = " + std::to_string(v[2]) +
                       " mm is not in front of the camera");
  BiwiPose p;
  p.centre_mm_optical = {v[0], v[1], v[2]};
  p.pitch_deg = v[3];
  p.yaw_deg = v[4];
  p.roll_deg = v[5];
  return p;
}

Intrinsics read_biwi_calibration(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InvalidInput(file.string() + ": no such file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > 65536)
    throw InvalidInput(file.string() + ": " + std::to_string(size) +
                       " bytes; a Biwi depth.cal is a few hundred bytes of text (27 numbers)");
  std::ifstream in(file);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    try {
      std::size_t used = 0;
      const double x = std::stod(tok, &used);
      if (used != tok.size()) throw std::invalid_argument(tok);
      v.push_back(x);
    } catch (const std::exception&) {
      throw InvalidInput(file.string() + ": " + quoted_text(tok) + " is not a number (expected a Biwi depth.cal)");
    }
  }
  // 9 intrinsics, 4 distortion, 9 rotation, 3 translation, 2 size.
  if (v.size() != 27)
    throw InvalidInput(file.string() + ": " + std::to_string(v.size()) +
                       " numbers; depth.cal holds 27 (3x3 intrinsics, 4 distortion, 3x3 rotation, 3 translation, "
                       "width height)");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw InvalidInput(file.string() + ": value " + std::to_string(i + 1) + " of 27 is not finite (NaN or infinite)");
  const double w = v[25], h = v[26];
  if (!(w >= 1 && w <= 8192 && h >= 1 && h <= 8192) || w != std::floor(w) || h != std::floor(h))
    throw InvalidInput(file.string() + ": image size " + std::to_string(w) + " x " + std::to_string(h) +
                       " is not two whole numbers in 1..8192 (the last two numbers of depth.cal)");
  Intrinsics K;
  K.fx = v[0];
  K.cx = v[2];
  K.fy = v[4];
  K.cy = v[5];
  K.width = int(w);
  K.height = int(h);
  if (!(K.fx > 0) || !(K.fy > 0) || v[1] != 0 || v[3] != 0 || v[6] != 0 || v[7] != 0 || v[8] != 1)
    throw InvalidInput(file.string() + ": not a pinhole matrix [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0 (got fx " +
                       std::to_string(K.fx) + ", fy " + std::to_string(K.fy) + ")");
  // A principal point outside the image and focal lengths far from any depth camera's
  // (Kinect: ~575 px at 640 wide) mean a corrupt calibration, not an unusual one.
  if (K.cx < 0 || K.cx > K.width || K.cy < 0 || K.cy > K.height)
    throw InvalidInput(file.string() + ": principal point (" + std::to_string(K.cx) + ", " + std::to_string(K.cy) +
                       ") is outside the " + std::to_string(K.width) + "x" + std::to_string(K.height) + " image");
  if (K.fx < 0.05 * K.width || K.fx > 50.0 * K.width || K.fy < 0.05 * K.width || K.fy > 50.0 * K.width)
    throw InvalidInput(file.string() + ": focal lengths fx " + std::to_string(K.fx) + ", fy " + std::to_string(K.fy) +
                       " px are implausible for a " + std::to_string(K.width) +
                       " px wide image (expected 0.05 to 50 times the width)");
  return K;
}

Eigen::Matrix3d biwi_rotation_optical(double pitch, double yaw, double roll) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Eigen::Matrix3d biwi_R_K_H(double pitch, double yaw, double roll) {
  Eigen::Matrix3d A;  // columns: H's x (gaze), y (left), z (up) at zero angles, optical coordinates
  A.col(0) = Eigen::Vector3d(0, 0, -1);
  A.col(1) = Eigen::Vector3d(1, 0, 0);
  A.col(2) = Eigen::Vector3d(0, -1, 0);
  return R_body_optical() * biwi_rotation_optical(pitch, yaw, roll) * A;
}

HeadPose biwi_head_pose(const BiwiPose& p, const Eigen::Vector3d& nose_offset_H, int id) {
  HeadPose h;
  h.id = id;
  h.centre_K = optical_to_body(p.centre_mm_optical * 0.001);
  const Eigen::Matrix3d R = biwi_R_K_H(deg2rad(p.pitch_deg), deg2rad(p.yaw_deg), deg2rad(p.roll_deg));
  h.T_K_H = Eigen::Isometry3d::Identity();
  h.T_K_H.linear() = R;
  h.T_K_H.translation() = h.centre_K + R * nose_offset_H;
  h.confidence = 1.0;
  return h;
}

std::vector<BiwiFrameFiles> list_biwi_frames(const fs::path& path) {
  static const std::regex depth_name(R"(frame_(\d+)_depth\.bin)");
  std::error_code ec;
  std::vector<BiwiFrameFiles> frames;
  auto add = [&](const fs::path& f) {
    std::smatch m;
    const std::string name = f.filename().string();
    if (!std::regex_match(name, m, depth_name)) return false;
    BiwiFrameFiles b;
    const std::string digits = m[1].str();
    long long number = 0;
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (err != std::errc() || end != digits.data() + digits.size() || number > std::numeric_limits<int>::max())
      throw InvalidInput(f.string() + ": frame number " + digits + " is out of range (at most " +
                         std::to_string(std::numeric_limits<int>::max()) + ")");
    b.number = int(number);
    b.depth = f;
    // The pose file is optional: its absence is no error (own error code, not the listing's).
    std::error_code pose_ec;
    const fs::path pose = f.parent_path() / ("frame_" + digits + "_pose.bin");
    if (fs::is_regular_file(pose, pose_ec)) b.pose = pose;
    frames.push_back(std::move(b));
    return true;
  };
  if (fs::is_regular_file(path, ec)) {
    if (!add(path))
      throw InvalidInput(path.string() + ": not a Biwi depth file (expected a name frame_NNNNN_depth.bin)");
    return frames;
  }
  if (!fs::is_directory(path, ec)) throw InvalidInput(path.string() + ": no such file or folder");
  for (const auto& e : fs::directory_iterator(path, ec)) {
    std::error_code entry_ec;
    if (e.is_regular_file(entry_ec)) add(e.path());
  }
  if (ec) throw InvalidInput(path.string() + ": cannot list the folder: " + ec.message());
  if (frames.empty())
    throw InvalidInput(path.string() + ": no Biwi frames (files named frame_NNNNN_depth.bin) in this folder");
  std::sort(frames.begin(), frames.end(), [](const BiwiFrameFiles& a, const BiwiFrameFiles& b) {
    return a.number != b.number ? a.number < b.number : a.depth < b.depth;
  });
  return frames;
}

}  // namespace perspecta::sensors
