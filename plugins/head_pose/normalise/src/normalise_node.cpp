#include "perspecta/head_pose/normalise_node.hpp"

#include <algorithm>

#include <tbb/task_arena.h>

#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

void NormaliseNode::configure(Spec& s) {
  s.describe(
      "Viewpoint normalisation of any head-pose estimator (paper A III-D-2): the depth is moved into a frame P "
      "with the robot root's axes and the head 1 m in front (Eq. 1, or P* anchored on a skeleton head, Eq. 3), "
      "rendered as the depth image of a level virtual camera with the training intrinsics, estimated by the "
      "inner node, and the heads are mapped back into K (Eq. 2 / 4). One pass per head anchor.");
  s.param(inner_kind_, "inner", "the wrapped head-pose estimator (plugin kind)", "head_pose.forest")
      .nested_node("head_pose");
  s.param(inner_params_, "inner_params", "parameters of the inner estimator", ParamTable{}).nested_params("inner");
  NormaliserParams& o = params_;
  const NormaliserParams d;   // the defaults, declared once in NormaliserParams
  s.param(o.mode, "mode",
          "robot_frame: P from the cloud (see anchor); skeleton: P* on the skeleton input's head positions "
          "when present, else as robot_frame",
          d.mode, {{NormaliseMode::robot_frame, "robot_frame"}, {NormaliseMode::skeleton, "skeleton"}});
  s.param(o.anchor, "anchor",
          "where P goes without a skeleton: head_tops (tops of the highest blobs in R), fixed (origin_R_m), "
          "coarse (heads of an unnormalised first pass)",
          d.anchor,
          {{AnchorMode::head_tops, "head_tops"}, {AnchorMode::fixed, "fixed"}, {AnchorMode::coarse, "coarse"}});
  s.param(o.axis, "axis",
          "P's x axis: robot_x (R's, Eq. 3, the training views'), or line_of_sight (turned to the camera's "
          "horizontal line of sight to the head; an addition to the paper)",
          d.axis, {{ViewAxis::robot_x, "robot_x"}, {ViewAxis::line_of_sight, "line_of_sight"}});
  s.param(o.distance_m, "distance_m", "distance of the head in front of P's origin (Eq. 3)", d.distance_m)
      .range(0.3, 3.0);
  s.param(o.origin_R, "origin_R_m", "anchor = fixed: P's origin in the robot frame R (metres)", d.origin_R);
  s.param(o.crop_radius_m, "crop_radius_m", "only points this close to the anchor are rendered (0 = all)",
          d.crop_radius_m)
      .range(0, 10);
  s.param(o.accept_radius_m, "accept_radius_m", "a head is kept when its centre is this close to its anchor",
          d.accept_radius_m)
      .range(0.01, 2);
  s.param(o.min_head_height_m, "min_head_height_m", "head_tops: lowest head top above R", d.min_head_height_m)
      .range(-5, 5);
  s.param(o.max_head_height_m, "max_head_height_m", "head_tops: highest head top above R", d.max_head_height_m)
      .range(-5, 5);
  s.param(o.max_range_m, "max_range_m", "head_tops: farthest point from the camera considered", d.max_range_m)
      .range(0.1, 20);
  s.param(o.max_anchors, "max_anchors", "at most this many heads (inner passes) per frame", d.max_anchors).range(1, 32);
  // The virtual camera: fx = fy = virtual_focal_px, centred on P's axis (options()).
  s.param(o.virtual_K.fx, "virtual_focal_px", "focal length of the virtual camera (training data: 575.816)",
          d.virtual_K.fx)
      .range(10, 5000);
  s.param(virtual_size_, "virtual_size",
          "virtual image width and height (pixels), centred on P's axis (the paper: 640x480; 320x320 holds every "
          "head within the accept radius and costs a third)",
          std::vector<double>{double(d.virtual_K.width), double(d.virtual_K.height)})
      .size(2)
      .range(16, 4096);
  s.param(o.splat.fill_holes_px, "fill_holes_px", "holes up to this many pixels are filled after splatting",
          d.splat.fill_holes_px)
      .range(0, 16);
}

NormaliserParams NormaliseNode::options() const {
  NormaliserParams p = params_;
  const double f = params_.virtual_K.fx;
  const int w = int(virtual_size_[0]), h = int(virtual_size_[1]);
  p.virtual_K = Intrinsics{f, f, (w - 1) * 0.5 + 0.5, (h - 1) * 0.5 + 0.5, w, h};
  return p;
}

void NormaliseNode::open(Context& c) {
  // As many copies as the run has threads (and no more than anchors): every copy is named as
  // the single one was, so each gets the seed the single one got.
  const int copies = std::clamp(tbb::this_task_arena::max_concurrency(), 1, params_.max_anchors);
  inners_.clear();
  for (int i = 0; i < copies; ++i) {
    auto inner = c.host().create_node(inner_kind_, inner_params_, c.node_name() + ".inner");
    if (!inner) throw InvalidInput("inner: creating '" + inner_kind_ + "' failed");
    inners_.push_back(std::move(inner));
  }
  const Spec& is = inners_.front()->spec();
  const PortSpec* in = is.find_input("frame");
  const PortSpec* out = is.find_output("heads");
  if (!in || in->type != RgbdFrame::kType || !out || out->type != HeadPoses::kType)
    throw InvalidInput("inner: '" + inner_kind_ + "' is not a head-pose estimator (needs input 'frame' of " +
                       std::string(RgbdFrame::kType) + " and output 'heads' of " + std::string(HeadPoses::kType) +
                       ")");
  std::vector<ViewpointNormaliser::Estimator> estimators;
  for (const auto& copy : inners_) {
    EmbeddedNode* inner = copy.get();
    estimators.push_back([inner](std::shared_ptr<const RgbdFrame> f) {
      inner->set_input("frame", std::move(f));
      inner->process();
      auto heads = inner->output_as<HeadPoses>("heads");
      return heads ? *heads : HeadPoses{};
    });
  }
  normaliser_ = std::make_unique<ViewpointNormaliser>(std::move(estimators), options());
}

HeadPoses NormaliseNode::estimate(const RgbdFrame& frame, const HeadPositions* skeleton) {
  return normaliser_->estimate(frame, skeleton);
}

}  // namespace perspecta::head_pose
