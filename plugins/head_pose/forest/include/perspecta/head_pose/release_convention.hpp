// The release's head-pose convention and its conversion to the project's frames.
//
// The release (and the Biwi ground truth it was trained on) reports a head as
// (x, y, z) in millimetres in the depth camera's optical frame (x right, y down,
// z forward) and (pitch, yaw, roll) in degrees. Its demo draws the face direction as
//   d = Rx(pitch) Ry(yaw) Rz(roll) * (0, 0, -1)
// i.e. the angles compose a rotation R_opt_M from a head "model" frame M to the optical
// frame: M coincides with the optical axes when the person faces the camera
// (x_M = the person's left, y_M = down, z_M = backwards out of the face). The
// ground-truth test (tests/plugins/head_pose/forest) checks this against the Biwi
// frames: the nose, found in the depth data, lies along d.
//
// The project's head frame H (DESIGN.md §5) has x along the gaze, y to the person's
// left, z up. In M coordinates: x_H = (0, 0, -1), y_H = (1, 0, 0), z_H = (0, -1, 0), so
//   R_K_H = R_body_optical * Rx(pitch) Ry(yaw) Rz(roll) * R_M_H.
// Signs (tests/plugins/head_pose/forest/test_convention.cpp): positive release yaw turns
// the face to the person's right (image left), positive pitch turns it down, positive
// roll tilts the top of the head to the person's left. In Eq. 10 terms of H in a frame
// facing the person that is yaw_H = -yaw, pitch_H = +pitch, roll_H = -roll.
//
// Nose tip: the release estimates the head centre only. The origin of H is the nose
// tip, placed at a fixed offset from the centre in head axes, `nose_H` (metres). The
// default is measured on the three Biwi frames: the most protruding depth point along
// the ground-truth gaze lies 64 mm in front of the Biwi head centre and 5 mm above it
// (lateral offset within +-7 mm), see BiwiNoseLiesAlongTheGaze.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/head_poses.hpp"

namespace perspecta::head_pose {

// Nose tip relative to the head centre in H axes (metres), measured on the Biwi frames.
inline Eigen::Vector3d default_nose_offset_H() { return {0.064, 0.0, 0.005}; }

// A head in the release's units and convention.
struct ReleasePose {
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();   // optical frame
  double pitch_deg = 0, yaw_deg = 0, roll_deg = 0;
};

// Rotation from the head model frame M to the optical frame: Rx(pitch) Ry(yaw) Rz(roll).
inline Eigen::Matrix3d release_rotation(double pitch_deg, double yaw_deg, double roll_deg) {
  return (Eigen::AngleAxisd(deg2rad(pitch_deg), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(deg2rad(yaw_deg), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(deg2rad(roll_deg), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// Inverse of release_rotation: (pitch, yaw, roll) in degrees, yaw in [-90, 90].
inline Eigen::Vector3d release_angles(const Eigen::Matrix3d& R) {
  const double yaw = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  const double pitch = std::atan2(-R(1, 2), R(2, 2));
  const double roll = std::atan2(-R(0, 1), R(0, 0));
  return {rad2deg(pitch), rad2deg(yaw), rad2deg(roll)};
}

// H axes expressed in M: columns x_H, y_H, z_H.
inline Eigen::Matrix3d R_M_H() {
  Eigen::Matrix3d R;
  R << 0, 1, 0,  //
      0, 0, -1,  //
      -1, 0, 0;
  return R;
}

// R_K_H from the release's angles.
inline Eigen::Matrix3d rotation_K_H(const ReleasePose& p) {
  return R_body_optical() * release_rotation(p.pitch_deg, p.yaw_deg, p.roll_deg) * R_M_H();
}

// Release pose -> HeadPose in the camera body frame K (metres, nose-tip frame).
inline HeadPose head_pose_from_release(const ReleasePose& p, const Eigen::Vector3d& nose_H = default_nose_offset_H()) {
  HeadPose h;
  h.centre_K = optical_to_body(p.centre_mm / 1000.0);
  const Eigen::Matrix3d R = rotation_K_H(p);
  h.T_K_H = Eigen::Isometry3d::Identity();
  h.T_K_H.linear() = R;
  h.T_K_H.translation() = h.centre_K + R * nose_H;
  return h;
}

// HeadPose (centre and orientation in K) -> release convention.
inline ReleasePose release_from_head_pose(const HeadPose& h) {
  ReleasePose p;
  p.centre_mm = body_to_optical(h.centre_K) * 1000.0;
  const Eigen::Matrix3d R_opt_M = R_body_optical().transpose() * h.T_K_H.linear() * R_M_H().transpose();
  const Eigen::Vector3d a = release_angles(R_opt_M);
  p.pitch_deg = a[0];
  p.yaw_deg = a[1];
  p.roll_deg = a[2];
  return p;
}

// The head's yaw, pitch and roll (Eq. 10, degrees) relative to a frame F facing the camera
// (x_F towards the camera, z_F up: F = K turned by 180 deg about z), so that a head facing
// the camera has yaw 0 and a head looking down a positive pitch. The calibration of the
// forest's angles (forest.hpp, AngleCalibration) is expressed in these angles.
inline Eigen::Vector3d facing_ypr_deg(const ReleasePose& p) {
  const Eigen::Matrix3d R_K_F = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d a = ypr_from_rotation(R_K_F.transpose() * rotation_K_H(p));
  return {rad2deg(a[0]), rad2deg(a[1]), rad2deg(a[2])};
}

// `p` with its orientation replaced by the one of facing yaw, pitch, roll (degrees).
inline ReleasePose with_facing_ypr_deg(ReleasePose p, const Eigen::Vector3d& ypr_deg) {
  const Eigen::Matrix3d R_K_F = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_K_H =
      R_K_F * rotation_from_ypr(deg2rad(ypr_deg[0]), deg2rad(ypr_deg[1]), deg2rad(ypr_deg[2]));
  const Eigen::Vector3d a = release_angles(R_body_optical().transpose() * R_K_H * R_M_H().transpose());
  p.pitch_deg = a[0];
  p.yaw_deg = a[1];
  p.roll_deg = a[2];
  return p;
}

}  // namespace perspecta::head_pose
