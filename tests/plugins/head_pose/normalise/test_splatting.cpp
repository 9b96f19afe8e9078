#include <gtest/gtest.h>

#include <random>

#include <vector>

#include "perspecta/head_pose/depth_splatting.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;

namespace {
const Intrinsics kK{100, 100, 50, 40, 101, 81};
}

TEST(DepthSplatting, PointsLandOnTheirPixelsWithTheirDepth) {
  std::vector<Eigen::Vector3f> p = {{0, 0, 2}, {0.2f, -0.1f, 1}};
  SplatParams sp;
  sp.footprint = 0.0;   // one pixel each
  sp.fill_holes_px = 0;
  const DepthImage d = splat_depth(p, {}, kK, sp);
  EXPECT_FLOAT_EQ(d.at(50, 40), 2.f);
  EXPECT_FLOAT_EQ(d.at(70, 30), 1.f);
  int valid = 0;
  for (float z : d.data) valid += z > 0;
  EXPECT_EQ(valid, 2);
}

TEST(DepthSplatting, NearestPointWinsAndPointsBehindAreDropped) {
  std::vector<Eigen::Vector3f> p = {{0, 0, 2}, {0, 0, 1.5f}, {0, 0, 3}, {0, 0, -1}, {0, 0, 0.05f}};
  SplatParams sp;
  sp.footprint = 0;
  sp.fill_holes_px = 0;
  const DepthImage d = splat_depth(p, {}, kK, sp);
  EXPECT_FLOAT_EQ(d.at(50, 40), 1.5f);
}

TEST(DepthSplatting, SplatsCoverTheSurfaceSeenCloser) {
  // A plane seen by a camera with f = 100 at 2 m, one point per source pixel (2 cm apart),
  // rendered at 1 m: each point must cover 2x2 pixels, so the plane has no holes.
  std::vector<Eigen::Vector3f> p;
  std::vector<float> range;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      p.emplace_back(i * 0.02f, j * 0.02f, 1.0f);
      range.push_back(2.0f);
    }
  SplatParams sp;
  sp.footprint = 1.0 / 100;
  sp.fill_holes_px = 0;
  const DepthImage d = splat_depth(p, range, kK, sp);
  for (int v = 40 - 18; v <= 40 + 18; ++v)
    for (int u = 50 - 18; u <= 50 + 18; ++u) ASSERT_FLOAT_EQ(d.at(u, v), 1.0f) << u << "," << v;
  // Without the footprint, the same points leave holes between them.
  sp.footprint = 0;
  const DepthImage sparse = splat_depth(p, range, kK, sp);
  EXPECT_FLOAT_EQ(sparse.at(51, 40), 0.f);
}

TEST(DepthSplatting, SmallHolesAreFilledLargeOnesAndEdgesAreNot) {
  DepthImage d(20, 10, 1.0f);
  d.at(5, 5) = 0;                              // a one-pixel hole
  for (int u = 10; u < 20; ++u) d.at(u, 2) = 0;   // reaches the border: an edge, not a hole
  for (int u = 0; u < 20; ++u) d.at(u, 8) = 0;
  d.at(3, 0) = 0;
  fill_small_holes(d, 2);
  EXPECT_FLOAT_EQ(d.at(5, 5), 1.f);
  EXPECT_FLOAT_EQ(d.at(15, 2), 1.f);   // filled from above and below
  DepthImage e(30, 10, 1.0f);
  for (int u = 5; u < 15; ++u)
    for (int v = 0; v < 10; ++v) e.at(u, v) = 0;   // 10 px wide gap: stays
  fill_small_holes(e, 2);
  EXPECT_FLOAT_EQ(e.at(10, 5), 0.f);
  // Across a depth jump (two different surfaces) nothing is invented.
  DepthImage f(10, 1, 1.0f);
  for (int u = 5; u < 10; ++u) f.at(u, 0) = 2.0f;
  f.at(5, 0) = 0;
  fill_small_holes(f, 2);
  EXPECT_FLOAT_EQ(f.at(5, 0), 0.f);
}

// The running-index hole filling against the definition (probe each direction up to the
// radius), on random sparse images with holes of every size.
TEST(DepthSplatting, HoleFillingMatchesTheDefinition) {
  std::mt19937 g(11);
  std::uniform_real_distribution<float> depth(0.8f, 1.2f), keep(0.f, 1.f);
  for (int trial = 0; trial < 20; ++trial) {
    DepthImage d(37, 23, 0.f);
    const float density = 0.2f + 0.04f * float(trial);
    for (float& z : d.data) z = keep(g) < density ? depth(g) : 0.f;
    const int radius = 1 + trial % 3;
    DepthImage want = d;
    const auto probe = [&](int u, int v, int du, int dv) {
      for (int k = 1; k <= radius; ++k) {
        if (!d.contains(u + k * du, v + k * dv)) return 0.f;
        if (d.at(u + k * du, v + k * dv) > 0.f) return d.at(u + k * du, v + k * dv);
      }
      return 0.f;
    };
    const auto agree = [](float a, float b) { return a > 0.f && b > 0.f && std::abs(a - b) < 0.05f * std::min(a, b); };
    for (int v = 0; v < d.height; ++v)
      for (int u = 0; u < d.width; ++u) {
        if (d.at(u, v) > 0.f) continue;
        float best = 0.f;
        const float l = probe(u, v, -1, 0), r = probe(u, v, 1, 0), t = probe(u, v, 0, -1), b = probe(u, v, 0, 1);
        if (agree(l, r)) best = std::min(l, r);
        if (agree(t, b)) best = best > 0.f ? std::min(best, std::min(t, b)) : std::min(t, b);
        if (best > 0.f) want.at(u, v) = best;
      }
    fill_small_holes(d, radius);
    EXPECT_EQ(d.data, want.data) << "trial " << trial;
  }
}
