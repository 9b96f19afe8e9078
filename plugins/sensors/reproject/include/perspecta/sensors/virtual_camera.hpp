// A recorded depth frame and its true heads as seen by a virtual robot camera (paper A
// §VI-A: the robot's Kinect is 57.5 cm above its root, pitched 26° down, the person some
// metres ahead). Used to move the Biwi frames, recorded by a camera at head height facing
// the person, into the paper's robot camera (docs/head_pose.md, "Real Biwi frames from a
// virtual robot camera").
//
// Geometry (all camera frames are body frames K: x forward, y left, z up). The source
// camera K_s is taken as level. The virtual robot root R stands `distance_m` behind the
// first true head along K_s's x axis, on the head's line (y of the head) and at K_s's
// height, with K_s's axes:  T_Ks_R = translation(c_x - d, c_y, 0), c = the head centre in K_s.
// The virtual camera is mounted on R as the paper's: T_R_Kv = camera_mount(height, pitch).
// Every valid source pixel is moved by T_Kv_Ks = (T_Ks_R T_R_Kv)^-1 and splatted into the
// virtual image (head_pose::reproject_depth, a z-buffer with source-footprint squares);
// the true heads are moved by the same T_Kv_Ks.
#pragma once

#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::sensors {

struct VirtualCameraParams {
  double distance_m = 2.0;      // horizontal distance of the head ahead of the robot root
  double height_m = 0.575;      // camera above the root (paper A: 57.5 cm)
  double pitch_deg = 26.0;      // camera pitched down (paper A: 26°)
  Intrinsics intrinsics{575.816, 575.816, 320.0, 240.0, 640, 480};   // of the virtual depth image
};

// T_Kv_Ks: the source camera's body frame into the virtual camera's, for a head centre
// `head_centre_Ks` in the source camera; T_R_Kv (the virtual mount) through `T_R_Kv`.
Eigen::Isometry3d virtual_camera_from_source(const Eigen::Vector3d& head_centre_Ks, const VirtualCameraParams& p,
                                             Eigen::Isometry3d* T_R_Kv = nullptr);

struct VirtualView {
  RgbdFrame frame;   // depth only: the colour of the source is not reprojected
  HeadPoses truth;
};

// The frame and its true heads as the virtual camera sees them; the camera is placed
// against truth.heads[0] (throws InvalidInput naming frame.source when truth has no head
// or the frame has no depth).
VirtualView view_from_virtual_camera(const RgbdFrame& frame, const HeadPoses& truth, const VirtualCameraParams& p);

}  // namespace perspecta::sensors
