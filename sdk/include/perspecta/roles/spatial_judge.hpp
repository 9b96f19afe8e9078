// Role: spatial judge (level-2 spatial perspective taking, paper §V-B). For every head
// j and object i, o_i^Hj (Eq. 14) and a side L_i^Hj.
#pragma once

#include <cmath>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/roles/head_object_table.hpp"
#include "perspecta/node.hpp"

namespace perspecta {

class SpatialJudge : public Node {
 public:
  static constexpr const char* kRole = "spatial";

  void setup(Spec& s) final {
    s.input<HeadPoses>("heads", "the people whose perspective is taken");
    s.input<Objects>("objects", "objects (robot frame R)");
    s.output<SideMatrix>("sides", "L: left / central / right of each object for each person");
    configure(s);
  }

  void process(Context& c) final {
    auto heads = c.get<HeadPoses>("heads");
    auto objects = c.get<Objects>("objects");
    c.emit("sides", judge_all(*heads, *objects));
  }

  SideMatrix judge_all(const HeadPoses& heads, const Objects& objects) const {
    SideMatrix m;
    set_head_object_header(m, heads, objects);
    for (int j = 0; j < m.heads; ++j) {
      // Eq. 14: o^H = T_H_R o^R, with T_H_R = (T_R_K T_K_H)^-1.
      const Eigen::Isometry3d T_H_R = heads.T_R_H(std::size_t(j)).inverse();
      for (int i = 0; i < m.objects; ++i) {
        const Eigen::Vector3d o_H = T_H_R * objects.objects[i].position_R;
        m.sides.push_back(judge(o_H));
        m.azimuth_rad.push_back(std::atan2(o_H.y(), o_H.x()));
      }
    }
    return m;
  }

  // Side of a point given in the person's head frame H (x gaze, y left, z up).
  virtual Side judge(const Eigen::Vector3d& o_H) const = 0;

 protected:
  virtual void configure(Spec&) {}
};

}  // namespace perspecta
