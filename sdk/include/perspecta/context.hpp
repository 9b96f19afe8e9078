// What a node sees while running: its inputs for this tick, its outputs, and services.
// Plugin-facing: a node reads its inputs and emits its outputs; what the runtime changes (the
// slots, the tick, the node's name and run folder) is reached only through the host-only
// perspecta/host/context_access.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/message.hpp"
#include "perspecta/ports.hpp"
#include "perspecta/params.hpp"

namespace perspecta {

class EmbeddedNode;
namespace host {
class ContextAccess;
}

// Services the host offers to nodes (implemented by the runtime and by the test harness).
class NodeHost {
 public:
  virtual ~NodeHost() = default;
  // Creates another plugin's node, bound to `params` and opened, to be driven by the
  // calling node (e.g. head_pose.normalise wraps any head-pose estimator).
  virtual std::unique_ptr<EmbeddedNode> create_node(const std::string& kind, const ParamTable& params,
                                                    const std::string& name) = 0;
};

class Context {
 public:
  struct Slot {
    std::string name;
    std::string type;   // declared type, "*" for any
    MessagePtr message;
  };

  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Required input (throws RuntimeFailure naming the port if absent or of another type).
  template <class T>
  std::shared_ptr<const T> get(std::string_view port) const {
    const Slot& s = input_slot(port);
    if (!s.message) throw RuntimeFailure(where() + "input '" + std::string(port) + "' has no message this tick");
    check_type(s, T::kType);
    return std::static_pointer_cast<const T>(s.message);
  }
  // Optional input: null when absent.
  template <class T>
  std::shared_ptr<const T> get_if(std::string_view port) const {
    const Slot& s = input_slot(port);
    if (!s.message) return nullptr;
    check_type(s, T::kType);
    return std::static_pointer_cast<const T>(s.message);
  }
  // Typed port constants (ports.hpp): the type comes with the port.
  template <class T>
  std::shared_ptr<const T> get(const In<T>& port) const {
    return get<T>(port.name);
  }
  template <class T>
  std::shared_ptr<const T> get(const OptionalIn<T>& port) const {
    return get_if<T>(port.name);
  }
  MessagePtr get_message(std::string_view port) const { return input_slot(port).message; }
  bool has(std::string_view port) const { return static_cast<bool>(input_slot(port).message); }

  template <class T>
  void emit(std::string_view port, std::shared_ptr<const T> msg) {
    Slot& s = output_slot(port);
    check_type(s, T::kType);
    s.message = std::move(msg);
  }
  template <class T>
  void emit(std::string_view port, std::shared_ptr<T> msg) {
    emit(port, std::shared_ptr<const T>(std::move(msg)));
  }
  template <class T, class = std::enable_if_t<std::is_base_of_v<Message, std::decay_t<T>>>>
  void emit(std::string_view port, T&& value) {
    using U = std::decay_t<T>;
    emit(port, std::shared_ptr<const U>(std::make_shared<U>(std::forward<T>(value))));
  }

  // A message of any type on a port declared "*" (AnyMessage) or of the message's own type.
  void emit_message(std::string_view port, MessagePtr msg) {
    Slot& s = output_slot(port);
    if (msg) check_type(s, msg->type_name());
    s.message = std::move(msg);
  }

  template <class T, class V>
  void emit(const Out<T>& port, V&& value) {
    using U = std::decay_t<V>;
    static_assert(std::is_same_v<U, T> || std::is_same_v<U, std::shared_ptr<T>> ||
                      std::is_same_v<U, std::shared_ptr<const T>>,
                  "emit(port, value): the value's type is not the port's message type");
    emit(port.name, std::forward<V>(value));
  }

  // Sources call this when their stream has ended (nothing emitted this tick).
  void end_of_stream() { end_of_stream_ = true; }
  bool stream_ended() const { return end_of_stream_; }

  std::int64_t tick() const { return tick_; }
  std::uint64_t seed() const { return seed_; }       // per-node, derived from the run's seed
  bool finishing() const { return finishing_; }      // true during finish()
  const std::string& node_name() const { return node_name_; }
  // This node's folder inside the run directory (created on first call).
  std::filesystem::path output_dir() const;
  NodeHost& host() const;
  void log(std::string_view message) const;

  // This tick's inputs in port order, read-only (a sink that writes whatever arrives).
  const std::vector<Slot>& inputs() const { return inputs_; }

 private:
  friend class host::ContextAccess;   // the runtime's and the harness's side (host/context_access.hpp)

  const Slot& input_slot(std::string_view port) const;
  Slot& output_slot(std::string_view port);
  void check_type(const Slot& s, std::string_view type) const;
  std::string where() const;

  std::vector<Slot> inputs_, outputs_;
  std::string node_name_;
  std::uint64_t seed_ = 0;
  std::int64_t tick_ = 0;
  bool finishing_ = false;
  bool end_of_stream_ = false;
  std::filesystem::path run_dir_;
  NodeHost* host_ = nullptr;
};

}  // namespace perspecta
