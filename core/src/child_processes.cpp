#include "perspecta/core/child_processes.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace perspecta::core {

namespace {

// The children of the live ChildProcesses, for the signal handler (one set per process).
constexpr std::size_t kMaxChildren = 1024;
std::atomic<pid_t> g_children[kMaxChildren];
struct sigaction g_old_int, g_old_term;

void forward(int sig) {
  for (auto& c : g_children)
    if (pid_t p = c.load()) ::kill(p, SIGTERM);
  (void)sig;
}

void remember(pid_t p) {
  for (auto& c : g_children) {
    pid_t zero = 0;
    if (c.compare_exchange_strong(zero, p)) return;
  }
}
void forget(pid_t p) {
  for (auto& c : g_children) {
    pid_t expected = p;
    c.compare_exchange_strong(expected, 0);
  }
}

}  // namespace

ChildProcesses::ChildProcesses() {
  struct sigaction sa {};
  sa.sa_handler = forward;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

ChildProcesses::~ChildProcesses() {
  stop_all(2.0);
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

std::string ChildProcesses::self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

std::size_t ChildProcesses::start(const std::vector<std::string>& argv) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  remember(pid);
  pids_.push_back(pid);
  argv_.push_back(argv);
  return pids_.size() - 1;
}

std::size_t ChildProcesses::running() const {
  return std::size_t(std::count_if(pids_.begin(), pids_.end(), [](pid_t p) { return p != 0; }));
}

ChildProcesses::Exit ChildProcesses::wait_any() {
  for (;;) {
    int status = 0;
    const pid_t p = ::waitpid(-1, &status, 0);
    if (p < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("no child process to wait for");
    }
    auto it = std::find(pids_.begin(), pids_.end(), p);
    if (it == pids_.end()) continue;
    *it = 0;
    forget(p);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return Exit{std::size_t(it - pids_.begin()), code};
  }
}

void ChildProcesses::stop_all(double grace_s) {
  for (pid_t p : pids_)
    if (p) ::kill(p, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  for (auto& p : pids_) {
    while (p) {
      int status = 0;
      const pid_t r = ::waitpid(p, &status, WNOHANG);
      if (r == p || r < 0) {
        forget(p);
        p = 0;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(p, SIGKILL);
        ::waitpid(p, &status, 0);
        forget(p);
        p = 0;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

}  // namespace perspecta::core
