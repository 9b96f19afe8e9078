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
#include <cstdint>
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
  double min_table_width_m = 0.2;    // narrowest extent of the table's outline
  double outline_margin_m = 0.0;     // object points up to this far outside the outline count as on the table
  double min_height_m = 0.012;       // object points at least this far above the plane (noise)
  double max_height_m = 0.45;        // and at most this
  double cluster_tolerance_m = 0.02; // clustering voxel is half of this (VoxelClusters)
  bool cluster_point_gap = true;     // voxels join only through points within the voxel size (split close objects)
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
  std::size_t heads_on_table = 0;          // heads ignored by the person filter: low over the table (objects)
  std::vector<TabletopCluster> clusters;   // ordered by x, then y (R)
};

// What became of each point of the cloud (diagnostics: why an object was not found,
// perspecta-train-objects --diagnose).
enum class PointFate : std::uint8_t {
  invalid,           // not finite
  out_of_range,      // behind the camera's x = 0 plane of R or beyond max_range_m
  no_table,          // no table was found in the frame
  off_table_height,  // below min_height_m above the plane (the table itself, the floor) or above max_height_m
  outside_outline,   // above the table's plane but outside its outline
  small_cluster,     // in a cluster of fewer than min_cluster_points
  large_cluster,     // in a cluster of more than max_cluster_points
  person_part,       // in a cluster dropped as a part of a person
  cluster,           // in TabletopResult::clusters[cluster[i]]
};

struct TabletopTrace {
  std::vector<PointFate> fate;   // per point of the cloud
  std::vector<int> cluster;      // per point: index into TabletopResult::clusters, or -1
};

// Segments the table and its objects in a cloud (frame K) with the camera mounting T_R_K;
// clusters at the people whose head centres (in R) are given are dropped. With `trace`,
// each point's fate is recorded.
TabletopResult segment_tabletop(const std::vector<Eigen::Vector3f>& points_K,
                                const std::vector<std::array<std::uint8_t, 3>>& colors, const Eigen::Isometry3d& T_R_K,
                                const TabletopOptions& options, const std::vector<Eigen::Vector3d>& heads_R = {},
                                TabletopTrace* trace = nullptr);

// True when the cloud (frame K, camera at the origin) has at least `min_points` points within
// `corridor_m` of the line of sight to the sphere (centre_K, radius) and nearer than its front
// by more than `corridor_m`: something stands between the camera and the object.
bool hidden_from_camera(const std::vector<Eigen::Vector3f>& points_K, const Eigen::Vector3d& centre_K, double radius,
                        double corridor_m = 0.02, int min_points = 10);

// What objects.tabletop does per frame, without the graph: segment_tabletop, the
// classifier (labels "unknown" and ignore_labels dropped unless kept), the tracker (ids,
// voted labels) and object permanence (remembered tracks hidden from the camera, only on a
// frame with a table).
struct DetectorOptions {
  TabletopOptions segment;
  bool keep_unknown = false, track = true;
  std::vector<std::string> ignore_labels{"occluder"};
  TrackerOptions tracking;
};

struct DetectedFrame {
  TabletopResult result;
  Objects objects;                   // observed first (in cluster order), then the remembered ones
  std::vector<int> cluster;          // per object: index into result.clusters, -1 when remembered
  std::vector<std::string> cluster_label;   // per cluster: the classifier's label ("object" without one)
  std::size_t remembered = 0;
};

class TabletopDetector {
 public:
  // `classifier` null: every cluster is labelled "object".
  TabletopDetector(DetectorOptions options, std::shared_ptr<const ObjectClassifier> classifier);
  DetectedFrame detect(const PointCloud& cloud, const std::vector<Eigen::Vector3d>& heads_R,
                       TabletopTrace* trace = nullptr);
  void reset() { tracker_.reset(); }
  const DetectorOptions& options() const { return o_; }

 private:
  DetectorOptions o_;
  std::shared_ptr<const ObjectClassifier> classifier_;
  ObjectTracker tracker_;
};

// The committed default model (models/objects.json, or $PERSPECTA_MODELS/objects.json).
std::filesystem::path default_objects_model();

class TabletopNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;

  // What the detector is made with at open, and the classifier learn_to learns into (its k
  // and max_distance): what the parameters bound.
  const DetectorOptions& options() const { return opt_; }
  const ObjectClassifier& learning() const { return learning_; }

 private:
  // The parameters, bound in setup: the detector's (their defaults are DetectorOptions'), the
  // learning classifier's (ObjectClassifier's) and the node's own (their defaults are the
  // declarations).
  DetectorOptions opt_;
  std::string model_file_, learn_to_;
  double match_m_{};
  bool classify_{};
  std::unique_ptr<TabletopDetector> detector_;
  ObjectClassifier learning_;
  std::string last_problem_;   // logged once per change
};

}  // namespace perspecta::objects
