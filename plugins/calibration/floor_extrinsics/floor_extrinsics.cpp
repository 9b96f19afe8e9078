#include "perspecta/calibration/floor_extrinsics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <tbb/parallel_invoke.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace perspecta::calibration {

std::optional<FloorExtrinsics> estimate_floor_extrinsics(const std::vector<Eigen::Vector3f>& points_K,
                                                         const Eigen::Isometry3d& rough_T_R_K,
                                                         const FloorFitOptions& o) {
  // Where the rough mounting expects the floor: z_R = -root_height, i.e. up_K . p = -h0.
  const Eigen::Vector3d up_K = rough_T_R_K.linear().transpose() * Eigen::Vector3d::UnitZ();
  const double h0 = rough_T_R_K.translation().z() + o.root_height_m;   // camera above the floor
  pcl::PointCloud<pcl::PointXYZ>::Ptr near(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points_K) {
    if (!p.allFinite()) continue;
    if (std::abs(up_K.dot(p.cast<double>()) + h0) <= o.band_m) near->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  FloorExtrinsics e;
  e.candidates = near->size();
  if (int(near->size()) < o.min_inliers) return std::nullopt;

  // RANSAC for a plane whose normal is within max_angle of the expected vertical.
  pcl::SACSegmentation<pcl::PointXYZ> seg;   // deterministic: PCL seeds its generator with a constant
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(up_K.cast<float>());
  seg.setEpsAngle(deg2rad(o.max_angle_deg));
  seg.setDistanceThreshold(o.distance_m);
  seg.setMaxIterations(o.iterations);
  seg.setInputCloud(near);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  if (int(inliers.indices.size()) < o.min_inliers || coeff.values.size() != 4) return std::nullopt;

  // Least-squares refinement of the plane on the inliers (centroid and smallest eigenvector).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : inliers.indices) mean += near->points[std::size_t(i)].getVector3fMap().cast<double>();
  mean /= double(inliers.indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : inliers.indices) {
    const Eigen::Vector3d d = near->points[std::size_t(i)].getVector3fMap().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
  if (n.dot(up_K) < 0) n = -n;   // pointing up
  const double d = -n.dot(mean);  // n . p + d = 0; the camera (origin) is d above the plane
  double ss = 0;
  for (int i : inliers.indices) {
    const double r = n.dot(near->points[std::size_t(i)].getVector3fMap().cast<double>()) + d;
    ss += r * r;
  }
  e.inliers = inliers.indices.size();
  e.rms_m = std::sqrt(ss / double(e.inliers));
  e.plane_K << n, d;
  e.camera_height_m = d;
  // n_K = R^T z for R = Rz(yaw) Ry(pitch) Rx(roll): (-sin pitch, cos pitch sin roll, cos pitch cos roll).
  e.tilt_rad = std::asin(std::clamp(-n.x(), -1.0, 1.0));
  e.roll_rad = std::atan2(n.y(), n.z());
  const Eigen::Vector3d ypr0 = ypr_from_rotation(rough_T_R_K.linear());
  const Eigen::Vector3d t0 = rough_T_R_K.translation();
  e.T_R_K = pose_from_ypr({t0.x(), t0.y(), d - o.root_height_m}, ypr0.x(), e.tilt_rad, e.roll_rad);
  return e;
}

void FloorExtrinsicsNode::setup(Spec& s) {
  s.describe(
      "Camera-to-robot extrinsics from the floor (paper A §III-E): RANSAC (PCL) finds the floor plane near where the "
      "roughly known mounting expects it; its normal gives the tilt theta* and the roll, its distance the height. "
      "Re-emits the cloud (and frame) with the estimated T_R_K.");
  s.input<PointCloud>("cloud", "a cloud in the camera body frame K that shows some floor");
  s.optional_input<RgbdFrame>("frame", "a frame to re-emit with the estimated T_R_K");
  s.output<PointCloud>("cloud", "the input cloud with the estimated T_R_K");
  s.output<RgbdFrame>("frame", "the input frame with the estimated T_R_K (when connected)");
  s.output<Metrics>("extrinsics",
                    "tilt_deg, roll_deg, height_m, camera_height_m, inliers, rms_m (NaN until found); no_floor: 1 when "
                    "this frame was searched and showed no floor");
  s.param(initial_, "initial", "rough mounting: from these parameters or from the cloud's T_R_K", "params")
      .choices({"params", "cloud"});
  s.param(tilt_deg_, "tilt_deg", "rough tilt of the camera, looking down (degrees)", 26.0).range(-90, 90);
  s.param(height_m_, "height_m", "rough height of the camera above the robot root R (m)", 0.575).range(-10, 10);
  s.param(forward_m_, "forward_m", "offset of the camera ahead of R (m), kept", 0.0).range(-10, 10);
  s.param(yaw_deg_, "yaw_deg", "yaw of the camera in R (degrees), kept", 0.0).range(-180, 180);
  // Bound in place (their defaults are FloorFitOptions').
  FloorFitOptions& o = opt_;
  const FloorFitOptions d;
  s.param(o.root_height_m, "root_height_m", "the robot root R above the floor (m)", d.root_height_m).range(-10, 10);
  s.param(o.distance_m, "distance_m", "RANSAC inlier distance (m)", d.distance_m).range(0.001, 1.0);
  s.param(o.max_angle_deg, "max_angle_deg", "the floor's normal within this of the rough vertical (degrees)",
          d.max_angle_deg)
      .range(0.1, 89.0);
  s.param(o.band_m, "band_m", "only points within this of the expected floor height (m)", d.band_m).range(0.01, 10.0);
  s.param(o.iterations, "iterations", "RANSAC iterations", d.iterations).range(1, 100000);
  s.param(o.min_inliers, "min_inliers", "fewest floor points accepted", d.min_inliers).range(3, 10000000);
  s.param(mode_, "mode", "once: estimate until found, then hold; every_frame: re-estimate each frame", "once")
      .choices({"once", "every_frame"});
}

void FloorExtrinsicsNode::open(Context&) {
  held_.reset();
  warned_ = false;
}

void FloorExtrinsicsNode::process(Context& c) {
  auto cloud = c.get<PointCloud>("cloud");
  if (cloud->frame != "K")
    throw InvalidInput(c.node_name() + ": expected a cloud in the camera body frame K, got frame '" + cloud->frame + "'");
  const Eigen::Isometry3d rough = initial_ == "cloud" ? cloud->T_R_K
                                                      : camera_mount(height_m_, deg2rad(tilt_deg_), forward_m_,
                                                                     deg2rad(yaw_deg_));
  bool found_now = false, tried = false;
  if (!held_ || mode_ == "every_frame") {
    tried = true;
    auto e = estimate_floor_extrinsics(cloud->points, held_ ? held_->T_R_K : rough, opt_);
    if (e) held_ = e, found_now = true;
  }
  // No floor in view: the last estimate (or the rough mounting) is used, and said so once.
  if (tried && !found_now && !warned_) {
    c.log("frame " + std::to_string(cloud->index) + ": no floor found (" +
          (cloud->points.empty() ? std::string("the cloud is empty") : "too few points near the expected floor") +
          "); using " + (held_ ? "the last estimate" : "the rough mounting"));
    warned_ = true;
  }
  if (found_now) warned_ = false;
  const Eigen::Isometry3d T_R_K = held_ ? held_->T_R_K : rough;
  Metrics m;
  m.index = cloud->index;
  const double nan = std::nan("");
  m.set("tilt_deg", held_ ? rad2deg(held_->tilt_rad) : nan);
  m.set("roll_deg", held_ ? rad2deg(held_->roll_rad) : nan);
  m.set("height_m", held_ ? held_->T_R_K.translation().z() : nan);
  m.set("camera_height_m", held_ ? held_->camera_height_m : nan);
  m.set("inliers", held_ ? double(held_->inliers) : 0.0);
  m.set("rms_m", held_ ? held_->rms_m : nan);
  m.set("no_floor", tried && !found_now ? 1.0 : 0.0);
  c.emit("extrinsics", std::move(m));
  // The cloud and the frame go on with the estimate: a message is immutable once emitted, so
  // each is copied, unless it already carries this T_R_K (then the input itself goes on). The
  // copies (6.7 MB for a 640x480 frame and its cloud) come before every other node of the
  // graph, so the two run side by side.
  auto f = c.get_if<RgbdFrame>("frame");
  std::shared_ptr<const PointCloud> cloud_out = cloud;
  std::shared_ptr<const RgbdFrame> frame_out = f;
  const auto copy_cloud = [&] {
    if (cloud->T_R_K.matrix() == T_R_K.matrix()) return;
    auto out = std::make_shared<PointCloud>(*cloud);
    out->T_R_K = T_R_K;
    cloud_out = std::move(out);
  };
  const auto copy_frame = [&] {
    if (!f || f->T_R_K.matrix() == T_R_K.matrix()) return;
    auto g = std::make_shared<RgbdFrame>(*f);
    g->T_R_K = T_R_K;
    frame_out = std::move(g);
  };
  tbb::parallel_invoke(copy_cloud, copy_frame);
  c.emit("cloud", cloud_out);
  if (frame_out) c.emit("frame", frame_out);
}

}  // namespace perspecta::calibration
