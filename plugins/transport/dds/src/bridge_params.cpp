#include "perspecta/dds/bridge_params.hpp"

#include "perspecta/dds/ros_names.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::dds {

void BridgeParams::declare(Spec& s) {
  s.param(topic, "topic", "ROS 2 topic name (on the wire rt/<name>); a frame uses <topic>/color/image_raw, "
                          "<topic>/depth/image_raw, <topic>/camera_info, <topic>/tf, <topic>/frame_info", "")
      .required();
  s.param(type, "type", "perspecta message type carried, e.g. perspecta.RgbdFrame or perspecta.PerceptionMatrix "
                        "(see docs/distributed.md for the ROS 2 type of each)", "")
      .required();
  s.param(domain, "domain", "DDS domain id (ROS_DOMAIN_ID of ROS 2 peers)", 0).range(0, 232);
  s.param(qos_profile, "qos", "QoS profile: default (reliable, keep last 10), sensor_data (best effort, keep last 5), "
                              "lossless (reliable, keep all)", "default")
      .choices({"default", "sensor_data", "lossless"});
  s.param(reliability, "reliability", "override the profile's reliability: reliable or best_effort", "")
      .choices({"", "reliable", "best_effort"});
  s.param(depth, "depth", "override the profile's keep-last depth (0 = keep all, -1 = the profile's)", -1).range(-1, 100000);
  s.param(liveliness_s, "liveliness_s", "automatic liveliness lease: a vanished writer is noticed after this", 1.0)
      .range(0.05, 3600);
  s.param(interface, "interface", "network interface Cyclone binds to, e.g. lo (empty = Cyclone's choice)", "");
  s.param(multicast, "multicast", "multicast discovery and data; off on networks without multicast (then give peers)", true);
  s.param(peers, "peers", "unicast discovery addresses, e.g. [127.0.0.1, 10.0.0.7]", std::vector<std::string>{});
  s.param(socket_buffer_kb, "socket_buffer_kb", "UDP receive buffer requested (KiB); 640x480 RGB-D at 30 Hz needs "
                                                "several 1.5 MB frames of room", 8192)
      .range(64, 1 << 20);
  s.param(heap_keep_mb, "heap_keep_mb", "process-wide (glibc malloc, set with the first bridge): freed memory up to "
                                        "this many MiB stays in the process and blocks below 32 MiB come from the heap, "
                                        "so that megabyte messages do not fault in fresh pages every time (never lowers "
                                        "what the process set already, e.g. perspecta run's 512 MiB; 0 = ask for "
                                        "nothing)", 256)
      .range(0, 1 << 20);
  s.param(config_file, "cyclone_config", "a Cyclone DDS XML file to use instead of the generated configuration", "");
  s.param(ticks, "ticks", "tick markers for the parts of a split graph (inserted by perspecta run --process)", false);
}

const Codec& BridgeParams::codec(const std::string& node_kind) const {
  ros_topic_to_dds(topic, node_kind);
  const Codec* c = find_codec(type);
  if (!c) {
    std::string known;
    for (const auto& t : codec_types()) known += (known.empty() ? "" : ", ") + t;
    throw InvalidInput(node_kind + " topic '" + topic + "': type '" + type + "' has no DDS mapping; supported: " + known);
  }
  return *c;
}

QosSettings BridgeParams::qos() const {
  return QosSettings::from_params(qos_profile, reliability, depth, liveliness_s, "topic '" + topic + "'");
}

NetworkSettings BridgeParams::network() const {
  NetworkSettings n;
  n.domain_id = domain;
  n.interface = interface;
  n.multicast = multicast;
  n.peers = peers;
  n.socket_buffer_kb = socket_buffer_kb;
  n.heap_keep_mb = heap_keep_mb;
  n.config_file = config_file;
  n.lease_s = std::max(liveliness_s, 1.0);
  return n;
}

}  // namespace perspecta::dds
