// Copying a config out of configs/ for a test: parameter values written relative to the
// config's folder that leave it ("../models/heads.forest") would point elsewhere once the
// copy lives in a temporary folder, so they are made absolute.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace perspecta::testing {

inline void absolutise_parent_paths(YAML::Node node, const std::filesystem::path& config_dir) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->second.IsScalar()) {
        const std::string v = it->second.Scalar();
        if (v.rfind("../", 0) == 0) it->second = (config_dir / v).lexically_normal().string();
      } else {
        absolutise_parent_paths(it->second, config_dir);
      }
    }
  } else if (node.IsSequence()) {
    for (auto child : node) absolutise_parent_paths(child, config_dir);
  }
}

}  // namespace perspecta::testing
