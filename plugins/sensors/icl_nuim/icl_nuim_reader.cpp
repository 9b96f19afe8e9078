#include "perspecta/sensors/icl_nuim_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/sensors/image_files.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream ss(line);
  for (std::string f; ss >> f;) out.push_back(f);
  return out;
}

}  // namespace

std::vector<IclFramePair> read_icl_match(const fs::path& match_file) {
  TextLines in(match_file, "the depth/colour pairing");
  std::vector<IclFramePair> out;
  std::string line;
  while (in.next(line)) {
    const auto f = fields_of(line);
    if (f.empty() || f[0][0] == '#') continue;
    if (f.size() != 2)
      throw InvalidInput(in.where() + ": expected 'depth/NNNNN.png color/NNNNN.jpg', got " + quoted_text(line));
    out.push_back({match_file.parent_path() / f[0], match_file.parent_path() / f[1]});
  }
  if (out.empty()) throw InvalidInput(match_file.string() + ": no depth/colour pairs");
  return out;
}

std::vector<IclFramePair> pair_icl_folders(const fs::path& folder) {
  std::error_code ec;
  auto list = [&](const fs::path& dir, std::initializer_list<const char*> exts) {
    std::map<std::string, fs::path> files;
    if (!fs::is_directory(dir, ec)) throw InvalidInput(dir.string() + ": missing (no rgbd.match either)");
    for (const auto& e : fs::directory_iterator(dir, ec))
      for (const char* x : exts)
        if (e.path().extension() == x) files[e.path().stem().string()] = e.path();
    return files;
  };
  const auto depth = list(folder / "depth", {".png"});
  const auto color = list(folder / "color", {".jpg", ".png"});
  std::vector<IclFramePair> out;
  for (const auto& [stem, d] : depth) {
    auto it = color.find(stem);
    if (it == color.end())
      throw InvalidInput(d.string() + ": no colour image of the same name in " + (folder / "color").string());
    out.push_back({d, it->second});
  }
  if (out.empty()) throw InvalidInput((folder / "depth").string() + ": no depth images");
  return out;
}

std::vector<Eigen::Isometry3d> read_log_trajectory(const fs::path& log_file) {
  TextLines in(log_file, "the camera trajectory");
  std::vector<Eigen::Isometry3d> poses;
  std::string line;
  auto next_fields = [&](std::vector<std::string>& f) {
    while (in.next(line)) {
      f = fields_of(line);
      if (!f.empty()) return true;
    }
    return false;
  };
  std::vector<std::string> f;
  while (next_fields(f)) {
    const int header_line = in.number();
    if (f.size() != 3)
      throw InvalidInput(in.where() + ": expected a line of three integers, got " + quoted_text(line));
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      if (!next_fields(f))
        throw InvalidInput(in.where() + ": truncated: the pose after line " +
                           std::to_string(header_line) + " has " + std::to_string(r) + " of 4 rows");
      if (f.size() != 4)
        throw InvalidInput(in.where() + ": expected 4 numbers, got " + quoted_text(line));
      for (int c = 0; c < 4; ++c) {
        try {
          std::size_t used = 0;
          M(r, c) = std::stod(f[std::size_t(c)], &used);
          if (used != f[std::size_t(c)].size() || !std::isfinite(M(r, c))) throw std::invalid_argument("");
        } catch (const std::exception&) {
          throw InvalidInput(in.where() + ": " + quoted_text(f[std::size_t(c)]) + " is not a number");
        }
      }
    }
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0 ||
        (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
      throw InvalidInput(log_file.string() + ":" + std::to_string(header_line + 1) +
                         ": the 4x4 pose is not a rigid transform (rotation not orthonormal or last row not 0 0 0 1)");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = M.topRightCorner<3, 1>();
    poses.push_back(T);
  }
  if (poses.empty()) throw InvalidInput(log_file.string() + ": no poses");
  return poses;
}

IclNuimReader::IclNuimReader(fs::path folder, IclNuimOptions options)
    : folder_(std::move(folder)), opt_(std::move(options)) {
  std::error_code ec;
  if (!fs::is_directory(folder_, ec))
    throw InvalidInput(folder_.string() + ": not a folder (expected an ICL-NUIM folder)");
  if (!(opt_.depth_scale > 0)) throw InvalidInput("depth_scale must be positive");
  pairs_ = fs::exists(folder_ / "rgbd.match", ec) ? read_icl_match(folder_ / "rgbd.match") : pair_icl_folders(folder_);
  if (!opt_.trajectory.empty()) {
    poses_ = read_log_trajectory(folder_ / opt_.trajectory);
    if (poses_.size() != pairs_.size())
      throw InvalidInput((folder_ / opt_.trajectory).string() + ": " + std::to_string(poses_.size()) + " poses for " +
                         std::to_string(pairs_.size()) + " frames (one pose per frame expected)");
  }
}

std::shared_ptr<RgbdFrame> IclNuimReader::read(std::size_t i) const {
  const IclFramePair& p = pairs_.at(i);
  auto f = std::make_shared<RgbdFrame>();
  f->index = std::int64_t(i);
  f->depth = read_depth_png(p.depth, opt_.depth_scale);
  f->rgb = read_color_image(p.color);
  if (f->rgb.width != f->depth.width || f->rgb.height != f->depth.height)
    throw InvalidInput(p.color.string() + ": colour image is " + std::to_string(f->rgb.width) + "x" +
                       std::to_string(f->rgb.height) + " but its depth " + p.depth.string() + " is " +
                       std::to_string(f->depth.width) + "x" + std::to_string(f->depth.height));
  f->intrinsics = opt_.intrinsics;
  f->intrinsics.width = f->depth.width;
  f->intrinsics.height = f->depth.height;
  f->T_R_K = opt_.T_R_K;
  if (!poses_.empty()) {
    Eigen::Isometry3d T_optical_K = Eigen::Isometry3d::Identity();
    T_optical_K.linear() = R_body_optical().transpose();
    f->has_world_pose = true;
    f->T_W_R = poses_[i] * T_optical_K * opt_.T_R_K.inverse();
  }
  f->source = p.color.string() + " + " + p.depth.string();
  return f;
}

}  // namespace perspecta::sensors
