// QoS of a bridge's topics, as ROS 2 names its profiles.
#pragma once

#include <cstdint>
#include <string>

#include <dds/dds.h>

namespace perspecta::dds {

struct QosSettings {
  bool reliable = true;
  int depth = 10;              // keep-last depth; 0 = keep all
  double liveliness_s = 1.0;   // automatic liveliness lease: a dead writer is noticed after this

  // "default" (ROS 2 default: reliable, keep last 10), "sensor_data" (ROS 2 sensor data:
  // best effort, keep last 5), "lossless" (reliable, keep all: what split graphs use).
  // `reliability` ("", "reliable", "best_effort") and `depth` >= 0 override the profile.
  static QosSettings from_params(const std::string& profile, const std::string& reliability, int depth,
                                 double liveliness_s, const std::string& what);
  std::string describe() const;   // e.g. "reliable, keep last 10"
};

// A dds_qos_t owned for its scope. Only writers offer a liveliness lease: a reader asking
// for one would refuse ROS 2 writers, which offer an infinite lease by default.
class Qos {
 public:
  enum class End { writer, reader };
  Qos(const QosSettings& s, End end);
  ~Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  const dds_qos_t* get() const { return q_; }

 private:
  dds_qos_t* q_;
};

}  // namespace perspecta::dds
