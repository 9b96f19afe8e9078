// Rendering a point cloud as the depth image of a virtual pinhole camera: z-buffer
// splatting, each point drawn as a square as large as the surface patch it stands for,
// then small holes filled (paper A §III-D-2: the normalised cloud D^P is "rendered as the
// depth image the inner estimator expects").
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/image.hpp"

namespace perspecta::head_pose {

struct SplatParams {
  // Footprint of a source point (metres per metre of range): a pixel of a camera with focal
  // length f covers 1/f of its range; points are drawn as squares of side
  // footprint * range * f_virtual / depth_virtual pixels (at least one pixel).
  double footprint = 1.0 / 575.816;
  int max_splat_px = 5;       // larger squares are clamped
  int fill_holes_px = 2;      // holes up to this size (pixels) are filled from their neighbours
  double near_m = 0.1;        // points nearer to the virtual camera are dropped
};

// The z-buffer splatting of splat_depth one point at a time, for callers that make the points
// as they go (the normaliser moves each source pixel into P and draws it, with no point list).
class DepthSplatter {
 public:
  DepthSplatter(const Intrinsics& K, const SplatParams& params);
  // Draws an optical-frame point (metres) seen by the source camera at `range` metres.
  void add(const Eigen::Vector3f& p_opt, float range) {
    const float z = p_opt.z();
    if (!(z > near_) || !std::isfinite(p_opt.x()) || !std::isfinite(p_opt.y())) return;
    const float u = fx_ * p_opt.x() / z + cx_, v = fy_ * p_opt.y() / z + cy_;
    if (u < -max_px_ || v < -max_px_ || u > float(W_) + max_px_ || v > float(H_) + max_px_) return;
    // Side of the square in pixels: the surface patch the source pixel stood for, seen from here.
    const float side = std::clamp(footprint_ * range * fx_ / z, 1.f, max_px_);
    const float half = 0.5f * (side - 1.f);
    const int u0 = std::max(0, round_px(u - half)), u1 = std::min(W_ - 1, round_px(u + half));
    const int v0 = std::max(0, round_px(v - half)), v1 = std::min(H_ - 1, round_px(v + half));
    for (int y = v0; y <= v1; ++y) {
      float* row = depth_.row(y);
      for (int x = u0; x <= u1; ++x)
        if (z < row[x]) row[x] = z;
    }
  }
  // The image: pixels nothing reached are 0, small holes filled (SplatParams::fill_holes_px).
  DepthImage finish();

 private:
  // std::lround for the pixel range (half away from zero), without the libm call.
  static int round_px(float x) { return x >= 0.f ? int(x + 0.5f) : -int(0.5f - x); }
  DepthImage depth_;
  SplatParams params_;
  int W_, H_;
  float fx_, fy_, cx_, cy_, near_, max_px_, footprint_;
};

// Renders optical-frame points `p_opt` (virtual camera frame, metres) with their source
// ranges `range_src` (metres, the distance at which the source camera saw them; empty =
// use footprint at the virtual depth, i.e. a 1-pixel splat at the same resolution).
DepthImage splat_depth(const std::vector<Eigen::Vector3f>& p_opt, const std::vector<float>& range_src,
                       const Intrinsics& K, const SplatParams& params = {});

// The depth image `depth` (camera with intrinsics K_src) as seen by another camera: every
// valid pixel is back-projected, moved by T_dst_src (camera body frames, x forward) and
// splatted into K_dst. Used to move a recorded frame into a virtual robot camera.
DepthImage reproject_depth(const DepthImage& depth, const Intrinsics& K_src, const Eigen::Isometry3d& T_dst_src,
                           const Intrinsics& K_dst, SplatParams params = {});

// Fills invalid pixels that have valid neighbours on opposite sides within `radius` pixels
// (horizontally or vertically) with the nearest of those neighbours' depths; larger holes
// and the background stay invalid. In place.
void fill_small_holes(DepthImage& depth, int radius);

}  // namespace perspecta::head_pose
