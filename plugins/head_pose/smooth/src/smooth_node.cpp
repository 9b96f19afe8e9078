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
  // Bound in place (their defaults are SmootherParams').
  SmootherParams& o = params_;
  const SmootherParams d;
  s.param(o.fps, "fps", "frame rate: time between frames = index difference / fps", d.fps).range(0.1, 1000);
  s.param(o.position_noise_m, "position_noise_m", "measurement sigma of a head centre per axis (m)", d.position_noise_m)
      .range(1e-4, 1);
  s.param(o.angle_noise_deg, "angle_noise_deg", "measurement sigma of the orientation per axis (deg)",
          d.angle_noise_deg)
      .range(0.01, 90);
  s.param(o.acceleration_m_s2, "acceleration_m_s2", "white-noise acceleration of a head centre (m/s^2)",
          d.acceleration_m_s2)
      .range(1e-3, 100);
  s.param(o.angular_acceleration_deg_s2, "angular_acceleration_deg_s2",
          "white-noise angular acceleration of a head (deg/s^2)", d.angular_acceleration_deg_s2)
      .range(0.1, 1e5);
  s.param(o.initial_speed_m_s, "initial_speed_m_s", "sigma of a new track's velocity (m/s)", d.initial_speed_m_s)
      .range(1e-3, 10);
  s.param(o.initial_rate_deg_s, "initial_rate_deg_s", "sigma of a new track's angular rate (deg/s)",
          d.initial_rate_deg_s)
      .range(0.1, 3600);
  s.param(o.gate_m, "gate_m", "a head joins a track whose predicted centre is this close (m)", d.gate_m)
      .range(0.01, 5);
  s.param(o.max_missed, "max_missed", "frames a track survives without a head", d.max_missed).range(0, 1000);
}

void SmoothNode::open(Context&) { smoother_ = std::make_unique<HeadPoseSmoother>(params_); }

void SmoothNode::process(Context& c) {
  auto heads = c.get<HeadPoses>("heads");
  c.emit("heads", smoother_->update(*heads));
}

}  // namespace perspecta::head_pose
