// Rays per second of occlusion.voxel_traversal's Algorithm 1, of OctoMap's castRay and of
// occlusion.surface_march on the same 640x480 cloud with the same rays, the cost of
// building each occupancy, and the whole level-1 (+ level-2) step (2 people x 10 objects)
// for one frame of the demo scene.
//
//   bench_perspective_tracing --benchmark_min_time=1
#include <memory>
#include <random>
#include <stdexcept>

#include <benchmark/benchmark.h>

#include "perspecta/data.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/occlusion/octomap_tracer.hpp"
#include "perspecta/occlusion/range_image.hpp"
#include "perspecta/occlusion/surface_march.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/occlusion/voxel_grid.hpp"
#include "perspecta/occlusion/voxel_traversal.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#ifdef PERSPECTA_HAVE_PCL
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#endif
#ifdef PERSPECTA_HAVE_STEP
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/perspective/perception_matrix.hpp"
#include "perspecta/spatial/left_right.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"
#endif

using namespace perspecta;
using namespace perspecta::occlusion;

namespace {

struct Rays {
  std::vector<Eigen::Vector3d> from, to;
};

// The five_people cloud (PCL test data, 640x480, a real Kinect frame) in frame K.
const std::vector<Eigen::Vector3f>& cloud() {
  static const std::vector<Eigen::Vector3f> pts = [] {
    std::vector<Eigen::Vector3f> p;
#ifdef PERSPECTA_HAVE_PCL
    const auto file = data_path("pcl-clouds") / "five_people.pcd";
    pcl::PointCloud<pcl::PointXYZRGBA> c;
    if (pcl::io::loadPCDFile(file.string(), c) < 0) throw std::runtime_error("cannot read " + file.string());
    for (const auto& q : c.points) p.push_back(optical_to_body(Eigen::Vector3d(q.x, q.y, q.z)).cast<float>());
#else
    throw std::runtime_error("built without PCL: no five_people cloud");
#endif
    return p;
  }();
  return pts;
}

// 10,000 rays: half between random points of the cloud's bounding box, half from there to
// a random point of the cloud (like a line of sight to an object on a surface).
const Rays& rays() {
  static const Rays r = [] {
    VoxelGrid g(0.05);
    g.build(cloud());
    const Eigen::Vector3d lo = g.centre(g.min_key()), hi = g.centre(g.max_key());
    std::vector<Eigen::Vector3d> surface;
    for (const auto& p : cloud())
      if (p.allFinite()) surface.push_back(p.cast<double>());
    std::mt19937_64 rng(2016);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
    Rays out;
    for (int i = 0; i < 10000; ++i) {
      out.from.emplace_back(ux(rng), uy(rng), uz(rng));
      out.to.push_back(i % 2 ? surface[rng() % surface.size()] : Eigen::Vector3d(ux(rng), uy(rng), uz(rng)));
    }
    return out;
  }();
  return r;
}

TraceParams plain(double leaf) {
  TraceParams p;
  p.head_clearance_m = 0.0;
  p.use_target_radius = false;
  p.delta_m = leaf;
  return p;
}

void BM_VoxelTraversalRays(benchmark::State& state) {
  const double leaf = state.range(0) / 100.0;
  VoxelGrid g(leaf);
  g.build(cloud());
  const Rays& r = rays();
  const TraceParams p = plain(leaf);
  std::int64_t occluded = 0, steps = 0;
  for (auto _ : state)
    for (std::size_t i = 0; i < r.from.size(); ++i) {
      const TraceResult t = trace_line(g, r.from[i], r.to[i], nullptr, p);
      occluded += !t.visible;
      steps += t.steps;
    }
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.from.size()));
  state.counters["voxels_per_ray"] = double(steps) / double(state.iterations() * r.from.size());
  state.counters["occluded_fraction"] = double(occluded) / double(state.iterations() * r.from.size());
}

void BM_OctomapCastRay(benchmark::State& state) {
  const double leaf = state.range(0) / 100.0;
  OctomapOccupancy o(leaf);
  o.build(cloud());
  const Rays& r = rays();
  std::int64_t hits = 0;
  for (auto _ : state)
    for (std::size_t i = 0; i < r.from.size(); ++i) {
      Eigen::Vector3d end;
      const Eigen::Vector3d d = r.to[i] - r.from[i];
      hits += o.cast_ray(r.from[i], d, d.norm(), end);
    }
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.from.size()));
  state.counters["occluded_fraction"] = double(hits) / double(state.iterations() * r.from.size());
}

// occlusion.octomap's whole decision (castRay restarts, same semantics as trace_line).
void BM_OctomapTrace(benchmark::State& state) {
  const double leaf = state.range(0) / 100.0;
  OctomapOccupancy o(leaf);
  o.build(cloud());
  const Rays& r = rays();
  const TraceParams p = plain(leaf);
  std::int64_t occluded = 0;
  for (auto _ : state)
    for (std::size_t i = 0; i < r.from.size(); ++i) occluded += !o.trace(r.from[i], r.to[i], nullptr, p).visible;
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.from.size()));
  state.counters["occluded_fraction"] = double(occluded) / double(state.iterations() * r.from.size());
}

void BM_VoxelGridBuild(benchmark::State& state) {
  VoxelGrid g(state.range(0) / 100.0);
  for (auto _ : state) {
    g.build(cloud());
    benchmark::DoNotOptimize(g.occupied_count());
  }
  state.counters["voxels"] = double(g.occupied_count());
  state.counters["MB"] = double(g.memory_bytes()) / 1e6;
}

void BM_OctomapBuild(benchmark::State& state) {
  OctomapOccupancy o(state.range(0) / 100.0);
  for (auto _ : state) {
    o.build(cloud());
    benchmark::ClobberMemory();
  }
}

// occlusion.surface_march's decision on the same rays (the whole segment judged).
void BM_SurfaceMarchRays(benchmark::State& state) {
  RangeImage img;
  img.build(cloud().data(), cloud().size(), Eigen::Isometry3d::Identity());
  const Rays& r = rays();
  const SurfaceMarchParams p;
  std::int64_t occluded = 0, samples = 0;
  for (auto _ : state)
    for (std::size_t i = 0; i < r.from.size(); ++i) {
      const MarchResult m = march_line(img, r.from[i], r.to[i], p);
      occluded += !m.visible;
      samples += m.samples;
    }
  state.SetItemsProcessed(state.iterations() * std::int64_t(r.from.size()));
  state.counters["pixels_per_ray"] = double(samples) / double(state.iterations() * r.from.size());
  state.counters["occluded_fraction"] = double(occluded) / double(state.iterations() * r.from.size());
}

void BM_RangeImageBuild(benchmark::State& state) {
  RangeImage img;
  for (auto _ : state) {
    img.build(cloud().data(), cloud().size(), Eigen::Isometry3d::Identity());
    benchmark::DoNotOptimize(img.filled());
  }
  state.counters["pixels_filled"] = double(img.filled());
}

#ifdef PERSPECTA_HAVE_STEP
// The whole step on one synthetic 640x480 frame: the two_people_table scene's cloud and
// true heads, its 6 objects plus 4 more points on the table (10 objects): grid build,
// 20 traces (with the objects' own voxels), 20 side judgements and P.
struct StepInput {
  PointCloud cloud;
  HeadPoses heads;
  Objects objects;
};
const StepInput& step_input() {
  static const StepInput in = [] {
    synthetic::SceneLoadOptions lo;
    lo.makehuman_dir = data_path("makehuman");
    synthetic::World w(synthetic::load_scene(std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/two_people_table.yaml", lo));
    const synthetic::RenderedFrame r = w.render(0, true, 1);
    RgbdFrame f;
    f.depth = r.buffers.depth;
    f.rgb = r.buffers.rgb;
    f.intrinsics = r.intrinsics;
    f.T_R_K = r.T_R_K;
    StepInput s;
    s.cloud = cloud_from_frame(f);
    const SceneTruth t = synthetic::to_scene_truth(w.truth(0, 1));
    s.heads = t.heads;
    s.objects = t.objects;
    for (int k = 0; k < 4; ++k) {
      Object o;
      o.id = 100 + k;
      o.label = "extra";
      o.position_R = Eigen::Vector3d(0.7 + 0.15 * k, -0.3 + 0.2 * k, -0.05);
      o.radius = 0.04;
      s.objects.objects.push_back(o);
    }
    return s;
  }();
  return in;
}

class BenchTracer : public VoxelTraversalTracer {
 public:
  explicit BenchTracer(double leaf) { o_.leaf_m = leaf; }
};

void BM_Level1Level2Step(benchmark::State& state) {
  const StepInput& in = step_input();
  BenchTracer tracer(state.range(0) / 100.0);
  spatial::LeftRightJudge judge;
  int visible = 0;
  for (auto _ : state) {
    const VisibilityMatrix S = tracer.trace_all(in.cloud, in.heads, in.objects);   // grid + 20 traces
    const SideMatrix L = judge.judge_all(in.heads, in.objects);
    const PerceptionMatrix P = perspective::assemble_perception(in.heads, in.objects, S, L);
    visible = 0;
    for (const auto& e : P.entries) visible += e.visible;
    benchmark::DoNotOptimize(visible);
  }
  state.counters["points"] = double(in.cloud.size());
  state.counters["pairs"] = double(in.heads.heads.size() * in.objects.objects.size());
  state.counters["visible"] = visible;
}
BENCHMARK(BM_Level1Level2Step)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// occlusion.surface_march on the demo frame: lines of sight from the two true nose tips
// to 10,000 random points above the table (the lengths and image spans of real queries).
void BM_SurfaceMarchSightLines(benchmark::State& state) {
  const StepInput& in = step_input();
  RangeImage img;
  img.build(in.cloud.points.data(), in.cloud.size(), Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d T_K_R = in.heads.T_R_K.inverse();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.5, 1.6), uy(-0.6, 0.6), uz(-0.1, 0.05);   // R: the table top
  std::vector<Eigen::Vector3d> to;
  for (int i = 0; i < 10000; ++i) to.push_back(T_K_R * Eigen::Vector3d(ux(rng), uy(rng), uz(rng)));
  const SurfaceMarchParams p;
  std::int64_t occluded = 0, samples = 0, n = 0;
  for (auto _ : state)
    for (const auto& h : in.heads.heads)
      for (const auto& t : to) {
        const Eigen::Vector3d u = (t - h.nose_K()).normalized();   // 0.15 m of body zone, 0.05 m of target
        const MarchResult m = march_line(img, h.nose_K() + 0.15 * u, t - 0.05 * u, p);
        occluded += !m.visible;
        samples += m.samples;
        ++n;
      }
  state.SetItemsProcessed(n);
  state.counters["pixels_per_line"] = double(samples) / double(n);
  state.counters["occluded_fraction"] = double(occluded) / double(n);
}
BENCHMARK(BM_SurfaceMarchSightLines)->Unit(benchmark::kMillisecond);

// The level-1 step of occlusion.surface_march: range image + 2 people x 10 objects.
void BM_SurfaceMarchLevel1Step(benchmark::State& state) {
  const StepInput& in = step_input();
  SurfaceMarchTracer tracer;
  int visible = 0;
  for (auto _ : state) {
    const VisibilityMatrix S = tracer.trace_all(in.cloud, in.heads, in.objects);
    visible = 0;
    for (const auto& t : S.traces) visible += t.visible;
    benchmark::DoNotOptimize(visible);
  }
  state.counters["pairs"] = double(in.heads.heads.size() * in.objects.objects.size());
  state.counters["visible"] = visible;
}
BENCHMARK(BM_SurfaceMarchLevel1Step)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK(BM_VoxelTraversalRays)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OctomapCastRay)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OctomapTrace)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VoxelGridBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OctomapBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfaceMarchRays)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RangeImageBuild)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
