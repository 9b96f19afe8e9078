// The tracked object's 6-D pose from one RGB-D frame (paper B §IV, Eq. 6-8).
//
// Position (Eq. 6): the depth z at the tracked feature (u_f, v_f), back-projected with the
// pinhole model. Orientation: the surface normal o_z from the cross product of two
// in-surface vectors (Eq. 7), and the in-surface axis o_x along the principal axis of the
// depth weight mask (Eq. 8); o_y = o_z x o_x; R = [o_x o_y o_z]. As in the paper's
// experiments, the depth is Gaussian-filtered and Eq. 7 and 8 are averaged over
// zeta in {2, 5, 8, 14, 20} pixels.
//
// Frames: Eq. 6-8 are evaluated in the camera's optical frame (x right, y down, z
// forward); the result T_K_O is in the camera body frame K (x forward, y left, z up).
// With Eq. 7 as written, o_z points from the surface toward the camera (the face's
// outward normal), o_x points to increasing u.
//
// Deviations (stated in docs/tracking.md): the weight mask is the 4-connected component
// of the depth band [z0 - delta_near, z0 + delta_far] (z0 the median raw depth at the
// feature) that holds the feature, in the track's box enlarged by mask_margin (so clutter
// at the same depth does not tilt the axis); the Gaussian filter is a convolution
// normalised over the mask's pixels (neither holes nor the background across the
// object's border pull the depth); a zeta whose end points leave that component is skipped
// (at the object's border the difference would measure the background); Eq. 8's
// w(u + zeta, v + zeta tan(alpha)) is taken along the unit direction (cos a, sin a) so a
// steep axis does not reach far outside the object; and o_x is made orthogonal to o_z
// (Gram-Schmidt) before o_y = o_z x o_x, so that R is a rotation. Under foreshortening
// the mask's image axis is not the projection of the object's 3-D axis (a few degrees at
// 15-20 deg of tilt); axis = "surface" measures it on the back-projected surface instead.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/image.hpp"
#include "perspecta/messages/tracking.hpp"

namespace perspecta::pose {

// Where the principal axis is measured: in the image (paper: the mask's axis in the image,
// lifted to 3-D by Eq. 8), or on the surface (the axis of the mask's back-projected points
// within the surface plane, free of foreshortening; not in the paper).
enum class PoseAxis { image, surface };

// The node's parameters bind straight into these members, so each default is declared here only.
struct RgbdPoseOptions {
  std::vector<double> zetas = {2, 5, 8, 14, 20};   // pixel distances of Eq. 7 and 8 (paper §VI)
  double gaussian_sigma_px = 2.0;                   // depth smoothing (0: none)
  double delta_near_m = 0.05, delta_far_m = 0.05;   // depth band of the weight mask (Eq. 3)
  double mask_margin = 0.25;                        // mask region: the box enlarged by this fraction per side
  bool skip_outside_mask = true;                    // drop a zeta whose end points leave the object
  PoseAxis axis = PoseAxis::image;
};

struct RgbdPoseResult {
  bool valid = false;
  std::string reason;                        // why not valid
  Eigen::Vector3d p_optical = Eigen::Vector3d::Zero();   // Eq. 6
  Eigen::Matrix3d R_optical_O = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d T_K_O = Eigen::Isometry3d::Identity();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();          // roll, pitch, yaw of T_K_O
  double alpha_rad = 0;                      // principal axis of the mask to the image's u axis
  int normals_used = 0, axes_used = 0;       // zetas that contributed to o_z, o_x
  int mask_pixels = 0;
};

class RgbdObjectPoseEstimator {
 public:
  explicit RgbdObjectPoseEstimator(RgbdPoseOptions o = {});

  // `point` is the tracked feature (the marker), `box` the track's box. Throws
  // InvalidInput for an empty depth image or intrinsics of another size; returns an
  // invalid result (with a reason) when the feature has no usable depth.
  RgbdPoseResult estimate(const DepthImage& depth, const Intrinsics& K, const Rect& box, const Eigen::Vector2d& point);

  const RgbdPoseOptions& options() const { return opt_; }

 private:
  RgbdPoseOptions opt_;
  std::vector<float> kernel_;
  // Working buffers over the region of interest.
  std::vector<float> filtered_, tmp_num_, tmp_den_;
  std::vector<std::uint8_t> mask_;
  std::vector<int> stack_;
};

// Angle (radians) between two rotations.
double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace perspecta::pose
