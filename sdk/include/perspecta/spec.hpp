// The static contract of a node: description, ports and parameters (DESIGN.md §2).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "perspecta/message.hpp"
#include "perspecta/params.hpp"
#include "perspecta/ports.hpp"

namespace perspecta {

struct Intrinsics;   // geometry.hpp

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

  // An enum member, written as one of the names (they are the choices `describe` shows):
  //   s.param(o.mode, "mode", "how", Mode::fast, {{Mode::fast, "fast"}, {Mode::exact, "exact"}});
  template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
  ParamSpec& param(E& target, std::string name, std::string doc, E def,
                   std::vector<std::pair<E, std::string>> names) {
    std::vector<std::string> choices;
    std::string def_name;
    for (const auto& [value, n] : names) {
      choices.push_back(n);
      if (value == def) def_name = n;
    }
    if (def_name.empty()) throw_enum_default_unnamed(name);
    auto& p = add_param(std::move(name), ParamType::enumeration, std::move(doc));
    p.bind_with(
        [&target, names](const ParamValue& v) {
          for (const auto& [value, n] : names)
            if (n == std::get<std::string>(v)) target = value;
        },
        ParamValue(def_name));
    p.choices(std::move(choices));
    target = def;
    return p;
  }

  // A std::chrono::duration member, written with a unit ("33ms", "0.5s", "2min"); a member of
  // integral count takes whole units only (a seconds member refuses "1500ms").
  template <class Rep, class Period>
  ParamSpec& param(std::chrono::duration<Rep, Period>& target, std::string name, std::string doc,
                   std::chrono::duration<Rep, Period> def) {
    using D = std::chrono::duration<Rep, Period>;
    auto& p = add_param(std::move(name), ParamType::duration, std::move(doc));
    std::function<std::string(const ParamValue&)> whole;
    if constexpr (std::is_integral_v<Rep>)
      whole = [](const ParamValue& v) -> std::string {
        const auto ns = std::get<std::chrono::nanoseconds>(v);
        if (std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration_cast<D>(ns)) == ns) return {};
        return format_duration(ns) + " is not a whole number of " +
               format_duration(std::chrono::duration_cast<std::chrono::nanoseconds>(D(1)));
      };
    p.bind_with([&target](const ParamValue& v) { target = std::chrono::duration_cast<D>(std::get<std::chrono::nanoseconds>(v)); },
                ParamValue(std::chrono::duration_cast<std::chrono::nanoseconds>(def)), std::move(whole));
    target = def;
    return p;
  }

  // A fixed-size vector member (Eigen::Vector3d, Eigen::Vector2f, ...), written as a list of
  // exactly that many numbers:  s.param(o.origin, "origin_m", "where", Eigen::Vector3d(0.6, 0, 0.5));
  // (The default is any expression of the vector's type, e.g. Eigen::Vector3d::UnitZ().)
  template <class V, class = std::enable_if_t<(V::RowsAtCompileTime > 0) && V::ColsAtCompileTime == 1>>
  ParamSpec& param(V& target, std::string name, std::string doc, const typename std::remove_cv<V>::type& def) {
    constexpr int n = V::RowsAtCompileTime;
    std::vector<double> d(n);
    for (int i = 0; i < n; ++i) d[std::size_t(i)] = double(def[i]);
    auto& p = add_param(std::move(name), ParamType::real_list, std::move(doc));
    p.bind_with(
        [&target](const ParamValue& v) {
          const auto& l = std::get<std::vector<double>>(v);
          for (int i = 0; i < n; ++i) target[i] = typename V::Scalar(l[std::size_t(i)]);
        },
        ParamValue(d));
    p.size(std::size_t(n));
    target = def;
    return p;
  }

  // Pinhole intrinsics (geometry.hpp), written [fx, fy, cx, cy] in pixels (fx, fy > 0); the
  // image size is not a parameter and keeps the member's value.
  ParamSpec& param(Intrinsics& target, std::string name, std::string doc, const Intrinsics& def);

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
  [[noreturn]] static void throw_enum_default_unnamed(const std::string& name);

  std::string description_;
  std::vector<PortSpec> inputs_, outputs_;
  std::deque<ParamSpec> params_;   // deque: references stay valid while declaring
};

}  // namespace perspecta
