#include "perspecta/pose/rgbd_object_pose_node.hpp"

namespace perspecta::pose {

void RgbdObjectPoseNode::setup(Spec& s) {
  s.describe(
      "6-D pose of the tracked object (paper B §IV): position from the depth at the tracked feature and pinhole "
      "back-projection (Eq. 6), orientation from the surface normal (Eq. 7) and the principal axis of the depth "
      "weight mask (Eq. 8), averaged over zetas, on Gaussian-filtered depth. Output T_K_O in the camera body "
      "frame K and roll-pitch-yaw.");
  s.input<RgbdFrame>("frame", "the RGB-D frame the track belongs to");
  s.input<ObjectTrack>("track", "the tracked object's box and feature point");
  s.output<ObjectPose>("pose", "T_K_O (origin at the feature, z the surface normal toward the camera) and rpy");
  RgbdPoseOptions& o = options_;
  const RgbdPoseOptions d;   // the defaults, declared once in RgbdPoseOptions
  s.param(o.zetas, "zetas", "pixel distances of Eq. 7 and 8, averaged (paper: 2 5 8 14 20)", d.zetas).range(1, 200);
  s.param(o.gaussian_sigma_px, "gaussian_sigma_px", "Gaussian filter of the depth (0: none)", d.gaussian_sigma_px)
      .range(0, 20);
  s.param(o.delta_near_m, "delta_near_m", "weight mask: pixels up to this much nearer than z (metres)", d.delta_near_m)
      .range(0, 2);
  s.param(o.delta_far_m, "delta_far_m", "weight mask: pixels up to this much farther than z (metres)", d.delta_far_m)
      .range(0, 2);
  s.param(o.mask_margin, "mask_margin", "weight mask region: the box enlarged by this fraction per side", d.mask_margin)
      .range(0, 2);
  s.param(o.skip_outside_mask, "skip_outside_mask", "skip a zeta whose end points leave the object's depth band",
          d.skip_outside_mask);
  s.param(o.axis, "axis",
          "principal axis from the mask in the image (paper, Eq. 8) or from its back-projected surface points",
          d.axis, {{PoseAxis::image, "image"}, {PoseAxis::surface, "surface"}});
}

void RgbdObjectPoseNode::open(Context&) { estimator_ = std::make_unique<RgbdObjectPoseEstimator>(options_); }

ObjectPose RgbdObjectPoseNode::to_pose(const RgbdFrame& frame, const ObjectTrack& track, const RgbdPoseResult& r) {
  ObjectPose p;
  p.index = frame.index;
  p.sequence = frame.sequence;
  p.stamp = frame.stamp;
  p.valid = track.valid && r.valid;
  p.T_K_O = r.T_K_O;
  p.rpy = r.rpy;
  return p;
}

void RgbdObjectPoseNode::process(Context& c) {
  auto frame = c.get<RgbdFrame>("frame");
  auto track = c.get<ObjectTrack>("track");
  RgbdPoseResult r;
  if (track->valid) r = estimator_->estimate(frame->depth, frame->intrinsics, track->box, track->point);
  c.emit("pose", to_pose(*frame, *track, r));
}

}  // namespace perspecta::pose
