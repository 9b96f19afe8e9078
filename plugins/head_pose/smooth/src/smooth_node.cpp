#include "perspecta/head_pose/smooth_node.hpp"

#include "perspecta/context.hpp"
#include "perspecta/spec.hpp"

namespace perspecta::head_pose {

void SmoothNode::setup(Spec& s) {
  s.describe(
      "Smooths head poses over time per person: a constant-velocity Kalman filter on each head's centre and, "
      "on the rotation group, its orientation, in the robot frame R. Heads are associated with tracks by their "
      "centres (nearest first, within gate_m), so ids stay with a person across frames; only heads measured "
      "this frame are reported.");
  s.input<HeadPoses>("heads", "head poses of one frame (any estimator)");
  s.output<HeadPoses>("heads", "the same heads smoothed, with track ids, camera body frame K");
  s.param(params_.fps, "fps", "frame rate: time between frames = index difference / fps", 30.0).range(0.1, 1000);
  s.param(params_.position_noise_m, "position_noise_m", "measurement sigma of a head centre per axis (m)", 0.015)
      .range(1e-4, 1);
  s.param(params_.angle_noise_deg, "angle_noise_deg", "measurement sigma of the orientation per axis (deg)", 5.0)
      .range(0.01, 90);
  s.param(params_.acceleration_m_s2, "acceleration_m_s2", "white-noise acceleration of a head centre (m/s^2)", 2.0)
      .range(1e-3, 100);
  s.param(params_.angular_acceleration_deg_s2, "angular_acceleration_deg_s2",
          "white-noise angular acceleration of a head (deg/s^2)", 400.0)
      .range(0.1, 1e5);
  s.param(params_.initial_speed_m_s, "initial_speed_m_s", "sigma of a new track's velocity (m/s)", 0.5).range(1e-3, 10);
  s.param(params_.initial_rate_deg_s, "initial_rate_deg_s", "sigma of a new track's angular rate (deg/s)", 90.0)
      .range(0.1, 3600);
  s.param(params_.gate_m, "gate_m", "a head joins a track whose predicted centre is this close (m)", 0.3)
      .range(0.01, 5);
  s.param(params_.max_missed, "max_missed", "frames a track survives without a head", 5).range(0, 1000);
}

void SmoothNode::open(Context&) { smoother_ = std::make_unique<HeadPoseSmoother>(params_); }

void SmoothNode::process(Context& c) {
  auto heads = c.get<HeadPoses>("heads");
  c.emit("heads", smoother_->update(*heads));
}

}  // namespace perspecta::head_pose
