#include "perspecta/tracking/template_tracker_node.hpp"

namespace perspecta::tracking {

void TemplateTrackerNode::configure(Spec& s) {
  TemplateTrackerOptions& o = options_;
  const TemplateTrackerOptions d;
  if (o.use_depth_weights)
    s.describe(
        "Depth-weighted dynamic template matching (paper B, Eq. 1-5): weighted NCC in a region theta x the "
        "template around the last position, the best match becomes the next template, and the weights are the "
        "pixels within [z - delta_near_m, z + delta_far_m] of the depth z at the tracked dark marker.");
  else
    s.describe(
        "Dynamic template matching without depth weights (paper B, Eq. 1-2): NCC in a region theta x the "
        "template around the last position, the best match becomes the next template. The drift baseline of "
        "tracker.weighted_template (same code, W = 1).");
  s.param(o.theta, "theta", "search region size as a multiple of the template size (paper: 2)", d.theta)
      .range(1.0, 8.0);
  if (o.use_depth_weights) {
    s.param(o.delta_near_m, "delta_near_m", "Delta: weight pixels up to this much nearer than z (metres)",
            d.delta_near_m)
        .range(0.0, 2.0);
    s.param(o.delta_far_m, "delta_far_m", "nabla: weight pixels up to this much farther than z (metres)",
            d.delta_far_m)
        .range(0.0, 2.0);
    s.param(o.min_mask_fraction, "min_mask_fraction",
            "a renewed weight mask with fewer ones than this fraction keeps the previous mask", d.min_mask_fraction)
        .range(0.0, 1.0);
  }
  s.param(o.min_score, "min_score", "best NCC below this reports the object lost and keeps the template", d.min_score)
      .range(-1.0, 1.0);
  s.param(o.subpixel, "subpixel", "refine the match to sub-pixel precision and resample the template there",
          d.subpixel);
  s.param(o.follow_marker, "follow_marker",
          "follow the dark circular marker at the click point (its centroid is the tracked point and gives z)",
          d.follow_marker);
  s.param(o.marker_search_px, "marker_search_px", "how far the marker may move per frame relative to the box",
          d.marker_search_px)
      .range(1, 64);
}

void TemplateTrackerNode::initialise(const RgbdFrame& frame, const Rect& box, const Eigen::Vector2d& point) {
  tracker_.emplace(options_);
  tracker_->initialise(frame.rgb, frame.depth, box, point);
}

ObjectTrack TemplateTrackerNode::update(const RgbdFrame& frame) {
  if (!tracker_) throw RuntimeFailure("template tracker: update before initialise");
  return to_track(tracker_->update(frame.rgb, frame.depth));
}

ObjectTrack to_track(const TemplateTrackState& s) {
  ObjectTrack t;
  t.valid = s.valid;
  t.box = s.box();
  t.point = s.point;
  t.score = s.score;
  t.depth_m = s.depth_m;
  return t;
}

}  // namespace perspecta::tracking
