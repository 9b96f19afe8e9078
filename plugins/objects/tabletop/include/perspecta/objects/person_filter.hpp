// Which tabletop clusters are parts of people, not objects. The people's heads (from the
// head-pose estimator) are known; their bodies hang below them and their heads, necks and
// shoulders can fall inside the table's outline (a person leaning over the table, or the
// outline reaching a torso at the table's edge). A cluster is a person part when
//  - one of its points lies within `radius_m` (horizontally, in R) of a head centre: the
//    head, neck, shoulders and chest below it, or
//  - it reaches the top of the searched height band (`top_m` above the table): something
//    rising out of the table region, taller than any object expected on it (a body, an arm
//    held up).
// Objects closer than `radius_m` to a person's head centre are lost with them (stated in
// docs/perspective_taking.md). A "head" whose centre is over the table's outline and less
// than `min_head_height_m` above it is an object on the table that the head-pose estimator
// took for a head (a person's head centre is well above the table top): it excludes nothing.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace perspecta::objects {

struct PersonFilterOptions {
  double radius_m = 0.3;     // horizontal reach of a person around the head centre
  double top_margin_m = 0.02;
  double min_head_height_m = 0.15;   // head centres over the table lower than this above it are not people
};

// True when the points (in R) of a cluster belong to a person; `top_z_R` is the top of the
// height band searched for objects.
bool is_person_part(const std::vector<Eigen::Vector3f>& cluster_points_R, const std::vector<Eigen::Vector3d>& heads_R,
                    double top_z_R, const PersonFilterOptions& options);

}  // namespace perspecta::objects
