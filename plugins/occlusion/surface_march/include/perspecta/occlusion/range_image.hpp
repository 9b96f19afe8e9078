// Ω as the camera saw it: the nearest depth of the cloud's points per pixel of a virtual
// pinhole camera at the camera body K (x forward, y left, z up). Clouds from one frame
// (sensor output) or from several (mapping.cloud_map, in K or R) are projected the same
// way; points behind the camera or outside the field of view are not represented.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace perspecta::occlusion {

struct RangeImageParams {
  // Angular size of a pixel at the image centre. Coarser than the sensor (Kinect: 1.9 mrad)
  // so every pixel of an observed surface holds a point.
  double pixel_rad = 0.003;
  double half_fov_h_rad = 0.70;   // about 40 degrees: the sensor's 31 degrees and a margin
  double half_fov_v_rad = 0.56;   // about 32 degrees (sensor: 24.6)
  double near_m = 0.05;           // points closer along x are ignored
  // The measured surface in a pixel spans the depths of its points within the noise band
  // band(D) = band_const_m + band_quad_per_m D² of the nearest (the march's τ by default).
  double band_const_m = 0.004;
  double band_quad_per_m = 0.004;
};

class RangeImage {
 public:
  static constexpr float kNone = std::numeric_limits<float>::infinity();   // no point in the pixel

  explicit RangeImage(const RangeImageParams& p = {});

  // Rebuilds from points in frame K (T_K_cloud maps them there). Non-finite points are
  // skipped; single-pixel holes between measured pixels take the farther neighbour.
  void build(const Eigen::Vector3f* points, std::size_t count, const Eigen::Isometry3d& T_K_cloud);

  int width() const { return width_; }
  int height() const { return height_; }
  double focal() const { return f_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  const RangeImageParams& params() const { return p_; }
  std::size_t filled() const { return filled_; }

  // A pixel: `depth` (x in K) of its nearest point, kNone when none; `back`, the farthest
  // depth of its points within band(D) of the nearest D: the measured surface in the pixel
  // spans [depth, back]. Kept in one pass over the points, so a point is dropped when a
  // nearer one arrives later beyond its band (the span is then narrower, never wider than
  // the points). back is 0 when no point is in the pixel, also where a hole was filled
  // (that depth is not a measurement).
  struct Pixel {
    float depth, back;
  };
  // No bounds check. (Depths and backs are kept in two planes: the build's passes over
  // pixels run four at a time.)
  Pixel pixel(int u, int v) const { return Pixel{depth_[at(u, v)], back_[at(u, v)]}; }
  float depth(int u, int v) const { return depth_[at(u, v)]; }
  float back(int u, int v) const { return back_[at(u, v)]; }
  const float* depths() const { return depth_.data(); }   // row by row, width() per row
  // Per pixel 1 where it has a measurement (depth() is not kNone; filled holes included), 0
  // where not, row by row: a quarter of the depths' bytes, for the march's walks through
  // blocks with holes (session 7: 0.96x the time of the same walk over depths()).
  const std::uint8_t* measured() const { return measured_.data(); }

  // The surface about pixel (u, v) (measured): the mean of the depths within `band` of the
  // pixel's own over the (2r+1)² window (the depth noise averaged down), and whether one of
  // its 8 neighbours lacks a measurement or lies farther than the band (the pixel is on
  // the rim of a nearer surface).
  struct Local {
    float depth = kNone;
    bool edge = true;
  };
  Local local(int u, int v, int r, float band) const;

  // Bounds of the depths over square blocks of pixels, at four levels: blocks of 32, 16, 8
  // and 4 pixels square (level 0 to 3), each the union of 4 blocks of the next. (Session 7:
  // with blocks of 64, 16 and 4 pixels march_line took 6,190 instructions per demo sight
  // line, with these 5,302: fewer attempts fail, docs/benchmarks/perspective.md.) For the
  // measured pixels of the block (those with a depth, filled holes included): the nearest
  // depth and the farthest of their depths and spans' backs; `holes`, whether a pixel of
  // the block has no measurement. A block without any measurement has nearest kNone and
  // farthest 0. The march skips a run of samples inside a block when the line stays in
  // front of its nearest or behind its farthest (surface_march.cpp).
  static constexpr int kLevels = 4;
  static constexpr int block_shift(int level) { return 5 - level; }
  struct Tile {
    float nearest, farthest;
    bool holes;
  };
  const Tile& block(int level, int u, int v) const { return blocks_[level][block_index(level, u, v)]; }

  // The noise band band(D) = band_const_m + band_quad_per_m D² (in double, as the march
  // computes its τ), and its limits over a block's depths [nearest, farthest]: in front,
  // min(g(nearest), g(farthest)) with g(D) = D - band(D) (concave: least at an end of the
  // interval); behind, farthest + band(farthest) (D + band(D) grows with D). Computed with
  // the blocks, so that a march whose τ is this band reads them instead of computing them
  // at every attempt to skip a block. Meaningless for a block without a measurement.
  static double noise_band(double band_const, double band_quad, double D) { return band_const + band_quad * D * D; }
  struct Limits {
    double front, back;
  };
  const Limits& limits(int level, int u, int v) const { return limits_[level][block_index(level, u, v)]; }

 private:
  RangeImageParams p_;
  int width_ = 0, height_ = 0;
  double f_ = 0, cx_ = 0, cy_ = 0;
  std::size_t block_index(int level, int u, int v) const {
    const int s = block_shift(level);
    return std::size_t(v >> s) * std::size_t(blocks_w_[level]) + std::size_t(u >> s);
  }
  std::size_t at(int u, int v) const { return std::size_t(v) * std::size_t(width_) + std::size_t(u); }

  std::vector<float> depth_, back_;
  std::vector<std::uint8_t> measured_;
  std::vector<float> band_;   // build only: the noise band of each pixel's nearest depth
  std::vector<float> row_;    // build only: one row of depths before its holes are filled
  std::vector<float> columns_;   // build only: per column of a row of blocks, their bounds
  std::size_t filled_ = 0;
  int blocks_w_[kLevels] = {}, blocks_h_[kLevels] = {};
  std::vector<Tile> blocks_[kLevels];
  std::vector<Limits> limits_[kLevels];
};

}  // namespace perspecta::occlusion
