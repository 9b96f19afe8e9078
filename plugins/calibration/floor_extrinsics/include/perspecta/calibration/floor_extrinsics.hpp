// calibration.floor_extrinsics: the camera-to-robot transform T_R_K from the floor
// (paper A §III-E). Starting from the roughly known mounting, the floor plane is found in
// the cloud (RANSAC, PCL) among the points near where the floor should be; its normal gives
// the tilt theta* (and the roll), its distance the camera's height. The forward and sideways
// offsets and the yaw cannot be seen on a floor and are kept from the rough mounting.
// Deviation: Eq. 5 writes the single rotation as one about z; the camera is tilted down
// about its y axis (pitch), which is what the floor fixes here (paper §VI: 26 degrees down).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/node.hpp"

namespace perspecta::calibration {

struct FloorFitOptions {
  double root_height_m = 0.85;      // the robot root R above the floor (robot kinematics)
  double distance_m = 0.02;         // RANSAC inlier distance
  double max_angle_deg = 15.0;      // the floor's normal within this of the rough mounting's vertical
  double band_m = 0.3;              // only points within this of the expected floor height
  int iterations = 500;             // RANSAC iterations
  int min_inliers = 500;
};

struct FloorExtrinsics {
  Eigen::Isometry3d T_R_K = Eigen::Isometry3d::Identity();
  double tilt_rad = 0, roll_rad = 0;   // pitch (positive: looking down) and roll of K in R
  double camera_height_m = 0;          // the camera above the floor
  Eigen::Vector4d plane_K = Eigen::Vector4d::Zero();   // n . p + d = 0, n up, in K
  std::size_t inliers = 0, candidates = 0;
  double rms_m = 0;                    // inliers' distance to the plane
};

// Fits the floor in `points_K` (camera body frame) around where `rough_T_R_K` puts it.
// Returns nothing when too few points support a floor plane.
std::optional<FloorExtrinsics> estimate_floor_extrinsics(const std::vector<Eigen::Vector3f>& points_K,
                                                         const Eigen::Isometry3d& rough_T_R_K,
                                                         const FloorFitOptions& options);

class FloorExtrinsicsNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

  // What the floor is fitted with: the parameters, bound in place (their defaults are
  // FloorFitOptions').
  const FloorFitOptions& options() const { return opt_; }

 private:
  // The parameters, bound in setup: the fit's (their defaults are FloorFitOptions') and the
  // node's own, the rough mounting (their defaults are the declarations).
  FloorFitOptions opt_;
  std::string initial_, mode_;
  double tilt_deg_{}, height_m_{}, forward_m_{}, yaw_deg_{};
  std::optional<FloorExtrinsics> held_;
  bool warned_ = false;
};

}  // namespace perspecta::calibration
