#include "perspecta/dds/qos.hpp"

#include "perspecta/errors.hpp"

namespace perspecta::dds {

QosSettings QosSettings::from_params(const std::string& profile, const std::string& reliability, int depth,
                                     double liveliness_s, const std::string& what) {
  QosSettings s;
  if (profile == "default") {
    s.reliable = true;
    s.depth = 10;
  } else if (profile == "sensor_data") {
    s.reliable = false;
    s.depth = 5;
  } else if (profile == "lossless") {
    s.reliable = true;
    s.depth = 0;
  } else {
    throw InvalidInput(what + ": unknown QoS profile '" + profile + "' (expected default, sensor_data or lossless)");
  }
  if (reliability == "reliable")
    s.reliable = true;
  else if (reliability == "best_effort")
    s.reliable = false;
  else if (!reliability.empty())
    throw InvalidInput(what + ": unknown reliability '" + reliability + "' (expected reliable or best_effort)");
  if (depth >= 0) s.depth = depth;
  s.liveliness_s = liveliness_s;
  return s;
}

std::string QosSettings::describe() const {
  return std::string(reliable ? "reliable" : "best effort") + ", " +
         (depth == 0 ? std::string("keep all") : "keep last " + std::to_string(depth));
}

Qos::Qos(const QosSettings& s, End end) : q_(dds_create_qos()) {
  dds_qset_reliability(q_, s.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(10));
  if (s.depth == 0)
    dds_qset_history(q_, DDS_HISTORY_KEEP_ALL, 0);
  else
    dds_qset_history(q_, DDS_HISTORY_KEEP_LAST, s.depth);
  dds_qset_durability(q_, DDS_DURABILITY_VOLATILE);
  // Plain CDR (XCDR1), what ROS 2 writes and reads.
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(q_, 1, xcdr1);
  if (end == End::writer) dds_qset_liveliness(q_, DDS_LIVELINESS_AUTOMATIC, dds_duration_t(s.liveliness_s * 1e9));
}

Qos::~Qos() { dds_delete_qos(q_); }

}  // namespace perspecta::dds
