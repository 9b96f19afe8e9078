#include "perspecta/head_pose/forest_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/depth_integral.hpp"

namespace perspecta::head_pose {

ReleasePose calibrated(const ReleasePose& pose, const AngleCalibration& c) {
  if (!c.present) return pose;
  Eigen::Vector3d ypr = facing_ypr_deg(pose);
  ypr[0] = c.yaw_offset_deg + c.yaw_gain * ypr[0];
  ypr[1] = std::clamp(c.pitch_offset_deg + c.pitch_gain * ypr[1], -89.0, 89.0);
  return with_facing_ypr_deg(pose, ypr);
}

ForestEstimator::ForestEstimator(std::shared_ptr<const Forest> forest, EstimatorParams params)
    : forest_(std::move(forest)), params_(params) {
  if (!forest_ || forest_->empty()) throw InvalidInput("head-pose forest has no trees");
  if (params_.stride < 1) throw InvalidInput("stride must be >= 1, got " + std::to_string(params_.stride));
  if (params_.larger_radius_ratio <= 0 || params_.smaller_radius_ratio <= 0)
    throw InvalidInput("radius ratios must be positive");
  // Negative angle settings: the forest's own (what its calibration was fitted with).
  const AngleEstimation& own = forest_->estimation;
  if (params_.angle_weight_floor_deg < 0) params_.angle_weight_floor_deg = own.weight_floor_deg;
  if (params_.max_angle_spread_deg < 0) params_.max_angle_spread_deg = own.max_spread_deg;
  if (params_.angle_mode_radius_deg < 0) params_.angle_mode_radius_deg = own.mode_radius_deg;
  if (!std::isfinite(params_.angle_weight_floor_deg) || !std::isfinite(params_.max_angle_spread_deg) ||
      !std::isfinite(params_.angle_mode_radius_deg))
    throw InvalidInput("angle_weight_floor_deg, max_angle_spread_deg and angle_mode_radius_deg must be finite");
}

double ForestEstimator::vote_threshold() const {
  return params_.head_threshold * double(forest_->trees.size()) / double(params_.stride * params_.stride);
}

std::vector<ForestHead> ForestEstimator::estimate(const DepthImage& depth_m, const Intrinsics& K,
                                                  std::vector<Vote>* all_votes) const {
  if (depth_m.empty()) return {};
  std::vector<float> mm(depth_m.pixels(), 0.f);
  const float max_mm = float(params_.max_distance_m * 1000.0);
  for (std::size_t i = 0; i < mm.size(); ++i) {
    const float d = depth_m.data[i] * 1000.f;
    mm[i] = (d > 0.f && d < max_mm && std::isfinite(d)) ? d : 0.f;
  }
  Intrinsics k = K;
  k.width = depth_m.width;
  k.height = depth_m.height;
  std::vector<Vote> votes = cast_votes(mm, k);
  std::vector<ForestHead> heads = cluster_votes(votes);
  if (all_votes) *all_votes = std::move(votes);
  return heads;
}

std::vector<Vote> ForestEstimator::cast_votes(const std::vector<float>& depth_mm, const Intrinsics& K) const {
  const int W = K.width, H = K.height;
  const int pw = forest_->patch_width, ph = forest_->patch_height;
  std::vector<Vote> votes;
  if (W < pw || H < ph || depth_mm.size() != std::size_t(W) * std::size_t(H)) return votes;

  // Bounding box of the valid pixels, grown by half a patch so that patch centres cover it.
  int min_x = W, min_y = H, max_x = -1, max_y = -1;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (depth_mm[std::size_t(y) * W + x] > 0.f) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
  if (max_x < 0) return votes;
  const int x_begin = std::max(0, min_x - pw / 2), y_begin = std::max(0, min_y - ph / 2);
  const int x_end = std::min(W - pw, max_x - pw / 2), y_end = std::min(H - ph, max_y - ph / 2);

  const DepthIntegral integral(depth_mm.data(), W, H);
  const int min_valid = pw * ph / 10;
  const int hw = pw / 2, hh = ph / 2;
  const float max_var = float(params_.max_variance), min_p = float(params_.prob_threshold);
  for (int py = y_begin; py <= y_end; py += params_.stride) {
    for (int px = x_begin; px <= x_end; px += params_.stride) {
      const int cx = px + hw, cy = py + hh;
      const float z = depth_mm[std::size_t(cy) * W + cx];
      if (z <= 0.f) continue;
      if (integral.valid(px, py, pw, ph) <= min_valid) continue;
      const Eigen::Vector3f p = K.unproject_optical(cx, cy, z).cast<float>();
      for (const Tree& tree : forest_->trees) {
        const Leaf& leaf = descend(tree, integral, px, py);
        if (leaf.p_head < min_p || leaf.trace > max_var) continue;
        votes.push_back({p + leaf.offset_mm, leaf.angles_deg,
                         std::sqrt(leaf.angle_sd_deg[0] * leaf.angle_sd_deg[0] +
                                   leaf.angle_sd_deg[1] * leaf.angle_sd_deg[1])});
      }
    }
  }
  return votes;
}

Eigen::Vector3d ForestEstimator::head_angles(const std::vector<Vote>& votes, const std::vector<int>& members) const {
  // Step 6: weights from the leaves' angle spreads (inverse variance plus a floor).
  const bool spread = forest_->has_angle_spread;
  const double floor2 = params_.angle_weight_floor_deg * params_.angle_weight_floor_deg;
  std::vector<int> used;
  if (spread && params_.max_angle_spread_deg > 0)
    for (int i : members)
      if (votes[i].angle_spread_deg <= params_.max_angle_spread_deg) used.push_back(i);
  if (used.empty()) used = members;
  std::vector<double> w(used.size(), 1.0);
  if (spread && params_.angle_weight_floor_deg > 0)
    for (std::size_t k = 0; k < used.size(); ++k) {
      const double s = votes[used[k]].angle_spread_deg;
      w[k] = 1.0 / (s * s + floor2);
    }
  const auto weighted_mean = [&](const Eigen::Vector3d* centre, double r2) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0;
    for (std::size_t k = 0; k < used.size(); ++k) {
      const Eigen::Vector3d a = votes[used[k]].angles_deg.cast<double>();
      if (centre && (a - *centre).squaredNorm() >= r2) continue;
      sum += w[k] * a;
      total += w[k];
    }
    return total > 0 ? Eigen::Vector3d(sum / total) : Eigen::Vector3d(centre ? *centre : Eigen::Vector3d::Zero());
  };
  Eigen::Vector3d ang = weighted_mean(nullptr, 0);
  // Step 7: the mode of the angle votes by mean shift.
  if (params_.angle_mode_radius_deg > 0) {
    const double r2 = params_.angle_mode_radius_deg * params_.angle_mode_radius_deg;
    for (int it = 0; it < params_.mean_shift_iterations; ++it) {
      const Eigen::Vector3d next = weighted_mean(&ang, r2);
      const double moved2 = (next - ang).squaredNorm();
      ang = next;
      if (moved2 < 0.01) break;
    }
  }
  return ang;
}

std::vector<ForestHead> ForestEstimator::cluster_votes(const std::vector<Vote>& votes) const {
  const float large_r = float(kAverageFaceDiameterMm / params_.larger_radius_ratio);
  const float large_r2 = large_r * large_r;
  const float ms_r = float(kAverageFaceDiameterMm / params_.smaller_radius_ratio);
  const float ms_r2 = ms_r * ms_r;

  // Greedy grouping on the running means of the head centres.
  struct Group {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    std::vector<int> members;
  };
  std::vector<Group> groups;
  for (int i = 0; i < int(votes.size()); ++i) {
    const Eigen::Vector3f& v = votes[i].centre_mm;
    Group* target = nullptr;
    for (Group& g : groups)
      if ((v - g.mean).squaredNorm() < large_r2) {
        target = &g;
        break;
      }
    if (!target) {
      if (int(groups.size()) >= params_.max_clusters) continue;
      groups.emplace_back();
      target = &groups.back();
    }
    target->members.push_back(i);
    target->sum += v.cast<double>();
    target->mean = (target->sum / double(target->members.size())).cast<float>();
  }

  const double th = vote_threshold();
  std::vector<ForestHead> heads;
  for (const Group& g : groups) {
    if (double(g.members.size()) <= th) continue;
    // Mean shift on the group's votes.
    Eigen::Vector3f centre = g.mean;
    std::vector<int> inside;
    for (int it = 0; it < params_.mean_shift_iterations; ++it) {
      inside.clear();
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i : g.members)
        if ((votes[i].centre_mm - centre).squaredNorm() < ms_r2) {
          inside.push_back(i);
          sum += votes[i].centre_mm.cast<double>();
        }
      if (inside.empty()) break;
      const Eigen::Vector3f next = (sum / double(inside.size())).cast<float>();
      const float moved2 = (next - centre).squaredNorm();
      centre = next;
      if (moved2 < 1.f) break;
    }
    if (double(inside.size()) < th || inside.empty()) continue;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    for (int i : inside) pos += votes[i].centre_mm.cast<double>();
    const Eigen::Vector3d ang = head_angles(votes, inside);
    ForestHead h;
    h.votes = int(inside.size());
    h.pose.centre_mm = pos / double(inside.size());
    h.pose.pitch_deg = ang[0];
    h.pose.yaw_deg = ang[1];
    h.pose.roll_deg = ang[2];
    if (params_.calibrate) h.pose = calibrated(h.pose, forest_->calibration);
    heads.push_back(h);
  }
  std::stable_sort(heads.begin(), heads.end(), [](const ForestHead& a, const ForestHead& b) { return a.votes > b.votes; });
  if (params_.suppress_duplicates) {
    std::vector<ForestHead> kept;
    for (const ForestHead& h : heads) {
      bool duplicate = false;
      for (const ForestHead& k : kept)
        if ((h.pose.centre_mm - k.pose.centre_mm).norm() < large_r) duplicate = true;
      if (!duplicate) kept.push_back(h);
    }
    heads.swap(kept);
  }
  return heads;
}

}  // namespace perspecta::head_pose
