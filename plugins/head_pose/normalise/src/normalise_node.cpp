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
  s.param(mode_, "mode",
          "robot_frame: P from the cloud (see anchor); skeleton: P* on the skeleton input's head positions "
          "when present, else as robot_frame",
          "robot_frame")
      .choices({"robot_frame", "skeleton"});
  s.param(anchor_, "anchor",
          "where P goes without a skeleton: head_tops (tops of the highest blobs in R), fixed (origin_R_m), "
          "coarse (heads of an unnormalised first pass)",
          "head_tops")
      .choices({"head_tops", "fixed", "coarse"});
  s.param(axis_, "axis",
          "P's x axis: robot_x (R's, Eq. 3, the training views'), or line_of_sight (turned to the camera's "
          "horizontal line of sight to the head; an addition to the paper)",
          "robot_x")
      .choices({"robot_x", "line_of_sight"});
  s.param(distance_m_, "distance_m", "distance of the head in front of P's origin (Eq. 3)", 1.0).range(0.3, 3.0);
  s.param(origin_R_, "origin_R_m", "anchor = fixed: P's origin in the robot frame R (metres)",
          std::vector<double>{0.6, 0.0, 0.5})
      .size(3);
  s.param(crop_radius_m_, "crop_radius_m", "only points this close to the anchor are rendered (0 = all)", 0.6)
      .range(0, 10);
  s.param(accept_radius_m_, "accept_radius_m", "a head is kept when its centre is this close to its anchor", 0.3)
      .range(0.01, 2);
  s.param(min_head_height_m_, "min_head_height_m", "head_tops: lowest head top above R", -0.4).range(-5, 5);
  s.param(max_head_height_m_, "max_head_height_m", "head_tops: highest head top above R", 1.5).range(-5, 5);
  s.param(max_range_m_, "max_range_m", "head_tops: farthest point from the camera considered", 4.0).range(0.1, 20);
  s.param(max_anchors_, "max_anchors", "at most this many heads (inner passes) per frame", 6).range(1, 32);
  s.param(virtual_focal_px_, "virtual_focal_px", "focal length of the virtual camera (training data: 575.816)",
          575.816)
      .range(10, 5000);
  s.param(virtual_size_, "virtual_size",
          "virtual image width and height (pixels), centred on P's axis (the paper: 640x480; 320x320 holds every "
          "head within the accept radius and costs a third)",
          std::vector<double>{320, 320})
      .size(2)
      .range(16, 4096);
  s.param(fill_holes_px_, "fill_holes_px", "holes up to this many pixels are filled after splatting", 2).range(0, 16);
}

void NormaliseNode::open(Context& c) {
  // As many copies as the run has threads (and no more than anchors): every copy is named as
  // the single one was, so each gets the seed the single one got.
  const int copies = std::clamp(tbb::this_task_arena::max_concurrency(), 1, max_anchors_);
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
  NormaliserParams p;
  p.mode = mode_ == "skeleton" ? NormaliseMode::skeleton : NormaliseMode::robot_frame;
  p.anchor = anchor_ == "fixed" ? AnchorMode::fixed : anchor_ == "coarse" ? AnchorMode::coarse : AnchorMode::head_tops;
  p.distance_m = distance_m_;
  p.axis = axis_ == "line_of_sight" ? ViewAxis::line_of_sight : ViewAxis::robot_x;
  p.origin_R = Eigen::Vector3d(origin_R_[0], origin_R_[1], origin_R_[2]);
  p.crop_radius_m = crop_radius_m_;
  p.accept_radius_m = accept_radius_m_;
  p.min_head_height_m = min_head_height_m_;
  p.max_head_height_m = max_head_height_m_;
  p.max_range_m = max_range_m_;
  p.max_anchors = max_anchors_;
  const int w = int(virtual_size_[0]), h = int(virtual_size_[1]);
  p.virtual_K = Intrinsics{virtual_focal_px_, virtual_focal_px_, (w - 1) * 0.5 + 0.5, (h - 1) * 0.5 + 0.5, w, h};
  p.splat.fill_holes_px = fill_holes_px_;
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
  normaliser_ = std::make_unique<ViewpointNormaliser>(std::move(estimators), p);
}

HeadPoses NormaliseNode::estimate(const RgbdFrame& frame, const HeadPositions* skeleton) {
  return normaliser_->estimate(frame, skeleton);
}

}  // namespace perspecta::head_pose
