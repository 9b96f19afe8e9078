#include "perspecta/pose/rgbd_object_pose.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "perspecta/errors.hpp"

namespace perspecta::pose {

namespace {
inline bool valid_depth(float d) { return d > 0.0f && std::isfinite(d); }
}  // namespace

double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

RgbdObjectPoseEstimator::RgbdObjectPoseEstimator(RgbdPoseOptions o) : opt_(std::move(o)) {
  if (opt_.zetas.empty()) throw InvalidInput("pose.rgbd_object: zetas must not be empty");
  for (double z : opt_.zetas)
    if (!(z >= 1 && z <= 200)) throw InvalidInput("pose.rgbd_object: every zeta must be in [1, 200] pixels");
  if (!(opt_.gaussian_sigma_px >= 0) || opt_.gaussian_sigma_px > 20)
    throw InvalidInput("pose.rgbd_object: gaussian_sigma_px must be in [0, 20]");
  if (opt_.gaussian_sigma_px > 0) {
    const int r = int(std::ceil(3 * opt_.gaussian_sigma_px));
    kernel_.resize(std::size_t(2 * r + 1));
    double sum = 0;
    for (int k = -r; k <= r; ++k) {
      const double g = std::exp(-0.5 * k * k / (opt_.gaussian_sigma_px * opt_.gaussian_sigma_px));
      kernel_[std::size_t(k + r)] = float(g);
      sum += g;
    }
    for (auto& g : kernel_) g = float(g / sum);
  }
}

RgbdPoseResult RgbdObjectPoseEstimator::estimate(const DepthImage& depth, const Intrinsics& K, const Rect& box,
                                                 const Eigen::Vector2d& point) {
  if (depth.empty()) throw InvalidInput("pose.rgbd_object: the frame has no depth image");
  if (K.width != depth.width || K.height != depth.height)
    throw InvalidInput("pose.rgbd_object: intrinsics are for " + std::to_string(K.width) + "x" +
                       std::to_string(K.height) + " but the depth image is " + std::to_string(depth.width) + "x" +
                       std::to_string(depth.height));
  RgbdPoseResult res;
  if (!point.allFinite() || point.x() < 0 || point.y() < 0 || point.x() > depth.width - 1 ||
      point.y() > depth.height - 1) {
    res.reason = "tracked point outside the image";
    return res;
  }
  const int ui = int(std::lround(point.x())), vi = int(std::lround(point.y()));
  const double zeta_max = *std::max_element(opt_.zetas.begin(), opt_.zetas.end());
  const int kr = kernel_.empty() ? 0 : int(kernel_.size() / 2);

  // Region of interest: the box with a margin and every point Eq. 7-8 may read.
  const double bx = std::isfinite(box.x) ? box.x : point.x(), by = std::isfinite(box.y) ? box.y : point.y();
  const double bw = std::isfinite(box.width) ? std::max(0.0, box.width) : 0.0;
  const double bh = std::isfinite(box.height) ? std::max(0.0, box.height) : 0.0;
  const int reach = int(std::ceil(zeta_max)) + 1;
  const int x0 = std::max(0, std::min(int(std::floor(bx - opt_.mask_margin * bw)), ui - reach));
  const int y0 = std::max(0, std::min(int(std::floor(by - opt_.mask_margin * bh)), vi - reach));
  const int x1 = std::min(depth.width - 1, std::max(int(std::ceil(bx + bw * (1 + opt_.mask_margin))), ui + reach));
  const int y1 = std::min(depth.height - 1, std::max(int(std::ceil(by + bh * (1 + opt_.mask_margin))), vi + reach));
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  const std::size_t n = std::size_t(w) * h;

  // The weight mask (Eq. 3) around the feature: the connected part of the depth band
  // [z0 - delta_near, z0 + delta_far] that holds it, z0 the median raw depth there.
  auto raw = [&](int x, int y) { return depth.at(x0 + x, y0 + y); };
  float window[25];
  int nw = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = ui + dx, y = vi + dy;
      if (x >= 0 && y >= 0 && x < depth.width && y < depth.height && valid_depth(depth.at(x, y)))
        window[nw++] = depth.at(x, y);
    }
  if (nw == 0) {
    res.reason = "no depth at the tracked point";
    return res;
  }
  std::nth_element(window, window + nw / 2, window + nw);
  const double z0 = window[nw / 2];
  const float lo = float(z0 - opt_.delta_near_m), hi = float(z0 + opt_.delta_far_m);
  auto in_band = [&](int x, int y) {
    const float d = raw(x, y);
    return valid_depth(d) && d >= lo && d <= hi;
  };
  mask_.assign(n, 0);
  int seed = -1;
  for (int r = 0; r <= 3 && seed < 0; ++r)
    for (int dy = -r; dy <= r && seed < 0; ++dy)
      for (int dx = -r; dx <= r && seed < 0; ++dx) {
        const int x = ui - x0 + dx, y = vi - y0 + dy;
        if (x >= 0 && y >= 0 && x < w && y < h && in_band(x, y)) seed = y * w + x;
      }
  if (seed < 0) {
    res.reason = "no object pixels in the depth band at the tracked point";
    return res;
  }
  stack_.clear();
  stack_.reserve(n);
  stack_.push_back(seed);
  mask_[std::size_t(seed)] = 1;
  double m00 = 0, mu = 0, mv = 0, muu = 0, mvv = 0, muv = 0;
  while (!stack_.empty()) {
    const int i = stack_.back();
    stack_.pop_back();
    const int x = i % w, y = i / w;
    m00 += 1;
    mu += x;
    mv += y;
    muu += double(x) * x;
    mvv += double(y) * y;
    muv += double(x) * y;
    const int nb[4] = {x > 0 ? i - 1 : -1, x + 1 < w ? i + 1 : -1, y > 0 ? i - w : -1, y + 1 < h ? i + w : -1};
    for (int j : nb)
      if (j >= 0 && !mask_[std::size_t(j)] && in_band(j % w, j / w)) {
        mask_[std::size_t(j)] = 1;
        stack_.push_back(j);
      }
  }
  res.mask_pixels = int(m00);
  // Principal axis of the mask: alpha from its second central moments (image u right, v down).
  mu /= m00;
  mv /= m00;
  const double c20 = muu / m00 - mu * mu, c02 = mvv / m00 - mv * mv, c11 = muv / m00 - mu * mv;
  res.alpha_rad = 0.5 * std::atan2(2 * c11, c20 - c02);

  // Gaussian filtering of the depth, normalised over the object's (mask) pixels only, so
  // neither holes nor the background across the object's border pull the depth.
  auto on_object = [&](int x, int y) { return mask_[std::size_t(y) * w + x] != 0; };
  filtered_.assign(n, 0.0f);
  if (kr == 0) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (on_object(x, y)) filtered_[std::size_t(y) * w + x] = raw(x, y);
  } else {
    tmp_num_.assign(n, 0.0f);
    tmp_den_.assign(n, 0.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float num = 0, den = 0;
        for (int k = -kr; k <= kr; ++k) {
          const int xx = x + k;
          if (xx < 0 || xx >= w || !on_object(xx, y)) continue;
          num += kernel_[std::size_t(k + kr)] * raw(xx, y);
          den += kernel_[std::size_t(k + kr)];
        }
        tmp_num_[std::size_t(y) * w + x] = num;
        tmp_den_[std::size_t(y) * w + x] = den;
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!on_object(x, y)) continue;
        float num = 0, den = 0;
        for (int k = -kr; k <= kr; ++k) {
          const int yy = y + k;
          if (yy < 0 || yy >= h) continue;
          num += kernel_[std::size_t(k + kr)] * tmp_num_[std::size_t(yy) * w + x];
          den += kernel_[std::size_t(k + kr)] * tmp_den_[std::size_t(yy) * w + x];
        }
        filtered_[std::size_t(y) * w + x] = den > 0 ? num / den : 0.0f;
      }
  }
  auto filt = [&](int u, int v) -> float {
    if (u < x0 || u > x1 || v < y0 || v > y1) return 0.0f;
    return filtered_[std::size_t(v - y0) * w + (u - x0)];
  };

  // Eq. 6: the object frame's origin at the feature.
  const double zf = filt(ui, vi);
  const double z = zf > 0 ? zf : z0;
  res.p_optical = K.unproject_optical(point.x(), point.y(), z);

  // A zeta end point must have depth; with skip_outside_mask it must also be on the object.
  // (Off the object the filtered depth is undefined, so the raw depth is used there.)
  auto depth_at = [&](int u, int v) -> double {
    if (u < x0 || u > x1 || v < y0 || v > y1) return 0.0;
    const float f = filt(u, v);
    if (f > 0) return f;
    const float d = depth.at(u, v);
    return valid_depth(d) ? d : 0.0;
  };
  auto usable = [&](int u, int v) {
    if (!(depth_at(u, v) > 0)) return false;
    return !opt_.skip_outside_mask || mask_[std::size_t(v - y0) * w + (u - x0)] != 0;
  };
  auto w3 = [&](int u, int v) { return K.unproject_optical(u, v, depth_at(u, v)); };
  const Eigen::Vector3d P = K.unproject_optical(ui, vi, z);

  // Eq. 7, averaged over zeta: o_z = (w(u + z, v) - w(u, v)) x (w(u, v - z) - w(u, v)).
  Eigen::Vector3d oz = Eigen::Vector3d::Zero();
  for (double zeta : opt_.zetas) {
    const int zs = int(std::lround(zeta));
    if (!usable(ui + zs, vi) || !usable(ui, vi - zs)) continue;
    const Eigen::Vector3d c = (w3(ui + zs, vi) - P).cross(w3(ui, vi - zs) - P);
    if (c.norm() < 1e-12) continue;
    oz += c.normalized();
    ++res.normals_used;
  }
  if (res.normals_used == 0 || oz.norm() < 1e-9) {
    res.reason = "no surface normal: the zeta neighbours leave the object or have no depth";
    return res;
  }
  oz.normalize();

  Eigen::Vector3d ox = Eigen::Vector3d::Zero();
  if (opt_.axis == PoseAxis::surface) {
    // Principal axis of the mask's 3-D points within the plane normal to o_z.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    int m = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float f = filtered_[std::size_t(y) * w + x];
        if (!on_object(x, y) || !(f > 0)) continue;
        const Eigen::Vector3d q = K.unproject_optical(x0 + x, y0 + y, f);
        mean += q;
        cov += q * q.transpose();
        ++m;
      }
    if (m >= 3) {
      mean /= m;
      cov = cov / m - mean * mean.transpose();
      const Eigen::Matrix3d Pn = Eigen::Matrix3d::Identity() - oz * oz.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Pn * cov * Pn);
      ox = eig.eigenvectors().col(2);
      if (ox.x() < 0) ox = -ox;   // as Eq. 8: toward increasing u
      res.axes_used = 1;
    }
  } else {
    // Eq. 8, averaged over zeta, along the unit direction of the principal axis.
    const double ca = std::cos(res.alpha_rad), sa = std::sin(res.alpha_rad);
    for (double zeta : opt_.zetas) {
      const int u = int(std::lround(ui + zeta * ca)), v = int(std::lround(vi + zeta * sa));
      if ((u == ui && v == vi) || !usable(u, v)) continue;
      const Eigen::Vector3d d = w3(u, v) - P;
      if (d.norm() < 1e-12) continue;
      ox += d.normalized();
      ++res.axes_used;
    }
  }
  ox -= ox.dot(oz) * oz;   // Gram-Schmidt: keep R a rotation
  if (res.axes_used == 0 || ox.norm() < 1e-9) {
    res.reason = "no in-plane axis: the principal-axis neighbours leave the object or have no depth";
    return res;
  }
  ox.normalize();
  const Eigen::Vector3d oy = oz.cross(ox);
  res.R_optical_O.col(0) = ox;
  res.R_optical_O.col(1) = oy;
  res.R_optical_O.col(2) = oz;

  // Optical -> camera body frame K.
  res.T_K_O.linear() = R_body_optical() * res.R_optical_O;
  res.T_K_O.translation() = R_body_optical() * res.p_optical;
  const Eigen::Vector3d ypr = ypr_from_rotation(res.T_K_O.linear());
  res.rpy = {ypr[2], ypr[1], ypr[0]};
  res.valid = true;
  return res;
}

}  // namespace perspecta::pose
