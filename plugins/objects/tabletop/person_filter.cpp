#include "perspecta/objects/person_filter.hpp"

namespace perspecta::objects {

bool is_person_part(const std::vector<Eigen::Vector3f>& pts, const std::vector<Eigen::Vector3d>& heads_R,
                    double top_z_R, const PersonFilterOptions& o) {
  const double r2 = o.radius_m * o.radius_m;
  for (const auto& p : pts) {
    if (p.z() >= top_z_R - o.top_margin_m) return true;
    for (const auto& h : heads_R) {
      const double dx = p.x() - h.x(), dy = p.y() - h.y();
      if (dx * dx + dy * dy <= r2) return true;
    }
  }
  return false;
}

}  // namespace perspecta::objects
