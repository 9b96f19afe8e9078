#include "perspecta/sensors/virtual_camera.hpp"

#include <string>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/depth_splatting.hpp"

namespace perspecta::sensors {

Eigen::Isometry3d virtual_camera_from_source(const Eigen::Vector3d& head_centre_Ks, const VirtualCameraParams& p,
                                             Eigen::Isometry3d* T_R_Kv) {
  Eigen::Isometry3d T_Ks_R = Eigen::Isometry3d::Identity();
  T_Ks_R.translation() = Eigen::Vector3d(head_centre_Ks.x() - p.distance_m, head_centre_Ks.y(), 0.0);
  const Eigen::Isometry3d mount = camera_mount(p.height_m, deg2rad(p.pitch_deg));
  if (T_R_Kv) *T_R_Kv = mount;
  return (T_Ks_R * mount).inverse();
}

VirtualView view_from_virtual_camera(const RgbdFrame& frame, const HeadPoses& truth, const VirtualCameraParams& p) {
  const std::string where = frame.source.empty() ? "frame " + std::to_string(frame.index) : frame.source;
  if (truth.heads.empty())
    throw InvalidInput(where + ": no true head to place the virtual camera against (the truth of frame " +
                       std::to_string(truth.index) + " is empty)");
  if (frame.depth.empty()) throw InvalidInput(where + ": the frame has no depth image to reproject");
  Eigen::Isometry3d T_R_Kv;
  const Eigen::Isometry3d T_Kv_Ks = virtual_camera_from_source(truth.heads[0].centre_K, p, &T_R_Kv);
  VirtualView v;
  v.frame.index = frame.index;
  v.frame.stamp = frame.stamp;
  v.frame.sequence = frame.sequence;
  v.frame.source = frame.source;
  v.frame.intrinsics = p.intrinsics;
  v.frame.T_R_K = T_R_Kv;
  v.frame.depth = head_pose::reproject_depth(frame.depth, frame.intrinsics, T_Kv_Ks, p.intrinsics);
  v.truth.index = truth.index;
  v.truth.T_R_K = T_R_Kv;
  for (const HeadPose& h : truth.heads) {
    HeadPose m = h;
    m.centre_K = T_Kv_Ks * h.centre_K;
    m.T_K_H = T_Kv_Ks * h.T_K_H;
    v.truth.heads.push_back(m);
  }
  return v;
}

}  // namespace perspecta::sensors
