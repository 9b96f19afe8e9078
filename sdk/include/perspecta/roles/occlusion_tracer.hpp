// Role: occlusion tracer (level-1 perspective taking, paper §IV). For every head j and
// object i, traces the line of sight from the nose tip to the object: S_i^Hj.
#pragma once

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/roles/head_object_table.hpp"
#include "perspecta/node.hpp"

namespace perspecta {

// One query: from a head's nose tip to an object, in the cloud's frame K.
struct SightQuery {
  Eigen::Vector3d from_K;
  Eigen::Vector3d to_K;
  double target_radius = 0.0;   // the object's own extent: reaching it counts as visible
  Eigen::Isometry3d T_K_H = Eigen::Isometry3d::Identity();   // the head (field-of-view tracers)
};

class OcclusionTracer : public Node {
 public:
  static constexpr const char* kRole = "occlusion";

  void setup(Spec& s) final {
    s.input<PointCloud>("cloud", "scene points (camera body frame K) that may block lines of sight");
    s.input<HeadPoses>("heads", "the people whose lines of sight are traced");
    s.input<Objects>("objects", "the objects to trace to (robot frame R)");
    s.output<VisibilityMatrix>("visibility", "S: visible / occluded per head and object");
    configure(s);
  }

  void process(Context& c) final {
    auto cloud = c.get<PointCloud>("cloud");
    auto heads = c.get<HeadPoses>("heads");
    auto objects = c.get<Objects>("objects");
    c.emit("visibility", trace_all(*cloud, *heads, *objects));
  }

  // Builds the occupancy from the cloud, then traces every head-object pair.
  VisibilityMatrix trace_all(const PointCloud& cloud, const HeadPoses& heads, const Objects& objects) {
    prepare(cloud);
    VisibilityMatrix m;
    set_head_object_header(m, heads, objects);
    const Eigen::Isometry3d T_K_R = heads.T_R_K.inverse();
    m.traces.resize(std::size_t(m.heads) * m.objects);
    for (int j = 0; j < m.heads; ++j) {
      for (int i = 0; i < m.objects; ++i) {
        const auto& o = objects.objects[i];
        SightQuery q{heads.heads[j].nose_K(), T_K_R * o.position_R, o.radius, heads.heads[j].T_K_H};
        m.at(j, i) = trace(q);
      }
    }
    return m;
  }

  // Builds the occupancy structure from a cloud (frame K).
  virtual void prepare(const PointCloud& cloud) = 0;
  // Traces one line of sight against the prepared occupancy.
  virtual LineOfSight trace(const SightQuery& q) const = 0;

 protected:
  virtual void configure(Spec&) {}
};

}  // namespace perspecta
