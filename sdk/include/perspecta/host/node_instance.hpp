// Host-only: a node together with its declared spec and its context, what the runtime, the
// test harness and nested nodes all drive through one tick driver (perspecta/host/tick.hpp).
// Keeps the plugin library alive while the node lives. Plugins never need this header (they
// create nested nodes through NodeHost and drive them as EmbeddedNode).
#pragma once

// Marks host-only headers (tests/sdk/test_host_boundary.cpp: no plugin-facing header includes one).
#ifndef PERSPECTA_HOST_ONLY_HEADER
#define PERSPECTA_HOST_ONLY_HEADER 1
#endif

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/context.hpp"
#include "perspecta/node.hpp"
#include "perspecta/param_binder.hpp"
#include "perspecta/spec.hpp"

namespace perspecta {

class NodeInstance : public EmbeddedNode {
 public:
  using Deleter = std::function<void(Node*)>;

  // Calls node->setup() and creates one context slot per declared port.
  // `keep_alive` (e.g. the shared library) is released only after the node is destroyed.
  NodeInstance(std::unique_ptr<Node, Deleter> node, std::string name, std::shared_ptr<const void> keep_alive = {});
  ~NodeInstance() override;

  const Spec& spec() const override { return spec_; }
  const std::string& name() const { return name_; }
  Node& node() { return *node_; }
  Context& context() { return ctx_; }
  const Context& context() const { return ctx_; }

  // Assigns what a ParamBinder bound (param_binder.hpp) to the node's members, even when
  // other parameters had problems, then adds the input ports named by ParamSpec::input_ports
  // parameters (optional, any type) after the declared ones. Returns the binder's problems
  // and those of the named ports, located (empty when all is well).
  std::vector<ParamProblem> assign(const BindResult& bound);
  // Binds typed values and the defaults of the rest through a ParamBinder; returns every
  // problem as "key: message" (empty when all is well).
  std::vector<std::string> bind(const std::map<std::string, ParamValue>& values);
  // The value of every parameter after bind (for run.json).
  const std::map<std::string, ParamValue>& resolved() const { return resolved_; }

  // Names the context (node name, per-node seed, run folder, host services); before open().
  void configure(std::uint64_t seed, std::filesystem::path run_dir, NodeHost* host);
  void open();
  // Sets an input for the next tick, checked against the port's declared type.
  void set_input(std::string_view port, MessagePtr msg) override;
  // Sets input slot `slot` (spec().inputs() order) for the next tick; the graph's wiring
  // checked the types when it was built.
  void set_input_slot(std::size_t slot, MessagePtr msg);
  bool has_pending_inputs() const;
  // As a nested node (EmbeddedNode): one tick through the tick driver, numbered by its calls
  // (0, 1, ...); errors are rethrown, and a required input without a message is one.
  void process() override;
  MessagePtr output(std::string_view port) const override;
  // This tick's output slots (spec().outputs() order).
  const std::vector<Context::Slot>& outputs() const;
  void finish();
  void close();
  void clear_inputs();

  bool opened() const { return opened_; }

 private:
  void add_named_inputs(const BindResult& bound, std::vector<ParamProblem>& problems);

  std::shared_ptr<const void> keep_alive_;   // declared first: destroyed last
  std::unique_ptr<Node, Deleter> node_;
  std::string name_;
  Spec spec_;
  Context ctx_;
  std::map<std::string, ParamValue> resolved_;
  std::size_t declared_inputs_ = 0;   // inputs declared in setup; the rest are named by parameters
  std::int64_t embedded_ticks_ = 0;   // process() calls as a nested node
  bool opened_ = false, closed_ = false;
};

// Checks a path parameter's value on disk; returns the problem in words or "".
std::string check_path_param(const ParamSpec& spec, const std::string& path);

}  // namespace perspecta
