// sensor.synthetic_world's node: a thin adapter from World to the SensorDriver role.
#pragma once

#include <memory>
#include <string>

#include "perspecta/data.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/roles/sensor_driver.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"

namespace perspecta::synthetic {

// How the node plays its World.
struct WorldStreamOptions {
  int frames = 0;      // frames emitted (0: the scene's `frames`)
  bool noise = true;   // render with the scene's depth noise model (World::render; false: exact depth)
};

class SyntheticWorldNode : public SensorDriver {
 public:
  const World* world() const { return world_.get(); }
  // The options the world is played with: what the parameters bound.
  const WorldStreamOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override {
    s.describe(
        "Renders a scene described in YAML (docs/synthetic_world.md) as an RGB-D camera on a robot: depth with an "
        "optional Kinect-like noise model, a lit colour image, the robot's pose, and exact ground truth (head poses, "
        "object positions, analytic visibility and left/central/right of every object from every head).");
    s.output<SceneTruth>("truth", "exact ground truth of the frame");
    s.output<HeadPositions>("skeleton", "skeleton head positions (head centres in K, plus the scene's skeleton noise)");
    s.output<Objects>("objects", "true object centres in the robot frame R, with labels and bounding radii");
    s.output<HeadPoses>("heads", "true head poses (nose-tip frames H_j in K)");
    s.param(scene_file_, "scene", "scene file (YAML)", "").required().input_file();
    WorldStreamOptions& o = options_;
    const WorldStreamOptions d;
    s.param(o.frames, "frames", "number of frames to emit (0: the scene's `frames`, which defaults to 1)", d.frames)
        .range(0, 1e7);
    s.param(o.noise, "noise", "apply the scene's depth noise model (false: exact depth)", d.noise);
  }

  void open(Context&) override {
    SceneLoadOptions o;
    o.makehuman_dir = data_path("makehuman");
    world_ = std::make_unique<World>(load_scene(scene_file_, o));
    total_ = options_.frames > 0 ? options_.frames : world_->scene().frames;
    next_ = 0;
    restart_stream();
  }

  std::shared_ptr<const RgbdFrame> grab(Context& c) override {
    if (next_ >= total_) return nullptr;
    const std::int64_t k = next_++;
    RenderedFrame r = world_->render(k, options_.noise, c.seed(), false);
    auto frame = std::make_shared<RgbdFrame>();
    frame->index = k;
    frame->stamp = r.stamp;
    frame->rgb = std::move(r.buffers.rgb);
    frame->depth = std::move(r.buffers.depth);
    frame->intrinsics = r.intrinsics;
    frame->T_R_K = r.T_R_K;
    frame->has_world_pose = true;
    frame->T_W_R = r.T_W_R;
    frame->source = scene_file_;

    auto truth = std::make_shared<SceneTruth>(to_scene_truth(world_->truth(k, c.seed())));
    c.emit("skeleton", std::make_shared<HeadPositions>(truth->skeleton));
    c.emit("objects", std::make_shared<Objects>(truth->objects));
    c.emit("heads", std::make_shared<HeadPoses>(truth->heads));
    c.emit("truth", std::shared_ptr<const SceneTruth>(std::move(truth)));
    return frame;
  }

 private:
  std::string scene_file_;
  WorldStreamOptions options_;   // bound in configure (each default is the struct's)
  std::unique_ptr<World> world_;
  std::int64_t total_ = 0, next_ = 0;
};

}  // namespace perspecta::synthetic
