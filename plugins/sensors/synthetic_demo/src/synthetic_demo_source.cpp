#include "perspecta/sensors/synthetic_demo_source.hpp"

#include <random>

namespace perspecta::sensors {

void SyntheticDemoSource::configure(Spec& s) {
  s.describe(
      "Synthetic RGB-D demonstrations (paper B §VI): a textured 12x8x4 cm box with a dark circular marker picked, "
      "carried along an arc and placed over a cluttered table, seen by a static Kinect-like camera (640x480, "
      "30 fps, Kinect depth noise). Each demonstration varies the known underlying trajectory "
      "(perspecta::sensors::underlying_trajectory) with time warping, a few cm of spatial variation and hand "
      "tremor. One sequence number per demonstration; deterministic for the node's seed.");
  s.output<ObjectTrack>("truth_track", "true box (holding the projected front face, centred on the marker) and marker point");
  s.output<ObjectPose>("truth_pose", "true object pose T_K_O (origin at the marker, z the face normal)");
  s.output<ObjectTrack>("selection",
                        "the demonstrator's selection on the first frame of each demonstration: the true box "
                        "enlarged by selection_margin and a click inside the marker (connect to a tracker's init)");
  s.param(demonstrations_, "demonstrations", "number of demonstrations (sequences)", 5).range(1, 50);
  s.param(first_, "first_demonstration", "index of the first demonstration (to render a subset)", 0).range(0, 1000);
  DemoWorldOptions& o = world_options_;
  const DemoWorldOptions d;
  s.param(o.clutter_objects, "clutter_objects", "textured boxes on the table", d.clutter_objects).range(0, 64);
  s.param(o.noise, "noise", "apply Kinect-like depth and colour noise", d.noise);
  s.param(o.supersample, "supersample", "rays per pixel side (anti-aliasing)", d.supersample).range(1, 4);
  s.param(selection_margin_, "selection_margin", "selection box = true box enlarged by this fraction per side", 0.15)
      .range(0.0, 1.0);
  s.param(spatial_variation_, "spatial_variation",
          "scale of the demonstrations' positional variation around the underlying trajectory (1 = up to 2-3 cm)",
          1.0)
      .range(0.0, 3.0);
  s.param(click_jitter_px_, "click_jitter_px", "uniform error of the simulated click on the marker (pixels)", 1.0)
      .range(0.0, 10.0);
}

void SyntheticDemoSource::open(Context& c) {
  seed_ = c.seed();
  world_ = std::make_unique<DemoWorld>(seed_, world_options_);
  demos_.clear();
  for (int k = first_; k < first_ + demonstrations_; ++k) demos_.push_back(demo_trajectory(demo_variation(seed_, k, spatial_variation_)));
  demo_ = frame_ = 0;
  index_ = 0;
  restart_stream();
}

std::shared_ptr<const RgbdFrame> SyntheticDemoSource::grab(Context& c) {
  if (!world_) throw RuntimeFailure(c.node_name() + ": grab before open");
  if (demo_ < demos_.size() && frame_ >= demos_[demo_].size()) {
    ++demo_;
    frame_ = 0;
  }
  if (demo_ >= demos_.size()) return nullptr;
  const DemoSample& d = demos_[demo_][frame_];
  const int sequence = first_ + int(demo_);

  auto f = std::make_shared<RgbdFrame>();
  f->index = index_;
  f->stamp = d.t;
  f->sequence = sequence;
  f->intrinsics = world_->intrinsics();
  f->T_R_K = world_->T_R_K();
  f->source = "synthetic_demo/demonstration_" + std::to_string(sequence);
  const std::uint64_t noise_seed = seed_ * 0x9E3779B97F4A7C15ULL + std::uint64_t(sequence) * 100003ULL + frame_;
  world_->render(d.T_K_O, f->rgb, f->depth, noise_seed);

  const DemoTruth t = world_->truth(d.T_K_O);
  ObjectTrack truth;
  truth.index = index_;
  truth.sequence = sequence;
  truth.valid = t.visible;
  truth.box = t.box;
  truth.point = t.point;
  truth.score = 1.0;
  truth.depth_m = t.depth_m;
  c.emit("truth_track", truth);

  ObjectPose pose;
  pose.index = index_;
  pose.sequence = sequence;
  pose.stamp = d.t;
  pose.valid = t.visible;
  pose.T_K_O = d.T_K_O;
  pose.rpy = rpy_of(d.T_K_O.linear());
  c.emit("truth_pose", pose);

  if (frame_ == 0) {
    // The demonstrator draws a loose rectangle and clicks inside the dark circle.
    std::mt19937_64 rng(noise_seed ^ 0x5e1ec7ULL);
    std::uniform_real_distribution<double> jitter(-click_jitter_px_, click_jitter_px_);
    ObjectTrack sel = truth;
    const double mx = selection_margin_ * t.box.width, my = selection_margin_ * t.box.height;
    sel.box = {t.box.x - mx, t.box.y - my, t.box.width + 2 * mx, t.box.height + 2 * my};
    sel.point = t.point + Eigen::Vector2d(jitter(rng), jitter(rng));
    c.emit("selection", sel);
  }
  ++frame_;
  ++index_;
  return f;
}

}  // namespace perspecta::sensors
