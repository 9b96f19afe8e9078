#include "perspecta/context.hpp"

#include <iostream>
#include <mutex>

namespace perspecta {

namespace {
std::mutex& log_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

const Context::Slot& Context::input_slot(std::string_view port) const {
  for (const auto& s : inputs_)
    if (s.name == port) return s;
  std::string known;
  for (const auto& s : inputs_) known += (known.empty() ? "" : ", ") + s.name;
  throw RuntimeFailure(where() + "no input port '" + std::string(port) + "' (declared: " + known + ")");
}

Context::Slot& Context::output_slot(std::string_view port) {
  for (auto& s : outputs_)
    if (s.name == port) return s;
  std::string known;
  for (const auto& s : outputs_) known += (known.empty() ? "" : ", ") + s.name;
  throw RuntimeFailure(where() + "no output port '" + std::string(port) + "' (declared: " + known + ")");
}

void Context::check_type(const Slot& s, std::string_view type) const {
  if (s.type == "*" || type == "*" || s.type == type) return;
  throw RuntimeFailure(where() + "port '" + s.name + "' carries " + s.type + ", not " + std::string(type));
}

std::string Context::where() const { return node_name_.empty() ? std::string() : node_name_ + ": "; }

std::filesystem::path Context::output_dir() const {
  std::filesystem::path dir = run_dir_.empty() ? std::filesystem::path("perspecta-out") : run_dir_;
  dir /= node_name_.empty() ? std::string("node") : node_name_;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InvalidInput(where() + "cannot create output folder " + dir.string() + ": " + ec.message());
  return dir;
}

NodeHost& Context::host() const {
  if (!host_) throw RuntimeFailure(where() + "no host services in this context");
  return *host_;
}

void Context::log(std::string_view message) const {
  std::lock_guard<std::mutex> lock(log_mutex());
  std::cout << "[" << node_name_ << "] " << message << "\n" << std::flush;
}

}  // namespace perspecta
