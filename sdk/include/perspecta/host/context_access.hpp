// Host-only: what the runtime and the test harness change in a node's Context (its input and
// output slots, its name, seed, run folder and host services, the tick number). Plugins never
// need this header; the plugin-facing Context (perspecta/context.hpp) only reads inputs and
// emits outputs. tests/sdk/test_host_boundary.cpp checks that no plugin-facing header reaches
// anything declared here.
#pragma once

// Marks host-only headers (tests/sdk/test_host_boundary.cpp: no plugin-facing header includes one).
#ifndef PERSPECTA_HOST_ONLY_HEADER
#define PERSPECTA_HOST_ONLY_HEADER 1
#endif

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/context.hpp"

namespace perspecta::host {

class ContextAccess {
 public:
  using Slot = Context::Slot;

  static std::vector<Slot>& inputs(Context& c) { return c.inputs_; }
  static std::vector<Slot>& outputs(Context& c) { return c.outputs_; }
  static const std::vector<Slot>& outputs(const Context& c) { return c.outputs_; }

  static void configure(Context& c, std::string node_name, std::uint64_t seed, std::filesystem::path run_dir,
                        NodeHost* host) {
    c.node_name_ = std::move(node_name);
    c.seed_ = seed;
    c.run_dir_ = std::move(run_dir);
    c.host_ = host;
  }
  static void begin_tick(Context& c, std::int64_t tick, bool finishing) {
    c.tick_ = tick;
    c.finishing_ = finishing;
  }
  static void clear_outputs(Context& c) {
    for (auto& s : c.outputs_) s.message.reset();
  }
  static void clear_inputs(Context& c) {
    for (auto& s : c.inputs_) s.message.reset();
  }
};

}  // namespace perspecta::host
