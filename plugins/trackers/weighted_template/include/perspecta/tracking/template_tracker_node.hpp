// Tracker-role nodes around DynamicTemplateTracker:
//   tracker.weighted_template  depth-weighted dynamic template matching (paper B, Eq. 1-5)
//   tracker.template           the same without weights (the drift baseline)
#pragma once

#include <optional>

#include "perspecta/roles/tracker.hpp"
#include "perspecta/tracking/dynamic_template_tracker.hpp"

namespace perspecta::tracking {

class TemplateTrackerNode : public Tracker {
 public:
  explicit TemplateTrackerNode(bool use_depth_weights) { options_.use_depth_weights = use_depth_weights; }

  void initialise(const RgbdFrame& frame, const Rect& box, const Eigen::Vector2d& point) override;
  ObjectTrack update(const RgbdFrame& frame) override;

  const DynamicTemplateTracker* tracker() const { return tracker_ ? &*tracker_ : nullptr; }
  // The options every initialise() runs with: what the parameters bound.
  const TemplateTrackerOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;

 private:
  TemplateTrackerOptions options_;   // the parameters, bound in place (defaults: the struct's)
  std::optional<DynamicTemplateTracker> tracker_;
};

class WeightedTemplateTrackerNode final : public TemplateTrackerNode {
 public:
  WeightedTemplateTrackerNode() : TemplateTrackerNode(true) {}
};

class UnweightedTemplateTrackerNode final : public TemplateTrackerNode {
 public:
  UnweightedTemplateTrackerNode() : TemplateTrackerNode(false) {}
};

// The track message for a tracker state (shared with the tools).
ObjectTrack to_track(const TemplateTrackState& s);

}  // namespace perspecta::tracking
