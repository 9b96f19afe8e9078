// The markerless demo graph (configs/perspective_taking.yaml) on a scene of the seeded scene
// generator, every variant of the config on the same rendered frames (`perspecta ab`: the
// sensor's output is recorded once and replayed into each variant).
//
// The config is copied (tests/support/config_copy.hpp) with three changes that leave P and
// eval.perception's figures as they are: the scene, the json sink also writes the estimated
// heads and the scene's truth (for the per-head analysis), and the nodes that only draw
// pictures are left out (`images`; `views`, which feeds nothing but `images`; `map`, the map
// Omega, which feeds nothing but `views`).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../../../core/cli_runner.hpp"
#include "../../../support/config_copy.hpp"
#include "final_metrics.hpp"
#include "perspecta/synthetic/scene_generator.hpp"

namespace perspecta_test {

inline const std::filesystem::path& demo_config() {
  static const std::filesystem::path p = std::filesystem::path(PERSPECTA_SOURCE_DIR) / "configs" / "perspective_taking.yaml";
  return p;
}

// One frame's messages of a variant: records.jsonl of the json sink, by port.
struct FrameRecords {
  nlohmann::json perception, heads, truth;
};

struct VariantRun {
  std::map<std::string, double> final;   // eval.perception's whole-run counts
  std::vector<FrameRecords> frames;
};

// A variant added to the copy: the config's variant `base` with one more parameter set.
struct ParamVariant {
  std::string name, base, node, param, value;
};

// Writes the generator's scene `seed` (`frames` frames) and the config copy into `dir`.
inline std::filesystem::path write_generated_run_config(std::uint64_t seed, int frames, const std::filesystem::path& dir,
                                                        const std::vector<ParamVariant>& extra = {}) {
  perspecta::synthetic::SceneGeneratorOptions o;
  o.frames = frames;
  const std::filesystem::path scene = dir / ("scene_" + std::to_string(seed) + ".yaml");
  std::ofstream(scene) << perspecta::synthetic::generate_table_scene(seed, o);
  YAML::Node cfg = YAML::LoadFile(demo_config().string());
  perspecta::testing::absolutise_parent_paths(cfg, demo_config().parent_path());
  cfg["nodes"]["camera"]["params"]["scene"] = scene.string();
  for (const char* node : {"images", "views", "map"}) {
    cfg["nodes"].remove(node);
    for (auto v : cfg["variants"])
      if (v.second.IsMap()) v.second.remove(node);
  }
  cfg["nodes"]["json"]["inputs"]["heads"] = "heads.heads";
  cfg["nodes"]["json"]["inputs"]["truth"] = "camera.truth";
  for (const ParamVariant& v : extra) {
    YAML::Node patch = YAML::Clone(cfg["variants"][v.base]);
    if (!patch.IsMap()) patch = YAML::Node(YAML::NodeType::Map);
    patch[v.node]["params"][v.param] = v.value;
    cfg["variants"][v.name] = patch;
  }
  const std::filesystem::path file = dir / ("config_" + std::to_string(seed) + ".yaml");
  std::ofstream(file) << YAML::Dump(cfg) << "\n";
  return file;
}

inline VariantRun read_variant(const std::filesystem::path& run) {
  VariantRun v;
  v.final = final_metrics(run);
  std::map<std::int64_t, FrameRecords> by_tick;
  std::istringstream in(slurp(run / "json" / "records.jsonl"));
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    const std::string port = j["port"];
    FrameRecords& f = by_tick[j["tick"].get<std::int64_t>()];
    if (port == "perception") f.perception = j["message"];
    if (port == "heads") f.heads = j["message"];
    if (port == "truth") f.truth = j["message"];
  }
  for (auto& [tick, f] : by_tick)
    if (!f.perception.is_null() && !f.truth.is_null()) v.frames.push_back(std::move(f));
  return v;
}

// `perspecta ab <copy> --frames <frames> --variants <variants>` on generator scene `seed`;
// every variant's figures and records, by name. `ok` false (and `log` the output) on failure.
struct GeneratedRun {
  bool ok = false;
  std::string log;
  std::map<std::string, VariantRun> variants;
};

inline GeneratedRun run_generated_scene(std::uint64_t seed, int frames, const std::vector<std::string>& variants,
                                        const std::filesystem::path& dir, const std::vector<ParamVariant>& extra = {}) {
  const auto config = write_generated_run_config(seed, frames, dir, extra);
  const auto out = dir / ("ab_" + std::to_string(seed));
  std::string names;
  for (const auto& v : variants) names += (names.empty() ? "" : ",") + v;
  const auto r = run_perspecta("ab " + config.string() + " --frames " + std::to_string(frames) + " --variants " + names +
                                   " --out " + out.string(),
                               false);
  GeneratedRun g;
  g.ok = r.exit_code == 0;
  g.log = r.err + r.out;
  if (g.ok)
    for (const auto& v : variants) g.variants[v] = read_variant(out / "variants" / v);
  std::filesystem::remove_all(out);
  std::filesystem::remove(config);
  return g;
}

}  // namespace perspecta_test
