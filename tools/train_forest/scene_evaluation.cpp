#include "scene_evaluation.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/eval/head_pose_eval.hpp"
#include "perspecta/head_pose/forest_node.hpp"
#include "perspecta/head_pose/head_pose_smoother.hpp"
#include "perspecta/head_pose/normalise_node.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::head_pose {

std::vector<DistanceBand> evaluate_on_scene(const SceneEvaluationOptions& o) {
  if (o.frame_step < 1) throw InvalidInput("scene evaluation: frame_step must be >= 1");
  synthetic::SceneLoadOptions load;
  load.makehuman_dir = data_path("makehuman");
  const synthetic::Scene base = synthetic::load_scene(o.scene, load);
  if (base.people.empty()) throw InvalidInput(o.scene.string() + ": the evaluation needs people in the scene");

  testing::Harness h(std::make_unique<NormaliseNode>(), "heads");
  ParamTable inner = o.forest_params;
  if (!o.forest.empty()) inner.set("forest", o.forest.string());
  h.param("inner_params", ParamValue(inner))
      .param("mode", o.mode.c_str())
      .provide("head_pose.forest", [] { return std::make_unique<ForestHeadPoseNode>(); })
      .open();

  std::vector<DistanceBand> bands;
  for (double d : o.distances_m) {
    // The robot moves, the scene stays: the first person's head is d ahead of R.
    synthetic::Scene scene = base;
    scene.robot.x = base.people[0].pose.position.x() - d;
    const synthetic::World world(std::move(scene));
    DistanceBand band;
    band.distance_m = d;
    HeadPoseSmoother smoother{SmootherParams{}};
    std::vector<double> angle, yaw, pitch, position;
    for (std::int64_t k = 0; k < world.scene().frames; k += o.frame_step) {
      synthetic::RenderedFrame r = world.render(k, true, o.seed, false);
      auto frame = std::make_shared<RgbdFrame>();
      frame->index = k;
      frame->depth = std::move(r.buffers.depth);
      frame->intrinsics = r.intrinsics;
      frame->T_R_K = r.T_R_K;
      const SceneTruth truth = synthetic::to_scene_truth(world.truth(k, o.seed));
      h.push("frame", frame);
      h.push("skeleton", std::make_shared<HeadPositions>(truth.skeleton));
      h.tick();
      const auto est = h.output<HeadPoses>("heads");
      const HeadPoses e = o.smooth && est ? smoother.update(*est) : est ? *est : HeadPoses{};
      int paired = 0;
      for (const eval::HeadPoseError& err : eval::compare_head_poses(e, truth.heads, o.radius_m)) {
        ++band.truths;
        if (!err.detected()) continue;
        ++band.detected;
        ++paired;
        angle.push_back(err.angle_deg);
        yaw.push_back(err.yaw_deg);
        pitch.push_back(err.pitch_deg);
        position.push_back(err.position_mm);
      }
      band.false_positives += int(e.heads.size()) - paired;
    }
    band.angle_deg = ab::describe(angle);
    band.yaw_deg = ab::describe(yaw);
    band.pitch_deg = ab::describe(pitch);
    band.position_mm = ab::describe(position);
    bands.push_back(band);
  }
  return bands;
}

std::string bands_table(const std::string& scene_name, const std::vector<DistanceBand>& bands) {
  std::ostringstream md;
  md << "| scene | distance (m) | detected | mean angle error (°) [95% CI] | yaw (°) | pitch (°) | centre (mm) | "
        "false positives |\n|---|---|---|---|---|---|---|---|\n";
  char b[256];
  for (const DistanceBand& x : bands) {
    std::snprintf(b, sizeof b, "| %s | %.1f | %d / %d (%.1f%%) | %.2f [%.2f, %.2f] | %.2f | %.2f | %.0f | %d |\n",
                  scene_name.c_str(), x.distance_m, x.detected, x.truths, 100.0 * x.detection(), x.angle_deg.mean,
                  x.angle_deg.ci_low, x.angle_deg.ci_high, x.yaw_deg.mean, x.pitch_deg.mean, x.position_mm.mean,
                  x.false_positives);
    md << b;
  }
  return md.str();
}

}  // namespace perspecta::head_pose
