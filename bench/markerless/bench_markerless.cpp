// The markerless stages after the sensor, on one rendered 640x480 frame (depth noise on) of
// configs/scenes/two_people_table.yaml with its two people: what each costs per frame.
//
//   taskset -c 1 build/bin/bench_markerless --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "perspecta/calibration/floor_extrinsics.hpp"
#include "perspecta/data.hpp"
#include "perspecta/mapping/cloud_map.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/objects/tabletop.hpp"
#include "perspecta/perspective/mental_rotation.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {
struct Input {
  PointCloud cloud;
  std::vector<Eigen::Vector3d> heads_R;
};
const Input& input() {
  static const Input in = [] {
    synthetic::World w(synthetic::load_scene(std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/two_people_table.yaml"));
    const synthetic::RenderedFrame r = w.render(0, true, 1, false);
    RgbdFrame f;
    f.depth = r.buffers.depth;
    f.rgb = r.buffers.rgb;
    f.intrinsics = r.intrinsics;
    f.T_R_K = r.T_R_K;
    Input s;
    s.cloud = cloud_from_frame(f);
    const SceneTruth t = synthetic::to_scene_truth(w.truth(0, 1));
    for (const auto& h : t.heads.heads) s.heads_R.push_back(t.T_R_K * h.centre_K);
    return s;
  }();
  return in;
}

// calibration.floor_extrinsics' estimate (done once in mode: once).
void BM_FloorExtrinsicsEstimate(benchmark::State& state) {
  const Input& in = input();
  const Eigen::Isometry3d rough = camera_mount(0.575, deg2rad(26));
  for (auto _ : state) benchmark::DoNotOptimize(calibration::estimate_floor_extrinsics(in.cloud.points, rough, {}));
  state.counters["points"] = double(in.cloud.size());
}
BENCHMARK(BM_FloorExtrinsicsEstimate)->Unit(benchmark::kMillisecond);

// What the held mode does per frame: re-emit the cloud with the estimate (a copy).
void BM_FloorExtrinsicsHeld(benchmark::State& state) {
  const Input& in = input();
  for (auto _ : state) {
    PointCloud out = in.cloud;
    out.T_R_K = in.cloud.T_R_K;
    benchmark::DoNotOptimize(out.points.data());
  }
}
BENCHMARK(BM_FloorExtrinsicsHeld)->Unit(benchmark::kMillisecond);

// mapping.cloud_map: add the frame to a map that holds the previous frames, export Omega^K.
void BM_CloudMapAddExport(benchmark::State& state) {
  const Input& in = input();
  mapping::CloudMapParams p;
  p.leaf_m = state.range(0) / 100.0;
  mapping::CloudMap map(p);
  map.add(in.cloud.points, in.cloud.colors, in.cloud.T_R_K);
  std::vector<Eigen::Vector3f> pts;
  std::vector<mapping::CloudMap::Color> cols;
  for (auto _ : state) {
    map.add(in.cloud.points, in.cloud.colors, in.cloud.T_R_K);
    map.export_points(in.cloud.T_R_K.inverse(), pts, cols);
    benchmark::DoNotOptimize(pts.data());
  }
  state.counters["map_points"] = double(map.size());
}
BENCHMARK(BM_CloudMapAddExport)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// objects.tabletop: table plane, outline, prism, clusters, person filter, features.
// Arg: cluster_point_gap (0: the voxel rule, 1: voxels join through points within a voxel).
void BM_Tabletop(benchmark::State& state) {
  const Input& in = input();
  objects::TabletopOptions o;
  o.cluster_point_gap = state.range(0) != 0;
  std::size_t clusters = 0;
  for (auto _ : state) {
    const auto r = objects::segment_tabletop(in.cloud.points, in.cloud.colors, in.cloud.T_R_K, o, in.heads_R);
    clusters = r.clusters.size();
    benchmark::DoNotOptimize(clusters);
  }
  state.counters["clusters"] = double(clusters);
}
BENCHMARK(BM_Tabletop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// objects.tabletop's whole frame with its defaults: segmentation, the committed classifier
// (models/objects.json), the tracker and object permanence.
void BM_TabletopDetector(benchmark::State& state) {
  const Input& in = input();
  auto model =
      std::make_shared<const objects::ObjectClassifier>(objects::ObjectClassifier::load(objects::default_objects_model()));
  objects::TabletopDetector d(objects::DetectorOptions{}, std::move(model));
  std::size_t n = 0;
  for (auto _ : state) {
    n = d.detect(in.cloud, in.heads_R).objects.objects.size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["objects"] = double(n);
}
BENCHMARK(BM_TabletopDetector)->Unit(benchmark::kMillisecond);

// Object permanence's test of one remembered object: is its last place hidden from the camera?
void BM_HiddenFromCamera(benchmark::State& state) {
  const Input& in = input();
  const Eigen::Vector3d object_K = in.cloud.T_R_K.inverse() * Eigen::Vector3d(1.15, -0.42, -0.04);   // the ball
  bool hidden = false;
  for (auto _ : state) {
    hidden = objects::hidden_from_camera(in.cloud.points, object_K, 0.06);
    benchmark::DoNotOptimize(hidden);
  }
  state.counters["hidden"] = hidden;
}
BENCHMARK(BM_HiddenFromCamera)->Unit(benchmark::kMillisecond);

// perspective.mental_rotation: both people's views of the map Omega^K (ξ = 2 cm, the demo's)
// built from the scene's first five frames, at the true head poses (the node's defaults,
// 640x480, 90 degrees). Per frame the node transforms the map into each head frame, renders
// it, and emits the first person's head-frame cloud.
void BM_MentalRotationViews(benchmark::State& state) {
  static const auto scene = [] {
    struct S {
      PointCloud map;
      HeadPoses heads;
    } s;
    synthetic::World w(synthetic::load_scene(std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/two_people_table.yaml"));
    mapping::CloudMapParams p;
    p.leaf_m = 0.02;
    mapping::CloudMap map(p);
    Eigen::Isometry3d T_R_K = Eigen::Isometry3d::Identity();
    for (int k = 0; k < 5; ++k) {
      const synthetic::RenderedFrame r = w.render(k, true, 1, false);
      RgbdFrame f;
      f.depth = r.buffers.depth;
      f.rgb = r.buffers.rgb;
      f.intrinsics = r.intrinsics;
      f.T_R_K = T_R_K = r.T_R_K;
      const PointCloud c = cloud_from_frame(f);
      map.add(c.points, c.colors, c.T_R_K);
    }
    map.export_points(T_R_K.inverse(), s.map.points, s.map.colors);
    s.map.width = int(s.map.points.size());
    s.map.T_R_K = T_R_K;
    s.heads = synthetic::to_scene_truth(w.truth(4, 1)).heads;
    return s;
  }();
  testing::Harness h(std::make_unique<perspective::MentalRotationNode>());
  h.open();
  const auto map = std::make_shared<const PointCloud>(scene.map);
  const auto heads = std::make_shared<const HeadPoses>(scene.heads);
  for (auto _ : state) {
    h.push("cloud", map).push("heads", heads);
    h.tick();
    benchmark::DoNotOptimize(h.output<ImageSet>("views").get());
  }
  state.counters["map_points"] = double(scene.map.size());
  state.counters["people"] = double(scene.heads.heads.size());
}
BENCHMARK(BM_MentalRotationViews)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
