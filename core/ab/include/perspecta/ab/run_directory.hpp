// The files of a run directory that A/B comparisons read (docs/ab_report.md):
//
//   metrics.jsonl  one line per metric value:
//                  {"tick": 12, "node": "eval", "metric": "yaw_error_deg", "value": 3.2}
//                  value null = undefined that frame; optional "final": true (emitted at
//                  finish, a whole-run value) and "unit": "deg".
//   timing.json    {"nodes": {"heads": {"samples_s": [0.012, ...]}, ...}}; instead of
//                  samples a node may give a summary:
//                  {"count": 60, "mean_s": .., "p50_s": .., "p95_s": .., "max_s": ..}
//   inputs.jsonl   one line per source port and tick:
//                  {"tick": 12, "port": "camera.frame", "hash": "9ae16a3b2f90404f"}
//   run.json       (optional) provenance; a "status" other than "ok" becomes a report note.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/ab/run_metrics.hpp"

namespace perspecta::ab {

inline constexpr const char* kMetricsFile = "metrics.jsonl";
inline constexpr const char* kTimingFile = "timing.json";
inline constexpr const char* kInputsFile = "inputs.jsonl";
inline constexpr const char* kRunFile = "run.json";

// Reads one run directory into `into` as variant `variant`. Missing files become
// notes; a missing folder, a folder with none of the files, or malformed content
// throws perspecta::InvalidInput naming file:line, the key and what was expected.
// Metric names are "node.metric".
void load_run_directory(const std::string& dir, const std::string& variant, RunMetrics& into);

// Several run directories, one variant each, in the given order (the first is the
// default baseline). Throws perspecta::InvalidInput on a repeated variant name.
RunMetrics load_run_directories(const std::vector<std::pair<std::string, std::string>>& variant_dirs);

// `perspecta compare RUN_A RUN_B`: variants named after the folders ("A-name" and
// "B-name" if both folders have the same name); RUN_A is the baseline.
RunMetrics load_compare(const std::string& run_a, const std::string& run_b);

// Parses 1 to 16 hex digits (optionally prefixed "0x"); throws perspecta::InvalidInput
// mentioning `where` otherwise.
std::uint64_t parse_hash_hex(const std::string& text, const std::string& where);

// Writes the three files in the format above (the runtime's executor writes the same).
class RunFilesWriter {
 public:
  // Creates the folder and truncates metrics.jsonl and inputs.jsonl.
  // Throws perspecta::InvalidInput if it cannot.
  explicit RunFilesWriter(const std::string& dir);
  void metric(std::int64_t tick, const std::string& node, const std::string& metric, double value,
              bool final_value = false, const std::string& unit = "");
  void input_hash(std::int64_t tick, const std::string& port, std::uint64_t hash);
  // Writes timing.json with the samples of every node.
  void timing(const std::map<std::string, std::vector<double>>& samples_s);
  // Same, writing a summary for the nodes that have one but no samples.
  void timing(const std::map<std::string, NodeLatency>& latency);
  // Flushes; throws perspecta::InvalidInput on a write error.
  void flush();

 private:
  std::string dir_;
  std::ofstream metrics_;
  std::ofstream inputs_;
};

// Writes one variant of `runs` as a run directory (metric names split at the first
// '.' into node and metric). Used by tests and tools; round-trips through load_run_directory.
void write_run_directory(const RunMetrics& runs, const std::string& variant, const std::string& dir);

// `perspecta ab` over a sweep of a source's parameter (each value its own recording and ab
// run) writes <out>/sweep.json:
//   {"format": "perspecta.ab_sweep", "version": 1, "node": "camera", "param": "scene",
//    "runs": [{"name": "scene=a.yaml", "value": "a.yaml", "folder": "sweep/scene=a.yaml"}, ...]}
// each folder (relative to <out>) an ab run of its own: recording/, variants/<v>/, report/.
inline constexpr const char* kSweepFile = "sweep.json";

struct SweepRun {
  std::string name;     // "param=value", as `perspecta ab` names it
  std::string value;    // the value's text
  std::string folder;   // relative to the ab output folder
};

struct SweepIndex {
  std::string node, param;
  std::vector<SweepRun> runs;   // in the sweep's order
};

// Throws perspecta::InvalidInput if the file cannot be written.
void write_sweep_index(const std::string& ab_dir, const SweepIndex& index);
// Whether <ab_dir>/sweep.json exists.
bool has_sweep_index(const std::string& ab_dir);
// Reads <ab_dir>/sweep.json; throws perspecta::InvalidInput naming the file, the key and what
// was expected (also when a run's folder is missing).
SweepIndex read_sweep_index(const std::string& ab_dir);

}  // namespace perspecta::ab
