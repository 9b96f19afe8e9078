// Level-1 and level-2 perspective-taking results (paper §III-A, IV, V).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "perspecta/message.hpp"

namespace perspecta {

enum class Side : std::uint8_t { left = 0, central = 1, right = 2 };
std::string_view to_string(Side s);

// A line of sight traced from a head to an object.
struct LineOfSight {
  bool visible = false;
  Eigen::Vector3d from_K = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_K = Eigen::Vector3d::Zero();
  Eigen::Vector3d end_K = Eigen::Vector3d::Zero();   // where the trace stopped
  // Part of the line runs through space the sensor never observed (occlusion.surface_march);
  // `visible` assumes that space free. S stays binary for the paper's P; this flag beside it.
  bool unknown = false;
};

// S: visibility of object i from head j. Stored head-major: at(j, i).
struct VisibilityMatrix final : Message {
  PERSPECTA_MESSAGE("perspecta.VisibilityMatrix")

  std::int64_t index = 0;
  int heads = 0, objects = 0;
  std::vector<int> head_ids, object_ids;
  std::vector<std::string> object_labels;
  std::vector<LineOfSight> traces;  // heads * objects

  const LineOfSight& at(int j, int i) const { return traces[std::size_t(j) * objects + i]; }
  LineOfSight& at(int j, int i) { return traces[std::size_t(j) * objects + i]; }
  bool visible(int j, int i) const { return at(j, i).visible; }
};

// L: side of object i as seen by head j. Stored head-major: at(j, i).
struct SideMatrix final : Message {
  PERSPECTA_MESSAGE("perspecta.SideMatrix")

  std::int64_t index = 0;
  int heads = 0, objects = 0;
  std::vector<int> head_ids, object_ids;
  std::vector<std::string> object_labels;
  std::vector<Side> sides;           // heads * objects
  std::vector<double> azimuth_rad;   // heads * objects, atan2(o_y, o_x) in H_j

  Side at(int j, int i) const { return sides[std::size_t(j) * objects + i]; }
};

// The perception matrix P: p_ij = (o_i^Hj, S_i^Hj, L_i^Hj) (paper §III-A).
struct PerceptionEntry {
  Eigen::Vector3d o_H = Eigen::Vector3d::Zero();
  bool visible = false;
  Side side = Side::central;
};

struct PerceptionMatrix final : Message {
  PERSPECTA_MESSAGE("perspecta.PerceptionMatrix")

  std::int64_t index = 0;
  int heads = 0, objects = 0;
  std::vector<int> head_ids, object_ids;
  std::vector<std::string> object_labels;
  std::vector<PerceptionEntry> entries;  // heads * objects

  const PerceptionEntry& at(int j, int i) const { return entries[std::size_t(j) * objects + i]; }
};

}  // namespace perspecta
