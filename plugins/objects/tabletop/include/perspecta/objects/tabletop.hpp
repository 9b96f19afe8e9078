// objects.tabletop: markerless objects on a table (paper A §III-C). The table is the
// densest horizontal plane in a height band in front of the robot (TablePlane); the
// objects are the connected clusters (VoxelClusters) of the points above it inside its
// convex hull, less those that belong to people (PersonFilter); each is labelled by an
// ObjectClassifier learnt from labelled examples (tools/train_objects: the synthetic world's
// labels) and keeps its id across frames (ObjectTracker). Deviation: the paper finds blobs in
// the iCub's eye images and labels them with a deep network, then places them by stereo;
// here everything comes from the depth camera.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/node.hpp"
#include "perspecta/objects/object_classifier.hpp"
#include "perspecta/objects/object_tracker.hpp"
#include "perspecta/objects/person_filter.hpp"

namespace perspecta::objects {

struct TabletopOptions {
  double table_z_min_m = -0.6, table_z_max_m = 0.4;   // table heights searched, in R
  double max_range_m = 3.0;          // points farther than this from R (horizontally) are ignored
  double plane_distance_m = 0.015;   // RANSAC inlier distance of the table plane
  double max_tilt_deg = 10.0;        // the table's normal within this of R's vertical
  int min_table_points = 2000;
  double min_height_m = 0.012;       // object points at least this far above the plane (noise)
  double max_height_m = 0.45;        // and at most this
  double cluster_tolerance_m = 0.02; // clustering voxel is half of this (VoxelClusters)
  int min_cluster_points = 40;
  int max_cluster_points = 200000;
  PersonFilterOptions person;
};

struct TabletopCluster {
  Eigen::Vector3d centre_R = Eigen::Vector3d::Zero();   // estimated centre of the object
  double radius = 0;                                    // bounding-sphere radius estimate
  ClusterFeatures features;
  std::size_t points = 0;
};

struct TabletopResult {
  bool table_found = false;
  double table_z_R = 0;
  std::size_t table_points = 0;
  std::size_t band_points = 0;             // points in the table height band
  std::size_t person_parts = 0;            // clusters dropped as parts of people
  std::vector<TabletopCluster> clusters;   // ordered by x, then y (R)
};

// Segments the table and its objects in a cloud (frame K) with the camera mounting T_R_K;
// clusters at the people whose head centres (in R) are given are dropped.
TabletopResult segment_tabletop(const std::vector<Eigen::Vector3f>& points_K,
                                const std::vector<std::array<std::uint8_t, 3>>& colors, const Eigen::Isometry3d& T_R_K,
                                const TabletopOptions& options, const std::vector<Eigen::Vector3d>& heads_R = {});

// The committed default model (models/objects.json, or $PERSPECTA_MODELS/objects.json).
std::filesystem::path default_objects_model();

class TabletopNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;

 private:
  TabletopOptions opt_;
  std::string model_file_, learn_to_;
  double match_m_ = 0.08, max_distance_ = 3.0;
  int k_ = 3;
  bool keep_unknown_ = false, classify_ = true, track_ = true;
  std::vector<std::string> ignore_labels_;
  TrackerOptions tracking_;
  std::unique_ptr<ObjectClassifier> classifier_;   // null: no model (labels "object")
  ObjectClassifier learning_;
  ObjectTracker tracker_;
  std::string last_problem_;   // logged once per change
};

}  // namespace perspecta::objects
