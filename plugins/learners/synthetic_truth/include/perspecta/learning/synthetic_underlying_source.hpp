// demos.synthetic_underlying: the known underlying trajectory of sensor.synthetic_demo as one
// Trajectory (camera body frame K; columns x y z roll pitch yaw, as TrajectoryLearner builds
// demonstrations from ObjectPose), the ground truth a learned trajectory is compared with.
#pragma once

#include "perspecta/messages/trajectory.hpp"
#include "perspecta/roles/source.hpp"
#include "perspecta/sensors/demo_trajectory.hpp"

namespace perspecta {

class SyntheticUnderlyingTrajectory : public Source {
 public:

  void setup(Spec& s) override {
    s.describe(
        "The variation-free underlying task of sensor.synthetic_demo (perspecta::sensors::underlying_trajectory) "
        "as one trajectory in the camera body frame K, columns x y z roll pitch yaw; emitted on the first tick.");
    s.output<Trajectory>("trajectory", "the true underlying trajectory");
  }

  // The stream's one item.
  bool produce(Context& c, std::int64_t index) override {
    if (index > 0) return false;
    const std::vector<sensors::DemoSample> samples = sensors::underlying_trajectory();
    Trajectory t;
    t.name = "true underlying trajectory";
    t.dims = {"x", "y", "z", "roll", "pitch", "yaw"};
    t.samples.resize(Eigen::Index(samples.size()), 6);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d p = samples[i].T_K_O.translation();
      const Eigen::Vector3d rpy = sensors::rpy_of(samples[i].T_K_O.linear());
      t.t.push_back(samples[i].t);
      t.samples.row(Eigen::Index(i)) << p.x(), p.y(), p.z(), rpy.x(), rpy.y(), rpy.z();
    }
    c.emit("trajectory", std::move(t));
    return true;
  }
};

}  // namespace perspecta
