// Finding, checking and loading node plugins (shared libraries with a descriptor).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/host/node_instance.hpp"

namespace perspecta::core {

struct PluginInfo {
  std::string kind;
  std::string version;
  std::string role;
  std::string build_id;
  std::string compiler;
  std::string stdlib_abi;
  std::uint32_t sdk_abi = 0;
  std::filesystem::path library;
};

// A library that was found but refused, with the reason.
struct RefusedLibrary {
  std::filesystem::path library;
  std::string reason;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();

  // Default search path: the build's plugin folder (or the installed one, beside the
  // executable), then every folder of $PERSPECTA_PLUGIN_PATH (':'-separated).
  static std::vector<std::filesystem::path> default_search_path();

  // Scans a folder (non-recursive) or loads one library file. Later kinds of the same
  // name do not replace earlier ones (first on the path wins); the clash is recorded.
  void add_path(const std::filesystem::path& folder_or_library);

  // Loads one library and checks its descriptor; throws InvalidInput with the reason.
  const PluginInfo& load_library(const std::filesystem::path& library);

  bool has(const std::string& kind) const;
  const PluginInfo& info(const std::string& kind) const;
  std::vector<PluginInfo> plugins() const;   // sorted by kind
  const std::vector<RefusedLibrary>& refused() const { return refused_; }
  std::vector<std::string> kinds() const;

  // Creates the node (setup() already called). The instance keeps the library loaded.
  std::unique_ptr<NodeInstance> create(const std::string& kind, const std::string& name) const;

 private:
  struct Loaded;
  std::map<std::string, std::shared_ptr<Loaded>> by_kind_;
  std::map<std::string, std::shared_ptr<Loaded>> by_path_;
  std::vector<RefusedLibrary> refused_;
};

}  // namespace perspecta::core
