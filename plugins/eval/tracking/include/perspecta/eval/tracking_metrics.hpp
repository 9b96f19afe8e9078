// Per-frame tracking and pose errors against ground truth (eval.tracking).
#pragma once

#include <Eigen/Geometry>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/roles/evaluator.hpp"

namespace perspecta::eval {

struct TrackingErrors {
  double centre_error_px = 0;      // distance between the box centres
  double point_error_px = 0;       // distance between the tracked point and the true marker
  bool lost = false;               // track invalid or centre error above the threshold
  double position_error_mm = 0;    // |t - t_true| of T_K_O (NaN without a valid pose)
  double orientation_error_deg = 0;   // angle of R^T R_true (NaN without a valid pose)
};

// NaN where a value is not defined (truth not visible, no pose).
TrackingErrors tracking_errors(const ObjectTrack& track, const ObjectTrack& truth, const ObjectPose* pose,
                               const ObjectPose* truth_pose, double lost_px);

// The rotation angle between two rotations, degrees.
double rotation_error_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

// eval.tracking: emits Metrics per frame.
class TrackingEvaluator final : public Evaluator {
 public:
  TrackingEvaluator()
      : Evaluator("centre_error_px, point_error_px, lost, position_error_mm, orientation_error_deg, demonstration") {}

 protected:
  void configure(Spec& s) override;
  std::optional<Metrics> evaluate(Context& c) override;

 private:
  double lost_px_{};   // bound in setup (its default is the declaration)
};

}  // namespace perspecta::eval
