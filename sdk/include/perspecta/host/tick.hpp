// Host-only: the one tick driver. The executor (core), the test harness (perspecta/testing/
// harness.hpp) and nested nodes (NodeInstance::process, NodeHost::create_node) all run a
// node's tick through run_tick, so a node behaves the same in a test and in a graph by
// construction (tests/core/test_tick_driver.cpp runs one plugin both ways and compares).
//
// A host sets the tick's inputs on the instance (NodeInstance::set_input / set_input_slot),
// then calls run_tick, which
//   1. begins the tick on the context (tick number, finishing) and clears the outputs;
//   2. decides whether the node runs: a source (a node without connected inputs) unless its
//      stream has ended; any other node when at least one input has a message and every
//      required input has one (otherwise `missing` names the first absent required input);
//      on the finish tick, process() runs first when such inputs are pending, then finish();
//   3. times the process() call (wall, the calling thread's CPU, the process's CPU);
//   4. when a source ends its stream (Context::end_of_stream), drops what it emitted;
//   5. clears the inputs, collects the Metrics outputs and catches every exception into the
//      result (the executor records it, the harness and nested nodes rethrow it).
#pragma once

// Marks host-only headers (tests/sdk/test_host_boundary.cpp: no plugin-facing header includes one).
#ifndef PERSPECTA_HOST_ONLY_HEADER
#define PERSPECTA_HOST_ONLY_HEADER 1
#endif

#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/host/node_instance.hpp"
#include "perspecta/messages/metrics.hpp"

namespace perspecta::host {

struct TickOptions {
  std::int64_t tick = 0;
  bool finishing = false;   // the finish tick at the end of the stream
  bool source = false;      // the node has no connected inputs: it runs on its own
};

struct TickResult {
  enum class Failure { none, invalid_input, runtime };

  bool ran = false;        // process() was called (and timed)
  bool finished = false;   // finish() was called
  bool ended = false;      // the node's stream has ended (this tick or before)
  std::string missing;     // not run although inputs came: the first required input without a message
  Failure failure = Failure::none;
  std::string error;                 // the exception's message
  std::exception_ptr exception;      // the exception itself (hosts that rethrow)
  double wall_s = 0, thread_cpu_s = 0, process_cpu_s = 0;   // the process() call, when ran
  // The Metrics the node emitted this tick: (output port, message), in port order.
  std::vector<std::pair<std::string, std::shared_ptr<const Metrics>>> metrics;

  bool ok() const { return failure == Failure::none; }
};

TickResult run_tick(NodeInstance& node, const TickOptions& options);

// The Metrics among `node`'s current outputs, in port order (run_tick's TickResult::metrics).
std::vector<std::pair<std::string, std::shared_ptr<const Metrics>>> emitted_metrics(const NodeInstance& node);

}  // namespace perspecta::host
