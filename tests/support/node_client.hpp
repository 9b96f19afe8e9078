#pragma once
// GTest helper for the npm-based test clients in tests/js (installed by scripts/setup): skip
// naming what is missing, run a client script.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace perspecta::testing {

inline std::filesystem::path js_client_dir() { return std::filesystem::path(PERSPECTA_SOURCE_DIR) / "tests" / "js"; }

// Empty when node and the npm package are there, else what is missing.
inline std::string missing_node_package(const std::string& package) {
  if (std::system("node --version > /dev/null 2>&1") != 0) return "node is not installed";
  if (!std::filesystem::exists(js_client_dir() / "node_modules" / package / "package.json")) {
    return "npm package " + package + " is missing in " + (js_client_dir() / "node_modules").string() +
           " (run scripts/setup)";
  }
  return "";
}

// Runs `node tests/js/<script> <args>` and returns its exit status.
inline int run_node(const std::string& script, const std::string& args) {
  const std::string cmd = "node " + (js_client_dir() / script).string() + " " + args;
  return std::system(cmd.c_str());
}

}  // namespace perspecta::testing

#define PERSPECTA_REQUIRE_NODE_PACKAGE(package)                                            \
  if (const std::string missing = ::perspecta::testing::missing_node_package(package);      \
      !missing.empty())                                                                    \
  GTEST_SKIP() << missing
