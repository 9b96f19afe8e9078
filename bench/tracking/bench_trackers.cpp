// Frames per second of each tracker at 640x480 with templates of 40-80 px, on one core,
// and the per-frame allocations of the template trackers' update() (must be 0).
//
//   taskset -c 0 bench_tracking --benchmark_counters_tabular=true
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#ifdef PERSPECTA_BENCH_OPENCV_TRACKERS
#include <opencv2/core.hpp>
#include "perspecta/tracking/opencv_tracker.hpp"
#endif

#ifdef PERSPECTA_BENCH_DEMO_FRAMES
#include "perspecta/sensors/demo_trajectory.hpp"
#include "perspecta/sensors/demo_world.hpp"
#endif

#include "counting_allocator.hpp"
#include "perspecta/pose/rgbd_object_pose.hpp"
#include "perspecta/tracking/dynamic_template_tracker.hpp"

using namespace perspecta;

namespace {

double hash01(std::uint32_t x, std::uint32_t y, std::uint32_t salt) {
  std::uint32_t h = x * 374761393u + y * 668265263u + salt * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return (h & 0xFFFFFF) / double(0xFFFFFF);
}
double noise(double x, double y, double cell, std::uint32_t salt) {
  const double gx = x / cell, gy = y / cell;
  const auto ix = std::uint32_t(std::floor(gx)), iy = std::uint32_t(std::floor(gy));
  const double fx = gx - std::floor(gx), fy = gy - std::floor(gy);
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  return (hash01(ix, iy, salt) * (1 - sx) + hash01(ix + 1, iy, salt) * sx) * (1 - sy) +
         (hash01(ix, iy + 1, salt) * (1 - sx) + hash01(ix + 1, iy + 1, salt) * sx) * sy;
}

struct Sequence {
  std::vector<ColorImage> rgb;
  std::vector<DepthImage> depth;
  Rect box;
  Eigen::Vector2d point;
};

// 640x480 frames: a cluttered background 2 m away and a size x size textured object with a
// dark marker 1 m away, moving 2.5 px right and 1.5 px down per frame, then back.
const Sequence& sequence(int size) {
  static std::map<int, Sequence> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  Sequence s;
  const int frames = 24;
  for (int k = 0; k < 2 * frames; ++k) {
    const int kk = k < frames ? k : 2 * frames - 1 - k;
    const double ox = 200 + 2.5 * kk, oy = 150 + 1.5 * kk;
    ColorImage rgb(640, 480);
    DepthImage depth(640, 480, 2.0f);
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const double px = u - ox, py = v - oy;
        const bool obj = px >= 0 && py >= 0 && px < size && py < size;
        double b, g, r;
        if (obj) {
          const double n = noise(px, py, size / 6.0, 1);
          b = 70 + 140 * n;
          g = 150 + 60 * std::sin(px * 0.3);
          r = 190 - 90 * n;
          if (std::hypot(px - size / 2.0, py - size / 2.0) < size / 8.0) b = g = r = 25;
          depth.at(u, v) = 1.0f;
        } else {
          const double n1 = noise(u, v, 11, 2), n2 = noise(u, v, 3, 3);
          b = 30 + 200 * n1;
          g = 40 + 150 * n2 + 40 * n1;
          r = 100 + 120 * (n2 - 0.5);
        }
        rgb.at(u, v, 0) = std::uint8_t(std::clamp(b, 0.0, 255.0));
        rgb.at(u, v, 1) = std::uint8_t(std::clamp(g, 0.0, 255.0));
        rgb.at(u, v, 2) = std::uint8_t(std::clamp(r, 0.0, 255.0));
      }
    s.rgb.push_back(std::move(rgb));
    s.depth.push_back(std::move(depth));
  }
  s.box = {200, 150, double(size), double(size)};
  s.point = {200 + size / 2.0, 150 + size / 2.0};
  return cache.emplace(size, std::move(s)).first->second;
}

void template_tracker(benchmark::State& state, const Sequence& s, bool weights) {
  tracking::TemplateTrackerOptions o;
  o.use_depth_weights = weights;
  tracking::DynamicTemplateTracker t(o);
  t.initialise(s.rgb[0], s.depth[0], s.box, s.point);
  std::size_t k = 1;
  long allocations = 0;
  double worst_score = 1;
  for (auto _ : state) {
    testing::start_counting_allocations();
    const auto& r = t.update(s.rgb[k], s.depth[k]);
    allocations += testing::stop_counting_allocations();
    worst_score = std::min(worst_score, r.score);
    benchmark::DoNotOptimize(r.x);
    k = (k + 1) % s.rgb.size();
  }
  if (allocations != 0) state.SkipWithError("update() allocated");
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["allocs_per_frame"] = double(allocations) / double(state.iterations());
  state.counters["min_score"] = worst_score;
}

void BM_WeightedTemplate(benchmark::State& state) { template_tracker(state, sequence(int(state.range(0))), true); }
void BM_Template(benchmark::State& state) { template_tracker(state, sequence(int(state.range(0))), false); }
BENCHMARK(BM_WeightedTemplate)->Arg(40)->Arg(60)->Arg(80)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Template)->Arg(40)->Arg(60)->Arg(80)->Unit(benchmark::kMicrosecond);

#ifdef PERSPECTA_BENCH_OPENCV_TRACKERS
void opencv_tracker(benchmark::State& state, const Sequence& s, tracking::OpenCvTrackerKind kind) {
  cv::setNumThreads(1);   // one core
  tracking::OpenCvTracker t(kind);
  t.initialise(s.rgb[0], s.depth[0], s.box, s.point);
  std::size_t k = 1;
  for (auto _ : state) {
    const auto& r = t.update(s.rgb[k], s.depth[k]);
    benchmark::DoNotOptimize(r.box.x);
    k = (k + 1) % s.rgb.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
void BM_Csrt(benchmark::State& state) { opencv_tracker(state, sequence(int(state.range(0))), tracking::OpenCvTrackerKind::csrt); }
void BM_Kcf(benchmark::State& state) { opencv_tracker(state, sequence(int(state.range(0))), tracking::OpenCvTrackerKind::kcf); }
BENCHMARK(BM_Csrt)->Arg(40)->Arg(60)->Arg(80)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Kcf)->Arg(40)->Arg(60)->Arg(80)->Unit(benchmark::kMicrosecond);
#endif

#ifdef PERSPECTA_BENCH_DEMO_FRAMES
// The frames of docs/tracking.md: the first 60 frames of sensor.synthetic_demo's demonstration
// 0 (seed 1, the source's defaults: 16 clutter boxes, Kinect-like noise), played forward and
// back so that the track never jumps; the demonstrator's selection (the true box enlarged by
// 15% per side, 106x60 px) as the template, as in the graph.
const Sequence& demo_sequence() {
  static const Sequence s = [] {
    Sequence out;
    const sensors::DemoWorld world(1);
    const auto demo = sensors::demo_trajectory(sensors::demo_variation(1, 0));
    const int frames = std::min<int>(60, int(demo.size()));
    for (int k = 0; k < 2 * frames; ++k) {
      const int kk = k < frames ? k : 2 * frames - 1 - k;
      ColorImage rgb;
      DepthImage depth;
      world.render(demo[std::size_t(kk)].T_K_O, rgb, depth, 1000003ULL + std::uint64_t(kk));
      out.rgb.push_back(std::move(rgb));
      out.depth.push_back(std::move(depth));
    }
    const sensors::DemoTruth t = world.truth(demo[0].T_K_O);
    const double mx = 0.15 * t.box.width, my = 0.15 * t.box.height;
    out.box = {t.box.x - mx, t.box.y - my, t.box.width + 2 * mx, t.box.height + 2 * my};
    out.point = t.point;
    return out;
  }();
  return s;
}

void BM_DemoWeightedTemplate(benchmark::State& state) { template_tracker(state, demo_sequence(), true); }
void BM_DemoTemplate(benchmark::State& state) { template_tracker(state, demo_sequence(), false); }
BENCHMARK(BM_DemoWeightedTemplate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DemoTemplate)->Unit(benchmark::kMicrosecond);
#ifdef PERSPECTA_BENCH_OPENCV_TRACKERS
void BM_DemoCsrt(benchmark::State& state) { opencv_tracker(state, demo_sequence(), tracking::OpenCvTrackerKind::csrt); }
void BM_DemoKcf(benchmark::State& state) { opencv_tracker(state, demo_sequence(), tracking::OpenCvTrackerKind::kcf); }
BENCHMARK(BM_DemoCsrt)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DemoKcf)->Unit(benchmark::kMicrosecond);
#endif
#endif

// The pose estimate that follows each tracked frame (Eq. 6-8).
void BM_RgbdObjectPose(benchmark::State& state) {
  const Sequence& s = sequence(int(state.range(0)));
  pose::RgbdObjectPoseEstimator est;
  const Intrinsics K{525, 525, 319.5, 239.5, 640, 480};
  for (auto _ : state) {
    auto r = est.estimate(s.depth[0], K, s.box, s.point);
    benchmark::DoNotOptimize(r.T_K_O);
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RgbdObjectPose)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
