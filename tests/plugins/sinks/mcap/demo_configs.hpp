// The demo graph (configs/perspective_taking.yaml) as the sink.mcap tests run it: without its
// variants, paths made absolute (tests/support/config_copy.hpp), a sink.mcap node recording
// every channel, and `perspecta run` on a written config.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../../../support/config_copy.hpp"

namespace perspecta::testing {

// `frames` > 0 replaces the demo's number of frames.
inline YAML::Node demo_graph(int frames) {
  const std::filesystem::path configs = std::filesystem::path(PERSPECTA_SOURCE_DIR) / "configs";
  YAML::Node cfg = YAML::LoadFile((configs / "perspective_taking.yaml").string());
  cfg.remove("variants");
  absolutise_parent_paths(cfg["nodes"], configs);
  cfg["nodes"]["camera"]["params"]["scene"] = (configs / "scenes" / "two_people_table.yaml").string();
  if (frames > 0) cfg["nodes"]["camera"]["params"]["frames"] = frames;
  return cfg;
}

inline void add_mcap_sink(YAML::Node cfg, const std::filesystem::path& file, const std::string& encoding) {
  YAML::Node sink;
  sink["plugin"] = "sink.mcap";
  sink["inputs"]["frame"] = "camera.frame";
  sink["inputs"]["cloud"] = "camera.cloud";
  sink["inputs"]["heads"] = "heads.heads";
  sink["inputs"]["objects"] = "objects.objects";
  sink["inputs"]["visibility"] = "visibility.visibility";
  sink["inputs"]["views"] = "views.views";
  sink["inputs"]["perception"] = "perception.perception";
  sink["inputs"]["metrics"] = "evaluate.metrics";
  sink["inputs"]["metrics2"] = "objects.metrics";
  sink["params"]["path"] = file.string();
  sink["params"]["encoding"] = encoding;
  cfg["nodes"]["mcap"] = sink;
}

// Writes `cfg` to `config` and runs it into `out`; returns "" on success, else the log.
inline std::string run_graph(const YAML::Node& cfg, const std::filesystem::path& config, const std::filesystem::path& out) {
  std::ofstream(config) << YAML::Dump(cfg) << "\n";
  const std::filesystem::path log = out.string() + ".log";
  const std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta run " + config.string() + " --out " +
                          out.string() + " --quiet > " + log.string() + " 2>&1";
  if (std::system(cmd.c_str()) == 0) return "";
  std::ostringstream text;
  text << "failed: " << cmd << "\n" << std::ifstream(log).rdbuf();
  return text.str();
}

}  // namespace perspecta::testing
