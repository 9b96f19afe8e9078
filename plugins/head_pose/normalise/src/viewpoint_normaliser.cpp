#include "perspecta/head_pose/viewpoint_normaliser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <tbb/parallel_for.h>

#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

ViewpointNormaliser::ViewpointNormaliser(Estimator inner, NormaliserParams params)
    : ViewpointNormaliser(std::vector<Estimator>{std::move(inner)}, std::move(params)) {}

ViewpointNormaliser::ViewpointNormaliser(std::vector<Estimator> inners, NormaliserParams params)
    : inners_(std::move(inners)), params_(std::move(params)) {
  if (inners_.empty()) throw InvalidInput("viewpoint normaliser: no inner estimator");
  for (const Estimator& e : inners_)
    if (!e) throw InvalidInput("viewpoint normaliser: no inner estimator");
  if (!(params_.distance_m > 0)) throw InvalidInput("viewpoint normaliser: distance_m must be positive");
  if (params_.virtual_K.width < 1 || params_.virtual_K.height < 1)
    throw InvalidInput("viewpoint normaliser: virtual camera has no pixels");
}

Eigen::Isometry3d ViewpointNormaliser::T_R_P(const Eigen::Vector3d& anchor_R, const Eigen::Vector3d& camera_R) const {
  // Eq. 3: x_{R->P*} = h_x - d, y = h_y, z = h_z; the axes stay those of R.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector2d los = (anchor_R - camera_R).head<2>();
  if (params_.axis == ViewAxis::line_of_sight && los.norm() > 1e-6)   // turned by the anchor's azimuth
    T.linear() = Eigen::AngleAxisd(std::atan2(los.y(), los.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = anchor_R - T.linear() * Eigen::Vector3d(params_.distance_m, 0, 0);
  return T;
}

std::vector<Eigen::Vector3d> ViewpointNormaliser::head_tops(const RgbdFrame& frame) const {
  const NormaliserParams& p = params_;
  const DepthImage& D = frame.depth;
  std::vector<Eigen::Vector3d> tops;
  if (D.empty()) return tops;
  constexpr double kCell = 0.05;
  struct Cell {
    double z = -1e9;
    Eigen::Vector3d top = Eigen::Vector3d::Zero();
    bool used = false;
  };
  // A dense height map over the cells the cloud covers (every point of interest lies within
  // max_range_m of the camera, so the map is at most 2 * max_range_m / kCell a side).
  std::vector<Eigen::Vector3d> points;
  points.reserve(D.pixels() / 4);
  const Eigen::Isometry3d& T_R_K = frame.T_R_K;
  const double range2 = p.max_range_m * p.max_range_m;
  for (int v = 0; v < D.height; v += 2)
    for (int u = 0; u < D.width; u += 2) {
      const float d = D.at(u, v);
      if (!(d > 0.f) || !std::isfinite(d)) continue;
      const Eigen::Vector3d pK = optical_to_body(frame.intrinsics.unproject_optical(u, v, d));
      if (pK.squaredNorm() > range2) continue;
      const Eigen::Vector3d pR = T_R_K * pK;
      if (pR.z() < p.min_head_height_m || pR.z() > p.max_head_height_m) continue;
      points.push_back(pR);
    }
  if (points.empty()) return tops;
  int gx0 = std::numeric_limits<int>::max(), gy0 = gx0, gx1 = std::numeric_limits<int>::min(), gy1 = gx1;
  for (const Eigen::Vector3d& pR : points) {
    const int gx = int(std::floor(pR.x() / kCell)), gy = int(std::floor(pR.y() / kCell));
    gx0 = std::min(gx0, gx), gx1 = std::max(gx1, gx), gy0 = std::min(gy0, gy), gy1 = std::max(gy1, gy);
  }
  const int nx = gx1 - gx0 + 1, ny = gy1 - gy0 + 1;
  std::vector<Cell> grid(std::size_t(nx) * std::size_t(ny));
  const auto cell_at = [&](int gx, int gy) -> Cell* {
    if (gx < gx0 || gx > gx1 || gy < gy0 || gy > gy1) return nullptr;
    return &grid[std::size_t(gx - gx0) * std::size_t(ny) + std::size_t(gy - gy0)];
  };
  for (const Eigen::Vector3d& pR : points) {
    Cell& c = *cell_at(int(std::floor(pR.x() / kCell)), int(std::floor(pR.y() / kCell)));
    c.used = true;
    if (pR.z() > c.z) {
      c.z = pR.z();
      c.top = pR;
    }
  }
  // A head top stands out: every part of the cloud 22-30 cm away from it (horizontally) is
  // at least 10 cm lower (shoulders, the table) or absent, and something lower is there (a
  // body below it). The top edge of a wall or a table has neighbours as high as itself.
  std::vector<std::pair<double, Eigen::Vector3d>> candidates;
  for (int gx = gx0; gx <= gx1; ++gx)
    for (int gy = gy0; gy <= gy1; ++gy) {
      const Cell& c = *cell_at(gx, gy);
      if (!c.used) continue;
      bool top = true;
      int support = 0;
      for (int k = 0; k < 16 && top; ++k) {
        const double a = k * kPi / 8;
        for (double r : {0.22, 0.26, 0.30}) {
          const Cell* n = cell_at(gx + int(std::lround(r * std::cos(a) / kCell)), gy + int(std::lround(r * std::sin(a) / kCell)));
          if (!n || !n->used) continue;
          if (n->z > c.z - 0.10) {
            top = false;
            break;
          }
          ++support;
        }
      }
      if (top && support >= 2) candidates.emplace_back(c.z, c.top);
    }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return std::make_tuple(a.second.x(), a.second.y()) < std::make_tuple(b.second.x(), b.second.y());
  });
  for (const auto& [z, top] : candidates) {
    bool near = false;
    for (const Eigen::Vector3d& t : tops)
      if ((t.head<2>() - top.head<2>()).norm() < p.anchor_separation_m) near = true;
    if (near) continue;
    tops.push_back(top - Eigen::Vector3d(0, 0, p.head_drop_m));
    if (int(tops.size()) >= p.max_anchors) break;
  }
  return tops;
}

std::vector<Eigen::Vector3d> ViewpointNormaliser::anchors(const RgbdFrame& frame, const HeadPositions* skeleton) const {
  std::vector<Eigen::Vector3d> out;
  if (params_.mode == NormaliseMode::skeleton && skeleton && !skeleton->positions_K.empty()) {
    for (const Eigen::Vector3d& h : skeleton->positions_K)
      if (h.allFinite()) out.push_back(frame.T_R_K * h);   // h^R = T_{K->R} h^K
    if (!out.empty()) return out;
  }
  switch (params_.anchor) {
    case AnchorMode::fixed:
      out.push_back(params_.origin_R + Eigen::Vector3d(params_.distance_m, 0, 0));
      break;
    case AnchorMode::coarse: {
      const HeadPoses coarse = inners_.front()(std::make_shared<const RgbdFrame>(frame));
      for (const HeadPose& h : coarse.heads) out.push_back(frame.T_R_K * h.centre_K);
      if (out.empty()) out = head_tops(frame);
      break;
    }
    case AnchorMode::head_tops:
      out = head_tops(frame);
      break;
  }
  return out;
}

namespace {

struct PixelBox {
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;   // [u0, u1) x [v0, v1)
};

// The source pixels that can reach the virtual image: points within the crop sphere around
// the anchor and inside the virtual camera's frustum (widened by the largest splat). Both lie
// in a box of P (x along the axis, lateral half-widths from the frustum at the far end of the
// sphere); the projections of its corners bound its projection (a convex set in front of the
// camera). The whole image without a crop, or when the box reaches behind either camera.
PixelBox crop_pixels(const Intrinsics& K, int width, int height, const Eigen::Isometry3d& T_K_P,
                     const Eigen::Vector3d& anchor_P, double radius, const Intrinsics& V, int splat_px) {
  PixelBox all{0, 0, width, height};
  if (!(radius > 0) || anchor_P.x() - radius <= 1e-3) return all;
  const double far = anchor_P.x() + radius;
  const double half_y = std::min(radius, far * (std::max(V.cx, V.width - V.cx) + splat_px) / V.fx);
  const double half_z = std::min(radius, far * (std::max(V.cy, V.height - V.cy) + splat_px) / V.fy);
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner_P(c & 1 ? far : anchor_P.x() - radius, anchor_P.y() + (c & 2 ? half_y : -half_y),
                                   anchor_P.z() + (c & 4 ? half_z : -half_z));
    const Eigen::Vector3d o = body_to_optical(T_K_P * corner_P);
    if (o.z() <= 1e-3) return all;
    const Eigen::Vector2d px = K.project_optical(o);
    u0 = std::min(u0, px.x()), u1 = std::max(u1, px.x()), v0 = std::min(v0, px.y()), v1 = std::max(v1, px.y());
  }
  PixelBox b;
  b.u0 = int(std::clamp(std::floor(u0), 0.0, double(width)));
  b.u1 = int(std::clamp(std::ceil(u1) + 1, 0.0, double(width)));
  b.v0 = int(std::clamp(std::floor(v0), 0.0, double(height)));
  b.v1 = int(std::clamp(std::ceil(v1) + 1, 0.0, double(height)));
  return b;
}

}  // namespace

RgbdFrame ViewpointNormaliser::render_from(const RgbdFrame& frame, const Eigen::Isometry3d& T_P_K,
                                           const Eigen::Vector3d& anchor_K) const {
  RgbdFrame out;
  out.index = frame.index;
  out.stamp = frame.stamp;
  out.sequence = frame.sequence;
  out.intrinsics = params_.virtual_K;
  out.source = frame.source;
  const DepthImage& D = frame.depth;
  if (D.empty()) {
    out.depth = DepthImage(params_.virtual_K.width, params_.virtual_K.height, 0.f);
    return out;
  }
  SplatParams sp = params_.splat;
  sp.footprint = 1.0 / frame.intrinsics.fx;
  DepthSplatter splatter(params_.virtual_K, sp);
  const float crop2 = float(params_.crop_radius_m * params_.crop_radius_m);
  const Eigen::Matrix3f R = T_P_K.linear().cast<float>();
  const Eigen::Vector3f t = T_P_K.translation().cast<float>();
  const Eigen::Vector3f a = anchor_K.cast<float>();
  const PixelBox box = crop_pixels(frame.intrinsics, D.width, D.height, T_P_K.inverse(), T_P_K * anchor_K,
                                   params_.crop_radius_m, params_.virtual_K, params_.splat.max_splat_px);
  // Body-frame rays per column and row (p_K = d * (1, -(u - cx) / fx, -(v - cy) / fy)).
  const Intrinsics& K = frame.intrinsics;
  std::vector<float> ray_y(std::size_t(std::max(0, box.u1 - box.u0))), ray_z(std::size_t(std::max(0, box.v1 - box.v0)));
  for (int u = box.u0; u < box.u1; ++u) ray_y[std::size_t(u - box.u0)] = float(-(u - K.cx) / K.fx);
  for (int v = box.v0; v < box.v1; ++v) ray_z[std::size_t(v - box.v0)] = float(-(v - K.cy) / K.fy);
  for (int v = box.v0; v < box.v1; ++v) {
    const float* row = D.row(v);
    const float rz = ray_z[std::size_t(v - box.v0)];
    for (int u = box.u0; u < box.u1; ++u) {
      const float d = row[u];
      if (!(d > 0.f) || !std::isfinite(d)) continue;
      const Eigen::Vector3f pK(d, d * ray_y[std::size_t(u - box.u0)], d * rz);
      if (crop2 > 0 && (pK - a).squaredNorm() > crop2) continue;
      const Eigen::Vector3f pP = R * pK + t;
      splatter.add(Eigen::Vector3f(-pP.y(), -pP.z(), pP.x()), d);   // body -> optical of the virtual camera
    }
  }
  out.depth = splatter.finish();
  return out;
}

HeadPoses ViewpointNormaliser::estimate(const RgbdFrame& frame, const HeadPositions* skeleton,
                                        std::vector<NormalisedView>* views) const {
  HeadPoses out;
  out.index = frame.index;
  out.T_R_K = frame.T_R_K;
  if (frame.depth.empty()) return out;
  const Eigen::Isometry3d T_K_R = frame.T_R_K.inverse();
  const std::vector<Eigen::Vector3d> anchor_list = anchors(frame, skeleton);
  // One pass per anchor (Eq. 1, the render, the inner estimate), on the inner copies in
  // parallel; the heads are merged below in anchor order, as one copy would give them.
  std::vector<NormalisedView> passes(anchor_list.size());
  const auto pass = [&](std::size_t i, const Estimator& inner) {
    NormalisedView& v = passes[i];
    v.anchor_R = anchor_list[i];
    const Eigen::Isometry3d T_P_K = T_R_P(v.anchor_R, frame.T_R_K.translation()).inverse() * frame.T_R_K;   // Eq. 1
    v.T_K_P = T_P_K.inverse();
    v.frame = std::make_shared<const RgbdFrame>(render_from(frame, T_P_K, T_K_R * v.anchor_R));
    v.heads_P = inner(v.frame);
  };
  const std::size_t copies = std::min(inners_.size(), anchor_list.size());
  if (copies > 1) {
    tbb::parallel_for(std::size_t(0), copies, [&](std::size_t c) {
      for (std::size_t i = c; i < anchor_list.size(); i += copies) pass(i, inners_[c]);
    });
  } else {
    for (std::size_t i = 0; i < anchor_list.size(); ++i) pass(i, inners_.front());
  }
  for (NormalisedView& v : passes) {
    const Eigen::Vector3d anchor_K = T_K_R * v.anchor_R;
    for (const HeadPose& hP : v.heads_P.heads) {
      HeadPose hK = hP;                                 // Eq. 2 / Eq. 4
      hK.centre_K = v.T_K_P * hP.centre_K;
      hK.T_K_H = v.T_K_P * hP.T_K_H;
      if ((hK.centre_K - anchor_K).norm() > params_.accept_radius_m) continue;
      bool merged = false;
      for (HeadPose& k : out.heads)
        if ((k.centre_K - hK.centre_K).norm() < params_.accept_radius_m) {
          if (hK.confidence > k.confidence) k = hK;
          merged = true;
        }
      if (!merged) out.heads.push_back(hK);
    }
    if (views) views->push_back(std::move(v));
  }
  for (std::size_t i = 0; i < out.heads.size(); ++i) out.heads[i].id = int(i);
  return out;
}

}  // namespace perspecta::head_pose
