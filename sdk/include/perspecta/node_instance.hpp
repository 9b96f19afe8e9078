// A node together with its declared spec and its context: what the runtime and the
// test harness both drive. Keeps the plugin library alive while the node lives.
#pragma once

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

  void open();
  void set_input(std::string_view port, MessagePtr msg) override;
  void process() override;
  MessagePtr output(std::string_view port) const override;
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
  bool opened_ = false, closed_ = false;
};

// Checks a path parameter's value on disk; returns the problem in words or "".
std::string check_path_param(const ParamSpec& spec, const std::string& path);

}  // namespace perspecta
