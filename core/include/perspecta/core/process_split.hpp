// Splitting a graph into processes (DESIGN.md §4 "Across processes and machines"): each
// node's `process:` names its part; every edge between parts becomes a dds.publish ->
// dds.subscribe pair, so each part is an ordinary graph run by the ordinary executor.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/core/graph.hpp"

namespace perspecta::core {

// The part of nodes without `process:`.
inline constexpr const char* kDefaultProcess = "main";

// How the inserted bridges reach each other.
struct BridgeOptions {
  int domain = 0;
  std::string interface;             // "" = Cyclone's choice
  bool multicast = true;
  std::vector<std::string> peers;
  double wait_s = 30;                // for the other parts to appear
};

// One edge between two parts, as the bridges carry it.
struct PeerLink {
  std::string edge;                  // upstream node.port
  std::string topic, type;           // ROS 2 topic, perspecta type
  std::string process;               // the other part
  bool publishes = false;            // this part writes the topic
};

struct ProcessPlan {
  std::string process;
  std::vector<std::string> processes;   // every part, in file order
  std::vector<PeerLink> links;
};

// The parts named by the config's nodes, in order of first appearance.
std::vector<std::string> process_names(const GraphConfig& cfg);

// The nodes of part `process` of a validated graph (`whole`, built from `cfg`), with the
// bridges added. Throws ConfigErrors for an unknown part or an edge whose type is open ("*").
GraphConfig split_for_process(const GraphConfig& cfg, const Graph& whole, const std::string& process,
                              const BridgeOptions& options, ProcessPlan* plan);

// Adds "process", "processes" and "peers" (the plan's links) to a run's run.json.
void record_peers(const std::filesystem::path& run_json, const ProcessPlan& plan, const BridgeOptions& options);

}  // namespace perspecta::core
