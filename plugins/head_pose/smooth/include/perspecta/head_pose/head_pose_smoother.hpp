// Smoothing head poses over time, per person: a constant-velocity Kalman filter on each
// head's centre and, on the rotation group, on its orientation (error-state form: the
// innovation is the rotation vector from the predicted to the measured orientation).
//
// Heads are filtered in the robot frame R (a moving camera on a still robot does not move
// them). Each frame's heads are associated with the tracks by their centres: nearest pairs
// first, within `gate_m` of a track's predicted centre; an unmatched head starts a track
// with a new id, a track unmatched for more than `max_missed` frames ends. Ids therefore
// stay with a person across frames whatever order the estimator reports the heads in.
//
// Per axis the state is (value, rate) with F = [1 dt; 0 1], white-noise acceleration
// Q = a^2 [dt^4/4 dt^3/2; dt^3/2 dt^2] and measurement variance sigma^2; the three axes
// share one covariance (isotropic noise), for the centre and for the orientation alike.
// The nose tip keeps the offset from the centre (in head axes) of the latest measurement.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perspecta/messages/head_poses.hpp"

namespace perspecta::head_pose {

struct SmootherParams {
  double fps = 30;                              // frame rate: dt = index difference / fps
  double position_noise_m = 0.015;              // measurement sigma of a head centre, per axis
  double angle_noise_deg = 5;                   // measurement sigma of the orientation, per axis
  double acceleration_m_s2 = 2.0;               // white-noise acceleration of the centre
  double angular_acceleration_deg_s2 = 400;     // white-noise angular acceleration
  double initial_speed_m_s = 0.5;               // sigma of a new track's velocity
  double initial_rate_deg_s = 90;               // sigma of a new track's angular rate
  double gate_m = 0.3;                          // association radius around a predicted centre
  int max_missed = 5;                           // frames a track survives without a head
};

// A 2-state (value, rate) covariance shared by three axes.
struct AxisCovariance {
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity();
  // Predicts over dt with white-noise acceleration a (units / s^2).
  void predict(double dt, double a);
  // Measurement update with variance r; returns the gains (value, rate).
  Eigen::Vector2d update(double r);
};

struct HeadTrack {
  int id = 0;
  std::int64_t last_index = 0;
  int missed = 0;
  Eigen::Vector3d centre_R = Eigen::Vector3d::Zero(), velocity_R = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_R_H = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_R = Eigen::Vector3d::Zero();   // angular velocity, rad/s, R axes
  Eigen::Vector3d nose_H = Eigen::Vector3d::Zero();   // nose tip relative to the centre, head axes
  AxisCovariance position, orientation;
  double confidence = 0;
};

class HeadPoseSmoother {
 public:
  explicit HeadPoseSmoother(SmootherParams params);

  // Filters one frame's heads (in K, mapped into R by heads.T_R_K); returns the heads that
  // were measured this frame, smoothed, with their track ids, in the same K. A frame index
  // that does not increase starts over (a new sequence).
  HeadPoses update(const HeadPoses& heads);

  const std::vector<HeadTrack>& tracks() const { return tracks_; }
  const SmootherParams& params() const { return params_; }

 private:
  void predict(HeadTrack& t, double dt) const;
  void correct(HeadTrack& t, const Eigen::Vector3d& centre_R, const Eigen::Quaterniond& q_R_H) const;
  HeadTrack start(const HeadPose& h, const Eigen::Isometry3d& T_R_K, std::int64_t index);

  SmootherParams params_;
  std::vector<HeadTrack> tracks_;
  int next_id_ = 0;
  bool started_ = false;
  std::int64_t last_index_ = 0;
};

}  // namespace perspecta::head_pose
