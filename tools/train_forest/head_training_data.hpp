// Rendered training data for the head-pose forest: MakeHuman heads with random morph
// weights and the built-in parametric head, on a torso, seen by a Kinect-like depth camera
// (the synthetic world's renderer and noise model). Two kinds of views:
// - camera: the head 0.8-1.25 m in front of the camera at random Biwi-like poses, the
//   image as the camera sees it (the release's training setup);
// - normalised: the head 0.9-2.7 m from the robot's camera (the paper's mount: 57.5 cm
//   above R, 26 deg down), turned and pitched as people at a table are, the camera's noisy
//   image moved into P and splatted by head_pose.normalise's own ViewpointNormaliser
//   (anchored on a head top it finds, or on a skeleton-like noisy head centre): the views
//   the forest sees behind the normalisation.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perspecta/head_pose/forest_trainer.hpp"
#include "perspecta/head_pose/training_samples.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::head_pose {

enum class TrainingViews { camera, normalised };

// Ranges of the normalised views (robot frame R: x towards the people, z up).
struct NormalisedViewOptions {
  double min_distance_m = 0.9, max_distance_m = 2.7;   // head centre, horizontally from R
  double lateral_m = 0.6;                              // |y| of the head centre in R
  double min_height_m = 0.15, max_height_m = 0.55;     // head centre above R (camera: 0.575)
  double camera_height_jitter_m = 0.03, camera_tilt_jitter_deg = 3;   // around the paper's mount
  double yaw_deg = 70;                                 // head turned from facing the robot, +-
  double min_pitch_deg = -20, max_pitch_deg = 45;      // Eq. 10 pitch, positive = looking down
  double roll_deg = 15;
  double table_probability = 0.6;                      // a table in front of the person
  double head_top_anchor_fraction = 0.6;               // else a skeleton-like anchor
  double skeleton_noise_m = 0.03;                      // uniform +- per axis around the head centre
  int table_objects = 0;                               // up to this many objects on the table (0 = none)
  double decoy_fraction = 0;                           // views anchored on a top that is not the head
};

struct TrainingDataOptions {
  int images = 300;
  TrainingViews views = TrainingViews::camera;
  NormalisedViewOptions normalised;
  double parametric_fraction = 0.2;       // share of parametric heads (the rest MakeHuman)
  double yaw_deg = 75, pitch_deg = 60, roll_deg = 30;   // uniform in +-range (release convention)
  double min_distance_m = 0.8, max_distance_m = 1.25;   // head centre depth
  double lateral_m = 0.12;                // head centre offset from the optical axis (x and y)
  double clutter_probability = 0.5;       // a box or wall near the person
  bool noise = true;                      // Kinect-like depth noise
  SampleOptions samples;
  std::uint64_t seed = 1;
  int threads = 0;
  std::filesystem::path makehuman_dir;    // empty: parametric heads only
};

struct TrainingData {
  TrainingSet set;
  Eigen::Vector3d mean_nose_G = Eigen::Vector3d::Zero();   // nose tip relative to the head centre, head axes
  int makehuman_heads = 0, parametric_heads = 0;
};

// One rendered validation image: depth (full 640x480 Kinect-like camera, or the 640x480
// normalised view) and its true pose in that image's optical frame.
struct ValidationImage {
  DepthImage depth;
  Intrinsics K;
  ReleasePose truth;
};
// Images rendered like the training ones (with `seed`), for held-out validation.
std::vector<ValidationImage> render_validation_images(const TrainingDataOptions& options, int count);

// One normalised training view with everything it was made from (for tests): the robot
// camera's frame, the true head G in R, the anchor P was put on, the window of the virtual
// camera (depth, intrinsics, head-pixel labels) and the label in that window's optical frame.
struct NormalisedSample {
  RgbdFrame camera;                     // the robot camera's noisy frame (T_R_K, intrinsics)
  Eigen::Isometry3d T_R_G = Eigen::Isometry3d::Identity();   // head centre frame (H's axes) in R
  Eigen::Vector3d nose_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d anchor_R = Eigen::Vector3d::Zero();
  DepthImage depth;                     // the virtual camera's window
  Intrinsics K;
  std::vector<std::uint16_t> label;     // 1 = head pixel
  ReleasePose pose;                     // the training label
  bool makehuman = false;
  bool decoy = false;                   // anchored away from the head: negatives only
};
// Image `index` of options (views = normalised) as render_training_data renders it.
NormalisedSample render_normalised_sample(const TrainingDataOptions& options, int index);

// Renders options.images images (in parallel; image i depends only on (seed, i)) and
// extracts their patches. `progress(done, total)` is called from the calling thread.
TrainingData render_training_data(const TrainingDataOptions& options,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace perspecta::head_pose
