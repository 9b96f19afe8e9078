// The bridge parameters every DDS test uses: one topic and type, Cyclone on lo, no
// multicast, discovery through 127.0.0.1.
#pragma once

#include <string>
#include <vector>

#include "perspecta/testing/harness.hpp"

namespace perspecta::dds::testing {

inline perspecta::testing::Harness& on_loopback(perspecta::testing::Harness& h, const std::string& topic,
                                                const std::string& type) {
  h.param("topic", topic.c_str()).param("type", type.c_str()).param("interface", "lo").param("multicast", false);
  h.param("peers", ParamValue(std::vector<std::string>{"127.0.0.1"}));
  return h;
}

}  // namespace perspecta::dds::testing
