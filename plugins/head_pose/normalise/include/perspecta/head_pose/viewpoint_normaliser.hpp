// Viewpoint normalisation of a head-pose estimator (paper A §III-D-2, Eq. 1-4).
//
// The cloud D^K of a frame is moved into a frame P whose axes are those of the robot
// root R and whose origin lies `distance_m` (1 m) behind a head along R's x axis, so that
// the head appears as in the training data: straight ahead, level, 1 m away. D^P is
// rendered as the depth image of a virtual camera at P's origin (x of P forward, the
// training focal length: Biwi's, fx = fy = 575.816; a 320x320 window around the axis),
// the inner estimator runs on it, and its heads are mapped back into K (Eq. 2 / Eq. 4).
//
// Frames: T_R_P = translation(anchor_R - (d, 0, 0)) (Eq. 3 with d = distance_m);
// with `axis` line_of_sight (an addition to the paper), P is also turned about R's z axis by
// the azimuth a of the anchor seen from the camera, T_R_P = translation(anchor_R) Rz(a)
// translation(-d, 0, 0): the virtual camera looks at the head from the side the real camera
// saw it from, so a head at the table's side, turned 60 deg from the camera's line of sight
// but 90 deg from R's -x, appears turned 60 deg (the forest's training views reach 65 deg);
// p_P = T_P_R T_R_K p_K. The paper writes T_{K->P} = T_{K->R} T_{R->P} (Eq. 1); with
// column vectors and our T_a_b convention this is T_P_K = T_P_R T_R_K, the product that
// moves K's points into P. Heads: T_K_H = T_K_P T_P_H, centre_K = T_K_P centre_P.
//
// Anchors (where P is put, one inner estimate per anchor; several heads per frame):
// - skeleton mode (P*, Eq. 3-4): the skeleton's head positions, when the optional input
//   is present and not empty; otherwise the robot-frame anchors below (paper: "otherwise
//   we fall back to the default normalization").
// - robot_frame mode, `anchor`:
//   - fixed: P's origin at `origin_R_m`, a fixed offset from R (the paper's default P);
//   - head_tops (default): the tops of the highest blobs of the cloud in R (a person's head
//     is the highest part of their silhouette): local maxima of a 5 cm height map over the
//     floor plane, at least `anchor_separation_m` apart, between `min_head_height_m` and
//     `max_head_height_m` above R, no further than `max_range_m`; the anchor is
//     `head_drop_m` below the top;
//   - coarse: the heads the inner estimator finds in the unnormalised frame (falling back
//     to head_tops when it finds none).
// A head the inner estimator returns is kept when its centre lies within
// `accept_radius_m` of the anchor; heads found from two anchors closer than that are
// merged (the one with the higher confidence is kept).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/head_pose/depth_splatting.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::head_pose {

enum class NormaliseMode { robot_frame, skeleton };
enum class AnchorMode { fixed, head_tops, coarse };
enum class ViewAxis { robot_x, line_of_sight };   // P's x axis: R's (Eq. 3), or the camera's horizontal line of sight

struct NormaliserParams {
  NormaliseMode mode = NormaliseMode::robot_frame;
  AnchorMode anchor = AnchorMode::head_tops;
  double distance_m = 1.0;
  ViewAxis axis = ViewAxis::robot_x;
  Eigen::Vector3d origin_R = Eigen::Vector3d(0.6, 0.0, 0.5);   // anchor = fixed: P's origin in R
  // The training camera's focal length; a 320x320 window around P's axis (the head is there:
  // 320 px are 0.56 m at 1 m, the accept radius either side; the rest of the 640x480 image
  // only held patches too far from the anchor to be its head).
  Intrinsics virtual_K{575.816, 575.816, 160.0, 160.0, 320, 320};
  double crop_radius_m = 0.6;        // only points this close to the anchor are rendered (0 = all)
  double accept_radius_m = 0.3;
  double anchor_separation_m = 0.35;
  double min_head_height_m = -0.4, max_head_height_m = 1.5;   // head tops above R
  double max_range_m = 4.0;
  double head_drop_m = 0.11;
  int max_anchors = 6;
  SplatParams splat;
};

// One normalisation pass, kept for inspection (tests, plots).
struct NormalisedView {
  Eigen::Vector3d anchor_R = Eigen::Vector3d::Zero();
  Eigen::Isometry3d T_K_P = Eigen::Isometry3d::Identity();
  std::shared_ptr<const RgbdFrame> frame;   // the rendered virtual frame the inner estimator saw
  HeadPoses heads_P;    // the inner estimator's output, in P
};

class ViewpointNormaliser {
 public:
  using Estimator = std::function<HeadPoses(std::shared_ptr<const RgbdFrame>)>;

  ViewpointNormaliser(Estimator inner, NormaliserParams params);
  // Several copies of the inner estimator: the anchors' passes run in parallel (oneTBB),
  // anchor i on copy i mod n, each copy's anchors in order, so a copy is never called from two
  // threads at once. With copies that give the same heads for the same frame (as the forest
  // node does), the result is the one of the single-copy run, whatever the threads.
  ViewpointNormaliser(std::vector<Estimator> inners, NormaliserParams params);

  // Heads in K. `skeleton` may be null. `views` (optional) receives every pass.
  HeadPoses estimate(const RgbdFrame& frame, const HeadPositions* skeleton,
                     std::vector<NormalisedView>* views = nullptr) const;

  // Building blocks (public for tests).
  std::vector<Eigen::Vector3d> anchors(const RgbdFrame& frame, const HeadPositions* skeleton) const;
  std::vector<Eigen::Vector3d> head_tops(const RgbdFrame& frame) const;
  // T_R_P for a head at anchor_R (Eq. 3) or P's fixed origin, seen by a camera at camera_R
  // (used by `axis` line_of_sight only).
  Eigen::Isometry3d T_R_P(const Eigen::Vector3d& anchor_R,
                          const Eigen::Vector3d& camera_R = Eigen::Vector3d::Zero()) const;
  // The frame seen from P (Eq. 1): the depth image of the virtual camera at P's origin.
  RgbdFrame render_from(const RgbdFrame& frame, const Eigen::Isometry3d& T_P_K, const Eigen::Vector3d& anchor_K) const;

  const NormaliserParams& params() const { return params_; }

 private:
  std::vector<Estimator> inners_;
  NormaliserParams params_;
};

}  // namespace perspecta::head_pose
