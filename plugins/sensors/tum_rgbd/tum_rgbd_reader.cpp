#include "perspecta/sensors/tum_rgbd_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <tuple>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

namespace {

// Splits a line into whitespace-separated fields; false for blank and '#' lines.
bool fields_of(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return false;
  std::istringstream ss(line);
  std::string f;
  while (ss >> f) out.push_back(f);
  return !out.empty();
}

bool to_double(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size() && std::isfinite(v);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<TumStampedFile> read_tum_file_list(const fs::path& list_file) {
  TextLines in(list_file, "the timestamped image list of a TUM RGB-D folder");
  std::vector<TumStampedFile> out;
  std::string line;
  std::vector<std::string> f;
  while (in.next(line)) {
    if (!fields_of(line, f)) continue;
    double t = 0;
    if (f.size() != 2 || !to_double(f[0], t))
      throw InvalidInput(in.where() + ": expected 'timestamp filename', got " + quoted_text(line));
    out.push_back({t, list_file.parent_path() / f[1]});
  }
  if (out.empty()) throw InvalidInput(list_file.string() + ": no 'timestamp filename' lines");
  return out;
}

std::vector<TumPose> read_tum_groundtruth(const fs::path& file) {
  TextLines in(file, "the ground-truth trajectory of a TUM RGB-D folder");
  std::vector<TumPose> out;
  std::string line;
  std::vector<std::string> f;
  while (in.next(line)) {
    if (!fields_of(line, f)) continue;
    double v[8];
    bool ok = f.size() == 8;
    for (std::size_t i = 0; ok && i < 8; ++i) ok = to_double(f[i], v[i]);
    if (!ok)
      throw InvalidInput(in.where() + ": expected 'timestamp tx ty tz qx qy qz qw', got " + quoted_text(line));
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (std::fabs(norm - 1.0) > 1e-2)
      throw InvalidInput(in.where() + ": quaternion norm " + std::to_string(norm) +
                         " is not 1");
    q.normalize();
    out.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3]), q});
  }
  std::stable_sort(out.begin(), out.end(), [](const TumPose& a, const TumPose& b) { return a.stamp < b.stamp; });
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> associate_by_time(const std::vector<double>& a,
                                                                   const std::vector<double>& b,
                                                                   double max_difference) {
  // Candidate pairs within the limit; b is searched by binary search for speed.
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return b[i] < b[j]; });
  std::vector<double> sorted_b(b.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted_b[k] = b[order[k]];
  std::vector<std::tuple<double, std::size_t, std::size_t>> cand;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto lo = std::lower_bound(sorted_b.begin(), sorted_b.end(), a[i] - max_difference);
    for (auto it = lo; it != sorted_b.end() && *it <= a[i] + max_difference; ++it) {
      const double d = std::fabs(a[i] - *it);
      if (d < max_difference) cand.emplace_back(d, i, order[std::size_t(it - sorted_b.begin())]);
    }
  }
  std::sort(cand.begin(), cand.end());
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [d, i, j] : cand) {
    if (used_a[i] || used_b[j]) continue;
    used_a[i] = used_b[j] = true;
    pairs.emplace_back(i, j);
  }
  std::sort(pairs.begin(), pairs.end(), [&](const auto& p, const auto& q) {
    return a[p.first] != a[q.first] ? a[p.first] < a[q.first] : p.first < q.first;
  });
  return pairs;
}

std::optional<Eigen::Isometry3d> interpolate_pose(const std::vector<TumPose>& poses, double t, double max_gap) {
  if (poses.empty()) return std::nullopt;
  auto it = std::lower_bound(poses.begin(), poses.end(), t, [](const TumPose& p, double s) { return p.stamp < s; });
  auto make = [](const Eigen::Vector3d& tr, const Eigen::Quaterniond& q) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.toRotationMatrix();
    T.translation() = tr;
    return T;
  };
  if (it != poses.end() && it->stamp == t) return make(it->t, it->q);
  if (it == poses.begin() || it == poses.end()) return std::nullopt;
  const TumPose& b = *it;
  const TumPose& a = *(it - 1);
  if (b.stamp - a.stamp > max_gap + 1e-9) return std::nullopt;  // tolerance for decimal stamps
  const double s = (t - a.stamp) / (b.stamp - a.stamp);
  return make(a.t + s * (b.t - a.t), a.q.slerp(s, b.q));
}

Eigen::Isometry3d robot_pose_from_optical_pose(const Eigen::Isometry3d& T_W_optical, const Eigen::Isometry3d& T_R_K) {
  Eigen::Isometry3d T_optical_K = Eigen::Isometry3d::Identity();
  T_optical_K.linear() = R_body_optical().transpose();
  return T_W_optical * T_optical_K * T_R_K.inverse();
}

TumRgbdReader::TumRgbdReader(fs::path folder, TumRgbdOptions options) : folder_(std::move(folder)), opt_(options) {
  std::error_code ec;
  if (!fs::is_directory(folder_, ec))
    throw InvalidInput(folder_.string() + ": not a folder (expected a TUM RGB-D folder)");
  if (!(opt_.depth_scale > 0)) throw InvalidInput("depth_scale must be positive");
  rgb_ = read_tum_file_list(folder_ / "rgb.txt");
  depth_ = read_tum_file_list(folder_ / "depth.txt");
  if (opt_.use_groundtruth && fs::exists(folder_ / "groundtruth.txt", ec))
    groundtruth_ = read_tum_groundtruth(folder_ / "groundtruth.txt");
  std::vector<double> ta, tb;
  for (const auto& r : rgb_) ta.push_back(r.stamp);
  for (const auto& d : depth_) tb.push_back(d.stamp);
  pairs_ = associate_by_time(ta, tb, opt_.max_difference_s);
  if (pairs_.empty())
    throw InvalidInput(folder_.string() + ": no colour and depth timestamps within max_difference_s = " +
                       std::to_string(opt_.max_difference_s) + " s of each other (rgb.txt " +
                       std::to_string(rgb_.size()) + " entries, depth.txt " + std::to_string(depth_.size()) + ")");
}

std::shared_ptr<RgbdFrame> TumRgbdReader::read(std::size_t i) const {
  if (i >= pairs_.size()) throw RuntimeFailure("TumRgbdReader: frame " + std::to_string(i) + " out of range");
  const auto& rgb = rgb_[pairs_[i].first];
  const auto& depth = depth_[pairs_[i].second];
  auto f = std::make_shared<RgbdFrame>();
  f->index = std::int64_t(i);
  f->stamp = rgb.stamp;
  f->depth = read_depth_png(depth.file, opt_.depth_scale);
  f->rgb = read_color_image(rgb.file);
  if (f->rgb.width != f->depth.width || f->rgb.height != f->depth.height)
    throw InvalidInput(rgb.file.string() + ": colour image is " + std::to_string(f->rgb.width) + "x" +
                       std::to_string(f->rgb.height) + " but its depth " + depth.file.string() + " is " +
                       std::to_string(f->depth.width) + "x" + std::to_string(f->depth.height));
  f->intrinsics = opt_.intrinsics;
  f->intrinsics.width = f->depth.width;
  f->intrinsics.height = f->depth.height;
  f->T_R_K = opt_.T_R_K;
  if (!groundtruth_.empty()) {
    if (auto T_W_opt = interpolate_pose(groundtruth_, rgb.stamp, opt_.groundtruth_max_gap_s)) {
      f->has_world_pose = true;
      f->T_W_R = robot_pose_from_optical_pose(*T_W_opt, opt_.T_R_K);
    }
  }
  f->source = rgb.file.string() + " + " + depth.file.string();
  return f;
}

}  // namespace perspecta::sensors
