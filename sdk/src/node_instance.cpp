#include "perspecta/host/node_instance.hpp"

#include <fstream>

#include "perspecta/host/context_access.hpp"
#include "perspecta/host/tick.hpp"

namespace perspecta {

NodeInstance::NodeInstance(std::unique_ptr<Node, Deleter> node, std::string name,
                           std::shared_ptr<const void> keep_alive)
    : keep_alive_(std::move(keep_alive)), node_(std::move(node)), name_(std::move(name)) {
  node_->setup(spec_);
  for (const auto& p : spec_.inputs()) host::ContextAccess::inputs(ctx_).push_back({p.name, p.type, nullptr});
  for (const auto& p : spec_.outputs()) host::ContextAccess::outputs(ctx_).push_back({p.name, p.type, nullptr});
  host::ContextAccess::configure(ctx_, name_, 0, {}, nullptr);
  declared_inputs_ = spec_.inputs().size();
}

NodeInstance::~NodeInstance() {
  if (opened_ && !closed_) {
    try {
      node_->close();
    } catch (...) {
      // Destructors never throw; close() errors were already reported by close().
    }
  }
  node_.reset();   // the node's code lives in the library: destroy it before releasing it
}

std::string check_path_param(const ParamSpec& spec, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  switch (spec.path_kind()) {
    case PathKind::none:
      return {};
    case PathKind::input_file: {
      if (!fs::exists(path, ec)) return "file not found: " + path;
      if (!fs::is_regular_file(path, ec)) return "not a regular file: " + path;
      std::ifstream f(path, std::ios::binary);
      if (!f) return "file not readable: " + path;
      return {};
    }
    case PathKind::input_dir:
      if (!fs::exists(path, ec)) return "folder not found: " + path;
      if (!fs::is_directory(path, ec)) return "not a folder: " + path;
      return {};
    case PathKind::input_path:
      if (!fs::exists(path, ec)) return "file or folder not found: " + path;
      return {};
    case PathKind::output_path: {
      fs::path parent = fs::path(path).parent_path();
      if (parent.empty()) return {};
      if (fs::exists(parent, ec) && !fs::is_directory(parent, ec)) return "not a folder: " + parent.string();
      return {};
    }
  }
  return {};
}

std::vector<ParamProblem> NodeInstance::assign(const BindResult& bound) {
  std::vector<ParamProblem> problems = bound.problems;
  resolved_.clear();
  for (const auto& p : spec_.params()) {
    auto it = bound.values.find(p.name());
    if (it == bound.values.end()) continue;   // a problem (reported): the member keeps its default
    p.assign(it->second);
    resolved_[p.name()] = it->second;
  }
  add_named_inputs(bound, problems);
  return problems;
}

std::vector<std::string> NodeInstance::bind(const std::map<std::string, ParamValue>& values) {
  ParamBinder binder(spec_);
  for (const auto& [key, v] : values) binder.set(key, v);
  std::vector<std::string> errors;
  for (const auto& p : assign(binder.bind())) errors.push_back(p.key + ": " + p.message);
  return errors;
}

void NodeInstance::add_named_inputs(const BindResult& bound, std::vector<ParamProblem>& problems) {
  spec_.inputs_.erase(spec_.inputs_.begin() + std::ptrdiff_t(declared_inputs_), spec_.inputs_.end());
  auto& slots = host::ContextAccess::inputs(ctx_);
  slots.erase(slots.begin() + std::ptrdiff_t(declared_inputs_), slots.end());
  for (const auto& p : spec_.params()) {
    if (!p.names_input_ports()) continue;
    auto it = resolved_.find(p.name());   // absent when the value failed its check (reported)
    if (it == resolved_.end()) continue;
    for (const auto& port : std::get<std::vector<std::string>>(it->second)) {
      if (spec_.find_input(port)) {
        auto m = bound.marks.find(p.name());
        problems.push_back(ParamProblem{m == bound.marks.end() ? ParamMark{} : m->second, p.name(), port,
                                        "'" + port + "' is already an input port (named twice, or declared)"});
        continue;
      }
      spec_.inputs_.push_back(PortSpec{port, "*", "named by the parameter '" + p.name() + "'", false});
      slots.push_back({port, "*", nullptr});
    }
  }
}

void NodeInstance::configure(std::uint64_t seed, std::filesystem::path run_dir, NodeHost* host) {
  host::ContextAccess::configure(ctx_, name_, seed, std::move(run_dir), host);
}

void NodeInstance::open() {
  node_->open(ctx_);
  opened_ = true;
}

void NodeInstance::set_input(std::string_view port, MessagePtr msg) {
  for (auto& s : host::ContextAccess::inputs(ctx_))
    if (s.name == port) {
      if (msg && s.type != "*" && msg->type_name() != s.type)
        throw RuntimeFailure(name_ + ": input '" + std::string(port) + "' expects " + s.type + ", got " +
                             std::string(msg->type_name()));
      s.message = std::move(msg);
      return;
    }
  throw RuntimeFailure(name_ + ": no input port '" + std::string(port) + "'");
}

void NodeInstance::set_input_slot(std::size_t slot, MessagePtr msg) {
  host::ContextAccess::inputs(ctx_).at(slot).message = std::move(msg);
}

bool NodeInstance::has_pending_inputs() const {
  for (const auto& s : ctx_.inputs())
    if (s.message) return true;
  return false;
}

void NodeInstance::process() {
  const host::TickResult r = host::run_tick(*this, {embedded_ticks_++, false, spec_.inputs().empty()});
  if (r.exception) std::rethrow_exception(r.exception);
  if (!r.ran && !r.missing.empty())
    throw RuntimeFailure(name_ + ": input '" + r.missing + "' has no message this tick (set_input before process)");
}

const std::vector<Context::Slot>& NodeInstance::outputs() const { return host::ContextAccess::outputs(ctx_); }

MessagePtr NodeInstance::output(std::string_view port) const {
  for (const auto& s : outputs())
    if (s.name == port) return s.message;
  throw RuntimeFailure(name_ + ": no output port '" + std::string(port) + "'");
}

void NodeInstance::finish() { node_->finish(ctx_); }

void NodeInstance::close() {
  if (opened_ && !closed_) {
    closed_ = true;
    node_->close();
  }
}

void NodeInstance::clear_inputs() { host::ContextAccess::clear_inputs(ctx_); }

}  // namespace perspecta
