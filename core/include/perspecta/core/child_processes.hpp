// Child processes of `perspecta launch` and `perspecta ab --jobs`: started with execv,
// waited for, and stopped together (SIGTERM, then SIGKILL) when one fails or on Ctrl-C.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace perspecta::core {

class ChildProcesses {
 public:
  ChildProcesses();    // SIGINT / SIGTERM to this process are forwarded to the children
  ~ChildProcesses();   // stops what still runs

  struct Exit {
    std::size_t id;    // the order of start()
    int code;          // exit code, 128 + n for signal n
  };
  std::size_t start(const std::vector<std::string>& argv);
  std::size_t running() const;
  // Blocks until one child exits.
  Exit wait_any();
  // SIGTERM to every running child; SIGKILL to those still running after `grace_s`.
  void stop_all(double grace_s);
  const std::vector<std::string>& argv(std::size_t id) const { return argv_[id]; }

  // This program, for running its own subcommands (/proc/self/exe).
  static std::string self_executable();

 private:
  std::vector<pid_t> pids_;   // 0 once exited
  std::vector<std::vector<std::string>> argv_;
};

}  // namespace perspecta::core
