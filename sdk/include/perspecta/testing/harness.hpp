// Runs one node on given inputs in a unit test, without YAML or the runtime.
//
//   perspecta::testing::Harness h(std::make_unique<LeftRightJudge>());
//   h.param("theta_deg", 10.0).open();
//   h.push("heads", heads).push("objects", objects);
//   h.tick();
//   auto sides = h.output<perspecta::SideMatrix>("sides");
//
// The harness is a host: it drives the node through the runtime's own tick driver
// (perspecta/host/tick.hpp), so a node runs on the same ticks, sees the same context and
// emits the same outputs and metrics as in a graph. Until an input is pushed the node is a
// source (like a graph node without connected inputs); afterwards a tick runs it when an
// input was pushed and every required one was, and a tick that pushed some inputs but not a
// required one is an error naming it (a graph would skip the node on that tick).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "perspecta/context.hpp"
#include "perspecta/host/node_instance.hpp"
#include "perspecta/host/tick.hpp"
#include "perspecta/node.hpp"
#include "perspecta/spec.hpp"

namespace perspecta::testing {

class Harness : public NodeHost {
 public:
  using Factory = std::function<std::unique_ptr<Node>()>;

  explicit Harness(std::unique_ptr<Node> node, std::string name = "node");
  // A node created elsewhere, e.g. by the runtime's plugin registry from its shared library.
  explicit Harness(std::unique_ptr<NodeInstance> instance);
  ~Harness() override;

  // Sets a parameter (before open); the value is checked against the spec at open.
  Harness& param(const std::string& name, ParamValue value);
  Harness& param(const std::string& name, int value) { return param(name, ParamValue(std::int64_t(value))); }
  Harness& param(const std::string& name, bool value) { return param(name, ParamValue(value)); }
  Harness& param(const std::string& name, double value) { return param(name, ParamValue(value)); }
  Harness& param(const std::string& name, const char* value) { return param(name, ParamValue(std::string(value))); }
  // Seed passed to the node's context (default 0).
  Harness& seed(std::uint64_t s);
  // Folder for the node's output files (default: a fresh temporary folder).
  Harness& output_dir(std::filesystem::path dir);
  // Makes `kind` available to NodeHost::create_node (nested nodes).
  Harness& provide(const std::string& kind, Factory factory);

  // Binds and checks parameters (throws InvalidInput listing every problem), then open().
  Harness& open();
  // Sets an input for the next tick.
  Harness& push(const std::string& port, MessagePtr message);
  // Runs one tick (process() when the node runs, see above). Returns false once the node
  // signalled the end of its stream. Rethrows the node's exception.
  bool tick();
  // How the last tick went (ran, ended, timing, the Metrics emitted).
  const host::TickResult& last_tick() const { return last_; }
  // The end of the stream: runs finish() (inputs pushed since the last tick are processed
  // first) as the runtime's finish tick does, without closing the node.
  void end_stream();
  // Closes the node (once; after end_stream or instead of it).
  void close();
  // end_stream(), then close().
  void finish();

  template <class T>
  std::shared_ptr<const T> output(const std::string& port) const {
    MessagePtr m = output_message(port);
    if (!m) return nullptr;
    if (m->type_name() != T::kType)
      throw RuntimeFailure("harness: output '" + port + "' is " + std::string(m->type_name()));
    return std::static_pointer_cast<const T>(m);
  }
  MessagePtr output_message(const std::string& port) const;

  const Spec& spec() const { return inst_->spec(); }
  Node& node() { return inst_->node(); }
  Context& context() { return inst_->context(); }
  // Parameter values after open() (defaults included).
  const std::map<std::string, ParamValue>& resolved() const { return inst_->resolved(); }

  std::unique_ptr<EmbeddedNode> create_node(const std::string& kind, const ParamTable& params,
                                            const std::string& name) override;

 private:
  std::unique_ptr<NodeInstance> inst_;
  std::string name_;
  std::map<std::string, ParamValue> params_;
  std::map<std::string, Factory> factories_;
  std::uint64_t seed_ = 0;
  std::filesystem::path out_dir_;
  std::int64_t tick_ = 0;
  host::TickResult last_;
  bool pushed_ = false;   // an input was pushed: no longer a source
  bool opened_ = false, finished_ = false, closed_ = false;
};

}  // namespace perspecta::testing
