// Reading a TUM RGB-D benchmark folder (Sturm et al. 2012 file formats):
//   rgb.txt, depth.txt   "timestamp filename" per line, '#' starts a comment
//   rgb/*.png            8-bit colour, registered 1:1 to depth by the recording driver
//   depth/*.png          16-bit depth, value / depth_scale = metres (5000 in the benchmark), 0 = none
//   groundtruth.txt      "timestamp tx ty tz qx qy qz qw": the colour camera's optical
//                        centre in the motion-capture world (optional)
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/sensors/image_files.hpp"  // read_depth_png, read_color_image

namespace perspecta::sensors {

struct TumStampedFile {
  double stamp = 0.0;
  std::filesystem::path file;  // absolute (folder / name)
};

struct TumPose {
  double stamp = 0.0;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

// Parses rgb.txt / depth.txt. Throws InvalidInput naming the file and line.
std::vector<TumStampedFile> read_tum_file_list(const std::filesystem::path& list_file);
// Parses groundtruth.txt (sorted by time on return). Throws InvalidInput naming the file and line.
std::vector<TumPose> read_tum_groundtruth(const std::filesystem::path& file);

// Pairs of (rgb index, depth index), one-to-one, as TUM's associate.py: every pair
// with |t_rgb - t_depth| < max_difference, accepted greedily from the closest, then
// sorted by the colour timestamp.
std::vector<std::pair<std::size_t, std::size_t>> associate_by_time(const std::vector<double>& a,
                                                                   const std::vector<double>& b, double max_difference);

// Pose of the optical frame in the world at time t: linear interpolation of the
// translation and slerp of the rotation between the two bracketing samples, if they are
// at most `max_gap` seconds apart; nullopt outside the trajectory or across a gap.
std::optional<Eigen::Isometry3d> interpolate_pose(const std::vector<TumPose>& poses, double t, double max_gap);

struct TumRgbdOptions {
  double max_difference_s = 0.02;                           // association of colour and depth timestamps
  double depth_scale = 5000.0;                              // depth PNG units per metre
  Intrinsics intrinsics;                                    // fx fy cx cy (width/height taken from the images)
  Eigen::Isometry3d T_R_K = Eigen::Isometry3d::Identity();  // camera mount on the robot root
  bool use_groundtruth = true;
  double groundtruth_max_gap_s = 0.1;
};

class TumRgbdReader {
 public:
  // Reads the lists, associates them; images are read frame by frame.
  TumRgbdReader(std::filesystem::path folder, TumRgbdOptions options);

  std::size_t size() const { return pairs_.size(); }
  bool has_groundtruth() const { return !groundtruth_.empty(); }
  // Frame i (0-based): depth in metres, BGR colour, T_W_R when the ground truth covers
  // its colour timestamp. T_W_R = T_W_optical * T_optical_K * T_K_R (see docs).
  std::shared_ptr<RgbdFrame> read(std::size_t i) const;

  double rgb_stamp(std::size_t i) const { return rgb_[pairs_.at(i).first].stamp; }
  double depth_stamp(std::size_t i) const { return depth_[pairs_.at(i).second].stamp; }

 private:
  std::filesystem::path folder_;
  TumRgbdOptions opt_;
  std::vector<TumStampedFile> rgb_, depth_;
  std::vector<TumPose> groundtruth_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
};

// World pose of the robot root from the world pose of the optical frame.
Eigen::Isometry3d robot_pose_from_optical_pose(const Eigen::Isometry3d& T_W_optical, const Eigen::Isometry3d& T_R_K);

}  // namespace perspecta::sensors
