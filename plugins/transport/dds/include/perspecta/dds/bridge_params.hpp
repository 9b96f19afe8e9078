// Parameters both bridge nodes share: topic, type, domain, QoS and network.
#pragma once

#include <string>
#include <vector>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"
#include "perspecta/dds/qos.hpp"
#include "perspecta/spec.hpp"

namespace perspecta::dds {

struct BridgeParams {
  std::string topic, type;
  int domain = 0;
  std::string qos_profile = "default", reliability;
  int depth = -1;
  double liveliness_s = 1.0;
  std::string interface, config_file;
  bool multicast = true;
  std::vector<std::string> peers;
  int socket_buffer_kb = 8192;
  int heap_keep_mb = 256;
  bool ticks = false;

  void declare(Spec& s);
  // Checks what the spec cannot (the type has a mapping, the topic is a ROS 2 name);
  // InvalidInput names the node's topic.
  const Codec& codec(const std::string& node_kind) const;
  QosSettings qos() const;
  NetworkSettings network() const;
};

}  // namespace perspecta::dds
