// A discriminative random regression forest for head pose (Fanelli et al., DAGM 2011).
//
// Every tree maps an 80x80 depth patch to a leaf through rectangle-difference tests.
// A leaf holds the fraction of head patches that reached it and, for those, the mean
// offset from the patch centre's 3D point to the head centre and the mean angles.
// Leaves use the release's units and convention (millimetres in the optical frame,
// pitch/yaw/roll in degrees, see release_convention.hpp) so that the release's trees
// and the project's own trees run through the same estimator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace perspecta::head_pose {

// Mean depth (mm, valid pixels only) over rectangle 1 minus that over rectangle 2,
// rectangles given relative to the patch's top-left corner: [x, x + w) x [y, y + h).
struct SplitTest {
  std::int16_t x1 = 0, y1 = 0, w1 = 1, h1 = 1;
  std::int16_t x2 = 0, y2 = 0, w2 = 1, h2 = 1;
  float threshold = 0.f;   // mm; difference >= threshold goes to the right child
};

struct TreeNode {
  SplitTest test;
  std::int32_t left = -1;   // index of the left child (right = left + 1); -1 for a leaf
  std::int32_t leaf = -1;   // index into Tree::leaves when left < 0
  bool is_leaf() const { return left < 0; }
};

struct Leaf {
  float p_head = 0.f;                                 // fraction of head patches
  Eigen::Vector3f offset_mm = Eigen::Vector3f::Zero();  // patch point -> head centre, optical mm
  Eigen::Vector3f angles_deg = Eigen::Vector3f::Zero(); // pitch, yaw, roll (release convention)
  float trace = 0.f;                                  // trace of the offsets' covariance, mm^2
  // Standard deviation of the head patches' angles (pitch, yaw, roll, deg) around angles_deg;
  // stored since forest file version 2 (Forest::has_angle_spread), zero otherwise.
  Eigen::Vector3f angle_sd_deg = Eigen::Vector3f::Zero();
};

struct Tree {
  std::vector<TreeNode> nodes;   // nodes[0] is the root; children are stored next to each other
  std::vector<Leaf> leaves;
  int max_depth = 0;
};

// A linear correction of the estimated yaw and pitch, corrected = offset + gain * estimated,
// in degrees of the head's Eq. 10 yaw and pitch relative to a frame facing the camera
// (release_convention.hpp, facing_ypr_deg; roll is kept), fitted by the trainer on its own
// held-out renders (least squares of the true on the estimated angle; docs/head_pose.md).
struct AngleCalibration {
  bool present = false;
  double pitch_offset_deg = 0, pitch_gain = 1;
  double yaw_offset_deg = 0, yaw_gain = 1;
};

// How the forest's votes are turned into angles by default (forest_estimator.hpp, steps 6-7):
// the settings its calibration was fitted with. Zero = the release's procedure (mean of all
// votes), which is what version 1 files and the release's trees get.
struct AngleEstimation {
  double weight_floor_deg = 0, max_spread_deg = 0, mode_radius_deg = 0;
};

struct Forest {
  int patch_width = 80;
  int patch_height = 80;
  std::vector<Tree> trees;
  std::string source;        // file or folder it was read from
  std::string description;   // provenance (training configuration) for the project's format
  bool has_angle_spread = false;   // leaves hold angle_sd_deg (forest file version >= 2)
  AngleCalibration calibration;    // forest file version >= 2
  AngleEstimation estimation;      // forest file version >= 2

  bool empty() const { return trees.empty(); }
};

// Checks the structure of a tree (children and leaf indices in range, rectangles inside the
// patch, no cycles); throws InvalidInput naming `what` and the first problem found.
void validate_tree(const Tree& tree, int patch_width, int patch_height, const std::string& what);

}  // namespace perspecta::head_pose
