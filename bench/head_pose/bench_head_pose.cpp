// Head pose from depth, one core: ms per 640x480 frame for the forest alone and with the
// viewpoint normalisation, and training patches per second.
//
//   bench_head_pose --benchmark_filter=.   (the Biwi cases need ../shared/data/fanelli-forest)
//   bench_head_pose --benchmark_filter=DemoScene   (no data: the demo scene's two people)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "perspecta/data.hpp"
#include "perspecta/head_pose/biwi.hpp"
#include "perspecta/head_pose/depth_integral.hpp"
#include "perspecta/head_pose/depth_splatting.hpp"
#include "perspecta/head_pose/forest_cache.hpp"
#include "perspecta/head_pose/forest_estimator.hpp"
#include "perspecta/head_pose/forest_trainer.hpp"
#include "perspecta/head_pose/training_samples.hpp"
#include "perspecta/head_pose/viewpoint_normaliser.hpp"
#include "perspecta/head_pose/forest_node.hpp"
#include "perspecta/head_pose/normalise_node.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/world.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;
namespace fs = std::filesystem;

namespace {

const fs::path kData = data_path("fanelli-forest");

struct Biwi {
  DepthImage depth;
  Intrinsics K;
  HeadPose truth;
};

const Biwi* biwi() {
  static std::unique_ptr<Biwi> b = [] {
    std::unique_ptr<Biwi> out;
    if (!fs::exists(kData / "biwi-frames")) return out;
    out = std::make_unique<Biwi>();
    out->depth = read_biwi_depth(kData / "biwi-frames" / "frame_00100_depth.bin");
    out->K = read_biwi_calibration(kData / "biwi-frames" / "depth.cal");
    out->truth = head_pose_from_release(read_biwi_pose(kData / "biwi-frames" / "frame_00100_pose.bin"));
    return out;
  }();
  return b.get();
}

std::shared_ptr<const Forest> forest(const std::string& which) {
  if (which == "release") return shared_forest(kData / "trees");
  return shared_forest(default_forest_path());
}

// The Biwi frame seen from the paper's robot camera, the head 2 m ahead.
std::shared_ptr<RgbdFrame> robot_view(const Biwi& b) {
  Eigen::Isometry3d T_Kb_R = Eigen::Isometry3d::Identity();
  T_Kb_R.translation() = Eigen::Vector3d(b.truth.centre_K.x() - 2.0, b.truth.centre_K.y(), 0);
  const Eigen::Isometry3d T_R_Kr = camera_mount(0.575, deg2rad(26.0));
  auto f = std::make_shared<RgbdFrame>();
  f->intrinsics = Intrinsics{575.816, 575.816, 320, 240, 640, 480};
  f->T_R_K = T_R_Kr;
  f->depth = reproject_depth(b.depth, b.K, (T_Kb_R * T_R_Kr).inverse(), f->intrinsics);
  return f;
}

void BM_Forest(benchmark::State& state, const std::string& which) {
  const Biwi* b = biwi();
  if (!b) {
    state.SkipWithError("fanelli-forest data missing");
    return;
  }
  ForestEstimator est(forest(which));
  std::size_t heads = 0;
  for (auto _ : state) heads += est.estimate(b->depth, b->K).size();
  state.counters["heads_per_frame"] = double(heads) / double(state.iterations());
}

void BM_ForestNormalised(benchmark::State& state, const std::string& which) {
  const Biwi* b = biwi();
  if (!b) {
    state.SkipWithError("fanelli-forest data missing");
    return;
  }
  auto est = std::make_shared<ForestEstimator>(forest(which));
  const auto frame = robot_view(*b);
  ViewpointNormaliser n(
      [est](std::shared_ptr<const RgbdFrame> f) {
        HeadPoses out;
        for (const ForestHead& h : est->estimate(f->depth, f->intrinsics)) out.heads.push_back(head_pose_from_release(h.pose));
        return out;
      },
      NormaliserParams{});
  std::size_t heads = 0;
  for (auto _ : state) heads += n.estimate(*frame, nullptr).heads.size();
  state.counters["heads_per_frame"] = double(heads) / double(state.iterations());
}

// Rendering the normalised view alone (splatting + hole filling) for one anchor.
void BM_NormaliseRenderOnly(benchmark::State& state) {
  const Biwi* b = biwi();
  if (!b) {
    state.SkipWithError("fanelli-forest data missing");
    return;
  }
  const auto frame = robot_view(*b);
  ViewpointNormaliser n([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, NormaliserParams{});
  const auto anchors = n.anchors(*frame, nullptr);
  if (anchors.empty()) {
    state.SkipWithError("no anchor");
    return;
  }
  const Eigen::Isometry3d T_P_K = n.T_R_P(anchors[0]).inverse() * frame->T_R_K;
  for (auto _ : state) {
    auto anchors_again = n.anchors(*frame, nullptr);
    benchmark::DoNotOptimize(anchors_again);
    RgbdFrame v = n.render_from(*frame, T_P_K, frame->T_R_K.inverse() * anchors[0]);
    benchmark::DoNotOptimize(v.depth.data.data());
  }
}

// Training throughput: patches x trees placed per second, one thread, on Biwi patches.
void BM_TrainPatches(benchmark::State& state) {
  const Biwi* b = biwi();
  if (!b) {
    state.SkipWithError("fanelli-forest data missing");
    return;
  }
  TrainingSet set;
  ReleasePose truth = release_from_head_pose(b->truth);
  SampleOptions o;
  o.positives = 300;
  o.negatives = 300;
  o.crop = 320;
  for (int i = 0; i < 4; ++i) add_training_image(set, b->depth, b->K, truth, o, std::uint64_t(i));
  TrainerParams p;
  p.trees = 1;
  p.threads = 1;
  p.max_depth = 12;
  p.tests_per_node = int(state.range(0));
  p.min_samples = 20;
  // One tree on the benchmark's own thread (train() would use worker threads, whose CPU time
  // the benchmark does not see).
  std::vector<DepthIntegral> integrals(set.images.size());
  for (std::size_t i = 0; i < set.images.size(); ++i)
    integrals[i].compute(set.images[i].depth_mm.data(), set.images[i].width, set.images[i].height);
  const ForestTrainer trainer(p);
  for (auto _ : state) {
    Tree t = trainer.train_tree(set, integrals, 0);
    benchmark::DoNotOptimize(t.nodes.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(set.samples.size()));
  state.counters["patches"] = double(set.samples.size());
}

// head_pose.normalise (defaults, committed forest) on frames of the demo scene
// (configs/scenes/two_people_table.yaml, noise on): two people about 2 m from the robot.
void BM_DemoSceneTwoPeople(benchmark::State& state) {
  static const std::vector<std::shared_ptr<const RgbdFrame>> frames = [] {
    const synthetic::World world(
        synthetic::load_scene(fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "scenes" / "two_people_table.yaml"));
    std::vector<std::shared_ptr<const RgbdFrame>> out;
    for (std::int64_t k = 0; k < world.scene().frames; k += 15) {
      synthetic::RenderedFrame r = world.render(k, true, 1, false);
      auto f = std::make_shared<RgbdFrame>();
      f->index = k;
      f->depth = std::move(r.buffers.depth);
      f->intrinsics = r.intrinsics;
      f->T_R_K = r.T_R_K;
      out.push_back(f);
    }
    return out;
  }();
  perspecta::testing::Harness h(std::make_unique<NormaliseNode>(), "heads");
  h.provide("head_pose.forest", [] { return std::make_unique<ForestHeadPoseNode>(); }).open();
  std::size_t heads = 0, k = 0;
  for (auto _ : state) {
    h.push("frame", frames[k++ % frames.size()]);
    h.tick();
    heads += h.output<HeadPoses>("heads")->heads.size();
  }
  state.counters["heads_per_frame"] = double(heads) / double(state.iterations());
}

}  // namespace

BENCHMARK(BM_DemoSceneTwoPeople)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Forest, release, std::string("release"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Forest, own, std::string("own"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ForestNormalised, release, std::string("release"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ForestNormalised, own, std::string("own"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NormaliseRenderOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainPatches)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
