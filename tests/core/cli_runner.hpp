// Runs the built `perspecta` command in a subprocess and captures its output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace perspecta_test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("perspecta-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` as g.yaml in a fresh temporary folder named after `name`; returns its path.
inline std::filesystem::path write_config(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = temp_dir(name);
  std::ofstream(dir / "g.yaml", std::ios::binary) << text;
  return dir / "g.yaml";
}

// `args` is appended to the perspecta binary, with the test plugins on the path.
inline CommandResult run_perspecta(const std::string& args, bool with_test_plugins = true) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const auto out = dir / ("perspecta-cmd-" + tag + ".out"), err = dir / ("perspecta-cmd-" + tag + ".err");
  std::string cmd = std::string(PERSPECTA_BINARY_DIR) + "/bin/perspecta ";
  if (with_test_plugins) cmd += "--plugin-path " + std::string(TEST_PLUGIN_DIR) + " ";
  cmd += args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace perspecta_test
