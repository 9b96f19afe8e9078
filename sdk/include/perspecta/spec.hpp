// The static contract of a node: description, ports and parameters (DESIGN.md §2).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "perspecta/message.hpp"
#include "perspecta/params.hpp"
#include "perspecta/ports.hpp"

namespace perspecta {

struct PortSpec {
  std::string name;
  std::string type;   // message type name, "*" for any
  std::string doc;
  bool required = true;
};

class Spec {
 public:
  void describe(std::string text) { description_ = std::move(text); }

  template <class T>
  PortSpec& input(std::string name, std::string doc = {}) {
    return add_port(inputs_, std::move(name), std::string(T::kType), std::move(doc), true);
  }
  template <class T>
  PortSpec& optional_input(std::string name, std::string doc = {}) {
    return add_port(inputs_, std::move(name), std::string(T::kType), std::move(doc), false);
  }
  template <class T>
  PortSpec& output(std::string name, std::string doc = {}) {
    return add_port(outputs_, std::move(name), std::string(T::kType), std::move(doc), false);
  }
  // Typed port constants (ports.hpp).
  template <class T>
  PortSpec& input(const In<T>& port) {
    return input<T>(port.name, port.doc);
  }
  template <class T>
  PortSpec& input(const OptionalIn<T>& port) {
    return optional_input<T>(port.name, port.doc);
  }
  template <class T>
  PortSpec& output(const Out<T>& port) {
    return output<T>(port.name, port.doc);
  }

  // Declares a parameter bound to a member; the member holds the default until bound.
  ParamSpec& param(bool& target, std::string name, std::string doc, bool def);
  ParamSpec& param(int& target, std::string name, std::string doc, int def);
  ParamSpec& param(std::int64_t& target, std::string name, std::string doc, std::int64_t def);
  ParamSpec& param(double& target, std::string name, std::string doc, double def);
  ParamSpec& param(std::string& target, std::string name, std::string doc, std::string def);
  ParamSpec& param(std::string& target, std::string name, std::string doc, const char* def);
  ParamSpec& param(std::vector<double>& target, std::string name, std::string doc, std::vector<double> def);
  ParamSpec& param(std::vector<std::string>& target, std::string name, std::string doc,
                   std::vector<std::string> def);
  ParamSpec& param(ParamTable& target, std::string name, std::string doc, ParamTable def);

  const std::string& description() const { return description_; }
  const std::vector<PortSpec>& inputs() const { return inputs_; }
  const std::vector<PortSpec>& outputs() const { return outputs_; }
  const std::deque<ParamSpec>& params() const { return params_; }
  const PortSpec* find_input(std::string_view name) const;
  const PortSpec* find_output(std::string_view name) const;
  const ParamSpec* find_param(std::string_view name) const;

 private:
  friend class NodeInstance;   // adds the input ports named by parameters (ParamSpec::input_ports) at bind
  PortSpec& add_port(std::vector<PortSpec>& ports, std::string name, std::string type, std::string doc,
                     bool required);
  ParamSpec& add_param(std::string name, ParamType type, std::string doc);

  std::string description_;
  std::vector<PortSpec> inputs_, outputs_;
  std::deque<ParamSpec> params_;   // deque: references stay valid while declaring
};

}  // namespace perspecta
