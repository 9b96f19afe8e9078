// The surface march (occlusion.surface_march): crossings of a continuous surface block,
// edges do not, unobserved space is flagged, the person's and the target's own zones.
#define PERSPECTA_CONFORMANCE_HELPERS_ONLY
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "perspecta/occlusion/surface_march.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/testing/conformance/occlusion_tracer.hpp"

using namespace perspecta;
using namespace perspecta::occlusion;
using perspecta::testing::conformance::add_sphere;
using perspecta::testing::conformance::add_wall_x;
using perspecta::testing::conformance::make_head;

namespace {
// The one-pass span rule written sample by sample (point x into pixel px, band(D) = bc +
// bq D²): a first point opens the span; a nearer one keeps the back if within its band,
// else the old nearest if within, else itself; a farther one within the nearest's band
// widens the back.
void sequential_span(RangeImage::Pixel& px, float x, float bc, float bq) {
  if (px.depth == RangeImage::kNone) {
    px.depth = px.back = x;
  } else if (x < px.depth) {
    const float band = bc + bq * x * x;
    px.back = px.back - x <= band ? px.back : px.depth - x <= band ? px.depth : x;
    px.depth = x;
  } else if (x - px.depth <= bc + bq * px.depth * px.depth) {
    px.back = std::max(px.back, x);
  }
}

// A board at x = 1.5 (y in [-0.2, 0.2], z in [-0.3, 0.1]) in front of a far wall at x = 3,
// seen by the camera at the origin of K.
RangeImage board_scene() {
  PointCloud c;
  add_wall_x(c, 1.5, -0.2, 0.2, -0.3, 0.1, 0.003);
  add_wall_x(c, 3.0, -1.5, 1.5, -1.2, 0.8, 0.006);
  RangeImage img;
  img.build(c.points.data(), c.points.size(), Eigen::Isometry3d::Identity());
  return img;
}
}  // namespace

TEST(SurfaceMarch, CrossingTheBoardBlocksAndEndsOnIt) {
  const RangeImage img = board_scene();
  // From beside the camera, behind the board's shadow to in front of it: through the board.
  const MarchResult r = march_line(img, {2.2, 0.05, -0.1}, {0.8, -0.05, -0.1}, {});
  EXPECT_FALSE(r.visible);
  EXPECT_NEAR(r.end.x(), 1.5, 0.05);
}

TEST(SurfaceMarch, PassingBesideTheBoardsEdgeIsVisible) {
  const RangeImage img = board_scene();
  // 3 cm beside the edge at y = 0.2 where the line crosses x = 1.5.
  const MarchResult r = march_line(img, {2.2, 0.23, -0.1}, {0.8, 0.23, -0.1}, {});
  EXPECT_TRUE(r.visible);
  EXPECT_TRUE(r.unknown) << "part of the line lies in the board's shadow";
  // 3 cm above the top edge.
  EXPECT_TRUE(march_line(img, {2.2, 0.0, 0.13}, {0.8, 0.0, 0.13}, {}).visible);
  // 3 cm inside the edges: blocked.
  EXPECT_FALSE(march_line(img, {2.2, 0.17, -0.1}, {0.8, 0.17, -0.1}, {}).visible);
  EXPECT_FALSE(march_line(img, {2.2, 0.0, 0.07}, {0.8, 0.0, 0.07}, {}).visible);
}

TEST(SurfaceMarch, ALineInFrontOfEverythingIsVisibleAndObserved) {
  const RangeImage img = board_scene();
  const MarchResult r = march_line(img, {1.2, 0.5, 0.0}, {1.0, -0.5, -0.2}, {});
  EXPECT_TRUE(r.visible);
  EXPECT_FALSE(r.unknown);
  EXPECT_NEAR(r.unobserved_m, 0.0, 1e-9);
}

TEST(SurfaceMarch, OutsideTheImageIsUnobservedAndAssumedFree) {
  const RangeImage img = board_scene();
  const MarchResult behind_camera = march_line(img, {-1.0, 0.0, 0.0}, {-2.0, 0.5, 0.0}, {});
  EXPECT_TRUE(behind_camera.visible);
  EXPECT_TRUE(behind_camera.unknown);
  EXPECT_NEAR(behind_camera.unobserved_m, std::sqrt(1.25), 1e-9);
  // An empty image: everything unobserved.
  RangeImage empty;
  empty.build(nullptr, 0, Eigen::Isometry3d::Identity());
  EXPECT_EQ(empty.filled(), 0u);
  const MarchResult e = march_line(empty, {2.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {});
  EXPECT_TRUE(e.visible);
  EXPECT_TRUE(e.unknown);
}

TEST(SurfaceMarch, FarEndsCostNoMoreThanTheImage) {
  const RangeImage img = board_scene();
  const MarchResult far = march_line(img, {1e300, 0.0, -1e299}, {0.8, 0.0, -0.1}, {});
  EXPECT_FALSE(far.visible) << "through the board";
  EXPECT_LE(far.samples, img.width() + img.height());
  // Non-finite input: visible, nothing marched.
  const double nan = std::nan("");
  EXPECT_EQ(march_line(img, {nan, 0, 0}, {1, 0, 0}, {}).samples, 0);
}

TEST(SurfaceMarch, TheThicknessPriorBlocksJustBehindAContinuousSurface) {
  const RangeImage img = board_scene();
  // Behind the board (x = 1.5) by 2 cm, parallel to it, well inside its silhouette: inside
  // the solid it bounds.
  SurfaceMarchParams p;
  const MarchResult inside = march_line(img, {1.52, 0.1, -0.1}, {1.52, -0.1, -0.1}, p);
  EXPECT_FALSE(inside.visible);
  EXPECT_NEAR(inside.end.x(), 1.52, 1e-6);
  // 20 cm behind it: the camera's shadow, unobserved, assumed free and flagged.
  const MarchResult shadow = march_line(img, {1.7, 0.1, -0.1}, {1.7, -0.1, -0.1}, p);
  EXPECT_TRUE(shadow.visible);
  EXPECT_TRUE(shadow.unknown);
  // Without the prior, 2 cm behind is shadow too.
  p.thickness_m = 0.0;
  EXPECT_TRUE(march_line(img, {1.52, 0.1, -0.1}, {1.52, -0.1, -0.1}, p).visible);
}

TEST(SurfaceMarch, TheThicknessPriorIsNotAppliedOnARim) {
  const RangeImage img = board_scene();
  // 2 cm behind the board and along its top edge (z = 0.1), in the rim's pixels: the
  // board's solid may taper there, so only the shadow is known.
  const double f = img.focal();
  const double z_rim = 0.1 - 0.5 / f * 1.52;   // half a pixel below the top edge
  const MarchResult r = march_line(img, {1.52, 0.1, z_rim}, {1.52, -0.1, z_rim}, {});
  EXPECT_TRUE(r.visible);
}

TEST(SurfaceMarch, ACrossingInsideTheTargetsZoneIsTheTargetsOnlyIfNoFreeSpaceFollows) {
  const RangeImage img = board_scene();
  // The target 8 cm in front of the board (camera side), its zone 12 cm: the line crosses
  // the board inside the zone, then runs in front of it to the centre: another's surface.
  // (Zone 0.2 m: the thickness prior's first hit, 1.54 m, lies inside it too.)
  const MarchResult board = march_line(img, {2.2, 0.0, -0.1}, {1.42, 0.0, -0.1}, {}, 0.2);
  EXPECT_FALSE(board.visible);
  EXPECT_NEAR(board.end.x(), 1.53, 0.04);
  // The target 4 cm behind the board's surface (inside the solid the board bounds, as an
  // object's centre lies behind its own surface): reached.
  EXPECT_TRUE(march_line(img, {0.8, 0.0, -0.1}, {1.54, 0.0, -0.1}, {}, 0.12).visible);
}

TEST(SurfaceMarch, ALineAlongTheCamerasRayMeetsTheSurfaceInsideOnePixel) {
  const RangeImage img = board_scene();
  // From the camera's centre through the board: every sample in one or two pixels.
  const MarchResult r = march_line(img, {0.3, 0.0, -0.01}, {2.5, 0.0, -0.07}, {});
  EXPECT_FALSE(r.visible);
  EXPECT_NEAR(r.end.x(), 1.5, 0.1);
}

TEST(SurfaceMarch, SkippingEmptyTilesGivesTheSampleBySampleAnswers) {
  PointCloud c;
  add_wall_x(c, 1.5, -0.2, 0.2, -0.3, 0.1, 0.003);
  add_wall_x(c, 3.0, -1.5, 1.5, -1.2, 0.8, 0.006);
  add_sphere(c, {1.2, 0.3, -0.2}, 0.08, 4000);
  RangeImage img;
  img.build(c.points.data(), c.points.size(), Eigen::Isometry3d::Identity());
  SurfaceMarchParams fast, reference;
  reference.skip_empty = false;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> x(0.6, 3.2), y(-1.0, 1.0), z(-0.8, 0.6);
  int occluded = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d a(x(rng), y(rng), z(rng)), b(x(rng), y(rng), z(rng));
    const MarchResult f = march_line(img, a, b, fast, 0.05), s = march_line(img, a, b, reference, 0.05);
    ASSERT_EQ(f.visible, s.visible) << i;
    ASSERT_EQ(f.unknown, s.unknown) << i;
    ASSERT_LT((f.end - s.end).norm(), 1e-9) << i;
    occluded += !f.visible;
  }
  EXPECT_GT(occluded, 300);
  EXPECT_LT(occluded, 2700);
}

TEST(SurfaceMarchTracer, OnlyTheJudgedPartCounts) {
  // The board is 0.1 m in front of the nose tip: inside the person's body zone.
  PointCloud c;
  add_wall_x(c, 1.5, -0.2, 0.2, -0.3, 0.1, 0.003);
  SurfaceMarchTracer t;
  t.prepare(c);
  SightQuery q;
  const HeadPose h = make_head(0, {1.6, 0.0, -0.1}, {-1, 0, 0});
  q.from_K = h.nose_K();
  q.to_K = {0.6, 0.0, -0.1};
  q.T_K_H = h.T_K_H;
  EXPECT_TRUE(t.trace(q).visible);
  q.from_K = {2.2, 0.0, -0.1};
  q.T_K_H.translation() = q.from_K;
  EXPECT_FALSE(t.trace(q).visible);
}

TEST(JudgedPart, SkipsTheHeadTheBodyAndTheTargetsZone) {
  TraceParams p;
  SightQuery q;
  const HeadPose h = make_head(0, {2.0, 0.0, 0.4}, {-1.0, 0.0, -0.6});
  q.from_K = h.nose_K();
  q.to_K = {1.0, 0.0, -0.2};
  q.target_radius = 0.05;
  q.T_K_H = h.T_K_H;
  const double length = (q.to_K - q.from_K).norm();
  const JudgedPart j = judged_part(q, Eigen::Vector3d::UnitZ(), p, 0.25, deg2rad(120));
  EXPECT_FALSE(j.through_own_head);
  // The body cylinder (0.25 m about the centre 0.1 m behind the nose) is left after 0.15 m
  // horizontally; the target zone is 0.07 m.
  const double horizontal = std::hypot(q.to_K.x() - q.from_K.x(), q.to_K.y() - q.from_K.y());
  EXPECT_NEAR(j.begin_m, 0.15 / horizontal * length, 1e-9);
  EXPECT_NEAR(j.end_m, 0.07, 1e-9);
  EXPECT_FALSE(j.empty(length));
  // Backwards from the nose: through the person's own head.
  q.to_K = q.from_K + Eigen::Vector3d(1.0, 0.0, 0.1);
  EXPECT_TRUE(judged_part(q, Eigen::Vector3d::UnitZ(), p, 0.25, deg2rad(120)).through_own_head);
}

TEST(VisibilityMessage, UnknownFlagIsInJsonAndHashOnlyWhenSet) {
  VisibilityMatrix m;
  m.heads = 1, m.objects = 1;
  m.head_ids = {0}, m.object_ids = {0}, m.object_labels = {"cup"};
  m.traces.resize(1);
  m.traces[0].visible = true;
  nlohmann::json before;
  m.to_json(before);
  const std::uint64_t hash_before = m.content_hash();
  EXPECT_FALSE(before["traces"][0][0].contains("unknown")) << before.dump();
  m.traces[0].unknown = true;
  nlohmann::json after;
  m.to_json(after);
  EXPECT_TRUE(after["traces"][0][0].value("unknown", false)) << after.dump();
  EXPECT_NE(m.content_hash(), hash_before);
  m.traces[0].unknown = false;
  EXPECT_EQ(m.content_hash(), hash_before);
}

// Issue 12, real-cloud bound: a line through a measured point is blocked, also where it only
// touches the surface there (tangent, on the rim next to unmeasured pixels) and does not pass
// from in front of it to behind it; a line a few millimetres in front of the same points is not.
TEST(SurfaceMarch, ALineThroughAMeasuredPointIsBlockedEvenWhereItOnlyTouches) {
  // One point alone at (2, 0, 0): no surface to cross, nothing around it measured.
  PointCloud c;
  c.points.emplace_back(2.0f, 0.0f, 0.0f);
  RangeImage img;
  img.build(c.points.data(), c.points.size(), Eigen::Isometry3d::Identity());
  const RangeImage::Pixel& px = img.pixel(int(img.cx()), int(img.cy()));
  EXPECT_FLOAT_EQ(px.depth, 2.0f);
  EXPECT_FLOAT_EQ(px.back, 2.0f);
  // Across the camera's ray through the point (at constant depth), and obliquely.
  const MarchResult across = march_line(img, {2.0, 0.5, 0.0}, {2.0, -0.5, 0.0}, {});
  EXPECT_FALSE(across.visible);
  EXPECT_NEAR((across.end - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 0.0, 0.01);
  EXPECT_FALSE(march_line(img, {2.3, 0.4, 0.1}, {1.7, -0.4, -0.1}, {}).visible);
  // 5 mm in front of the point: the pixel holds only that point, the line misses it.
  EXPECT_TRUE(march_line(img, {1.995, 0.5, 0.0}, {1.995, -0.5, 0.0}, {}).visible);
  // Inside the target's zone the point may be the target's own surface: reached.
  EXPECT_TRUE(march_line(img, {2.0, 0.5, 0.0}, {2.0, -0.01, 0.0}, {}, 0.03).visible);
}

TEST(SurfaceMarch, APixelSpansItsPointsWithinTheNoiseBand) {
  // Three points in one pixel: 2.000 and 2.006 (within τ(2) = 8 mm) and 2.5 (another surface).
  PointCloud c;
  for (float x : {2.5f, 2.006f, 2.0f}) c.points.emplace_back(x, 0.0f, 0.0f);
  RangeImage img;
  img.build(c.points.data(), c.points.size(), Eigen::Isometry3d::Identity());
  const RangeImage::Pixel& px = img.pixel(int(img.cx()), int(img.cy()));
  EXPECT_FLOAT_EQ(px.depth, 2.0f);
  EXPECT_FLOAT_EQ(px.back, 2.006f);
  // A filled single-pixel hole has a depth but no point.
  PointCloud h;
  h.points.emplace_back(2.0f, 0.009f, 0.0f);    // u = cx - 1.5 (pixels are 6 mm wide at 2 m)
  h.points.emplace_back(2.0f, -0.003f, 0.0f);   // u = cx + 0.5: the hole between at cx - 1
  RangeImage hole;
  hole.build(h.points.data(), h.points.size(), Eigen::Isometry3d::Identity());
  int filled = 0;
  for (int u = int(hole.cx()) - 3; u <= int(hole.cx()) + 3; ++u) {
    const RangeImage::Pixel& q = hole.pixel(u, int(hole.cy()));
    if (q.depth != RangeImage::kNone && q.back == 0.0f) ++filled;
  }
  EXPECT_EQ(hole.filled(), 3u);
  EXPECT_EQ(filled, 1);
}

TEST(RangeImage, TheBranchFreeBuildKeepsTheSequentialSpans) {
  // Many noisy points per pixel in a random order (two surfaces 3 cm apart, holes), against
  // the one-pass rule written sample by sample: a first point opens the span; a nearer one
  // keeps the back if within its band, else the old nearest if within, else itself; a
  // farther one within the nearest's band widens the back.
  PointCloud c;
  std::mt19937_64 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.006f);
  std::uniform_real_distribution<float> y(-0.8f, 0.8f), z(-0.6f, 0.6f), pick(0.0f, 1.0f);
  for (int i = 0; i < 200000; ++i) {
    const float yy = y(rng), zz = z(rng);
    if (std::abs(yy - 0.3f) < 0.05f) continue;   // a strip without points
    c.points.emplace_back((pick(rng) < 0.3f ? 2.03f : 2.0f) + noise(rng), yy, zz);
  }
  c.points.emplace_back(std::nanf(""), 0.0f, 0.0f);
  RangeImage img;
  img.build(c.points.data(), c.points.size(), Eigen::Isometry3d::Identity());
  const RangeImageParams p;
  std::vector<RangeImage::Pixel> ref(std::size_t(img.width()) * std::size_t(img.height()), {RangeImage::kNone, 0.0f});
  const float bc = float(p.band_const_m), bq = float(p.band_quad_per_m), f = float(img.focal());
  for (const auto& q : c.points) {
    if (!(q.x() > float(p.near_m))) continue;
    const float u = float(img.cx()) - f * q.y() / q.x(), v = float(img.cy()) - f * q.z() / q.x();
    if (!(u >= 0 && u < float(img.width()) && v >= 0 && v < float(img.height()))) continue;
    RangeImage::Pixel& px = ref[std::size_t(v) * std::size_t(img.width()) + std::size_t(u)];
    sequential_span(px, q.x(), bc, bq);
  }
  int pixels = 0, wide = 0, differ = 0;
  for (int v = 0; v < img.height(); ++v)
    for (int u = 0; u < img.width(); ++u) {
      const RangeImage::Pixel& r = ref[std::size_t(v) * std::size_t(img.width()) + std::size_t(u)];
      if (r.depth == RangeImage::kNone) continue;   // holes may be filled from neighbours
      ++pixels;
      wide += r.back > r.depth;
      differ += img.pixel(u, v).depth != r.depth || img.pixel(u, v).back != r.back;
    }
  EXPECT_GT(pixels, 20000);
  EXPECT_GT(wide, pixels / 4);   // the span rule is exercised
  EXPECT_EQ(differ, 0);
}

TEST(RangeImage, TheBuildIsThePixelByPixelReference) {
  // The build projects four points at a time and fills holes and bounds blocks four pixels
  // at a time; against the same rules written pixel by pixel: the spans (sequential rule),
  // single-pixel holes filled in place along rows and then across them, every block's
  // nearest, farthest and holes from its own pixels (and its noise band's limits), the
  // count of pixels with a depth.
  // A noisy cloud with gaps (holes to fill, some pixels left empty), NaNs, points behind
  // the camera and outside the view, seen from a camera that is moved (the transformed
  // path) and from one that is not.
  PointCloud c;
  std::mt19937_64 rng(11);
  std::normal_distribution<float> noise(0.0f, 0.006f);
  std::uniform_real_distribution<float> y(-2.2f, 2.2f), z(-1.6f, 1.6f), pick(0.0f, 1.0f);
  for (int i = 0; i < 60000; ++i) {
    const float yy = y(rng), zz = z(rng), r = pick(rng);
    const float x = r < 0.02f ? -1.0f : r < 0.3f ? 1.2f + 0.1f * yy : 2.5f;
    c.points.emplace_back(x + noise(rng), yy, zz);
    if (i % 5000 == 0) c.points.emplace_back(std::nanf(""), yy, zz);
  }
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  moved.translation() = Eigen::Vector3d(0.05, -0.1, 0.02);
  for (const Eigen::Isometry3d& T : {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), moved}) {
    RangeImage img;
    img.build(c.points.data(), c.points.size(), T);
    const RangeImageParams p;
    const int W = img.width(), H = img.height();
    std::vector<RangeImage::Pixel> ref(std::size_t(W) * std::size_t(H), {RangeImage::kNone, 0.0f});
    const auto at = [&](int u, int v) -> RangeImage::Pixel& { return ref[std::size_t(v) * std::size_t(W) + std::size_t(u)]; };
    const float bc = float(p.band_const_m), bq = float(p.band_quad_per_m), f = float(img.focal());
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    const bool identity = T.matrix().isIdentity(0.0);
    for (const auto& pt : c.points) {
      const Eigen::Vector3f q = identity ? pt : Eigen::Vector3f(R * pt + t);
      if (!(q.x() > float(p.near_m))) continue;
      const float u = float(img.cx()) - f * q.y() * (1.0f / q.x()), v = float(img.cy()) - f * q.z() * (1.0f / q.x());
      if (!(u >= 0 && u < float(W) && v >= 0 && v < float(H))) continue;
      RangeImage::Pixel& px = at(int(u), int(v));
      sequential_span(px, q.x(), bc, bq);
    }
    const auto fill = [&](RangeImage::Pixel& px, const RangeImage::Pixel& a, const RangeImage::Pixel& b) {
      if (px.depth == RangeImage::kNone && a.depth != RangeImage::kNone && b.depth != RangeImage::kNone)
        px.depth = std::max(a.depth, b.depth);
    };
    for (int v = 0; v < H; ++v)
      for (int u = 1; u + 1 < W; ++u) fill(at(u, v), at(u - 1, v), at(u + 1, v));
    for (int v = 1; v + 1 < H; ++v)
      for (int u = 0; u < W; ++u) fill(at(u, v), at(u, v - 1), at(u, v + 1));
    std::size_t filled = 0, holes_filled = 0, differ = 0;
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const RangeImage::Pixel& r = at(u, v);
        filled += r.depth != RangeImage::kNone;
        holes_filled += r.depth != RangeImage::kNone && r.back == 0.0f;
        differ += img.depth(u, v) != r.depth || img.back(u, v) != r.back;
      }
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(img.filled(), filled);
    EXPECT_GT(holes_filled, 100u);                          // the fills are exercised
    EXPECT_LT(filled, std::size_t(W) * std::size_t(H));     // and pixels stay empty
    std::size_t tiles_differ = 0, tiles_with_holes = 0;
    for (int l = 0; l < RangeImage::kLevels; ++l) {
      const int B = 1 << RangeImage::block_shift(l);
      for (int bv = 0; bv * B < H; ++bv)
        for (int bu = 0; bu * B < W; ++bu) {
          float nearest = RangeImage::kNone, farthest = 0.0f;
          bool holes = false;
          for (int v = bv * B; v < std::min(H, (bv + 1) * B); ++v)
            for (int u = bu * B; u < std::min(W, (bu + 1) * B); ++u) {
              const RangeImage::Pixel& r = at(u, v);
              if (r.depth == RangeImage::kNone) {
                holes = true;
              } else {
                nearest = std::min(nearest, r.depth);
                farthest = std::max({farthest, r.depth, r.back});
              }
            }
          const RangeImage::Tile& tile = img.block(l, bu * B, bv * B);
          tiles_differ += tile.nearest != nearest || tile.farthest != farthest || tile.holes != holes;
          if (nearest != RangeImage::kNone) {   // the noise band's limits, as the march computes them
            const auto band = [&](double D) { return p.band_const_m + p.band_quad_per_m * D * D; };
            const double n = nearest, fa = farthest;
            const RangeImage::Limits& lim = img.limits(l, bu * B, bv * B);
            tiles_differ += lim.front != std::min(n - band(n), fa - band(fa)) || lim.back != fa + band(fa);
          }
          tiles_with_holes += holes;
        }
    }
    EXPECT_EQ(tiles_differ, 0u);
    EXPECT_GT(tiles_with_holes, 100u);
  }
}

TEST(RangeImage, MeasuredIsOneExactlyWhereAPixelHasADepth) {
  // RangeImage::measured() (what the march's walks through blocks with holes read) against
  // the depths pixel by pixel (filled holes count as measured), after a build and after a
  // rebuild of the same image from a sparser cloud seen from a moved camera (no pixel of
  // the first build may stay marked).
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<float> y(-2.2f, 2.2f), z(-1.6f, 1.6f), pick(0.0f, 1.0f);
  const auto cloud = [&](int count) {
    PointCloud c;
    for (int i = 0; i < count; ++i) {
      const float yy = y(rng), zz = z(rng), r = pick(rng);
      c.points.emplace_back(r < 0.3f ? 1.2f + 0.1f * yy : 2.5f, yy, zz);
      if (i % 5000 == 0) c.points.emplace_back(std::nanf(""), yy, zz);
    }
    return c;
  };
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  moved.translation() = Eigen::Vector3d(0.05, -0.1, 0.02);
  RangeImage img;
  const PointCloud dense = cloud(80000), sparse = cloud(20000);
  for (const auto& [c, T] : {std::pair<const PointCloud*, Eigen::Isometry3d>{&dense, Eigen::Isometry3d::Identity()},
                             std::pair<const PointCloud*, Eigen::Isometry3d>{&sparse, moved}}) {
    img.build(c->points.data(), c->points.size(), T);
    std::size_t differ = 0, ones = 0, zeros = 0;
    for (int v = 0; v < img.height(); ++v)
      for (int u = 0; u < img.width(); ++u) {
        const std::uint8_t m = img.measured()[std::size_t(v) * std::size_t(img.width()) + std::size_t(u)];
        const bool has_depth = img.depth(u, v) != RangeImage::kNone;
        differ += m != (has_depth ? 1 : 0);
        ones += m == 1, zeros += m == 0;
      }
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(ones, img.filled());
    EXPECT_GT(zeros, 1000u);   // both kinds occur
  }
}
