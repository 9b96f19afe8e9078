#include "perspecta/spec.hpp"

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"

namespace perspecta {

PortSpec& Spec::add_port(std::vector<PortSpec>& ports, std::string name, std::string type, std::string doc,
                         bool required) {
  for (const auto& p : ports)
    if (p.name == name) throw RuntimeFailure("port '" + name + "' declared twice");
  ports.push_back(PortSpec{std::move(name), std::move(type), std::move(doc), required});
  return ports.back();
}

ParamSpec& Spec::add_param(std::string name, ParamType type, std::string doc) {
  for (const auto& p : params_)
    if (p.name() == name) throw RuntimeFailure("parameter '" + name + "' declared twice");
  params_.emplace_back(std::move(name), type, std::move(doc));
  return params_.back();
}

ParamSpec& Spec::param(bool& t, std::string name, std::string doc, bool def) {
  auto& p = add_param(std::move(name), ParamType::boolean, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(int& t, std::string name, std::string doc, int def) {
  auto& p = add_param(std::move(name), ParamType::integer, std::move(doc));
  p.bind(&t, ParamValue(std::int64_t(def)));
  t = def;
  return p;
}
ParamSpec& Spec::param(std::int64_t& t, std::string name, std::string doc, std::int64_t def) {
  auto& p = add_param(std::move(name), ParamType::integer, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(double& t, std::string name, std::string doc, double def) {
  auto& p = add_param(std::move(name), ParamType::real, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(std::string& t, std::string name, std::string doc, std::string def) {
  auto& p = add_param(std::move(name), ParamType::string, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(std::string& t, std::string name, std::string doc, const char* def) {
  return param(t, std::move(name), std::move(doc), std::string(def));
}
ParamSpec& Spec::param(std::vector<double>& t, std::string name, std::string doc, std::vector<double> def) {
  auto& p = add_param(std::move(name), ParamType::real_list, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(std::vector<std::string>& t, std::string name, std::string doc,
                       std::vector<std::string> def) {
  auto& p = add_param(std::move(name), ParamType::string_list, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}
ParamSpec& Spec::param(ParamTable& t, std::string name, std::string doc, ParamTable def) {
  auto& p = add_param(std::move(name), ParamType::table, std::move(doc));
  p.bind(&t, ParamValue(def));
  t = def;
  return p;
}

ParamSpec& Spec::param(Intrinsics& t, std::string name, std::string doc, const Intrinsics& def) {
  auto& p = add_param(std::move(name), ParamType::real_list, std::move(doc));
  p.bind_with(
      [&t](const ParamValue& v) {
        const auto& l = std::get<std::vector<double>>(v);
        t.fx = l[0];
        t.fy = l[1];
        t.cx = l[2];
        t.cy = l[3];
      },
      ParamValue(std::vector<double>{def.fx, def.fy, def.cx, def.cy}),
      [](const ParamValue& v) -> std::string {
        const auto& l = std::get<std::vector<double>>(v);
        if (l[0] > 0 && l[1] > 0) return {};
        return "the focal lengths fx, fy (the first two of [fx, fy, cx, cy]) must be positive, got " +
               ParamSpec::format(ParamValue(std::vector<double>{l[0], l[1]}));
      });
  p.size(4);
  t = def;
  return p;
}

void Spec::throw_enum_default_unnamed(const std::string& name) {
  throw RuntimeFailure("parameter '" + name + "': the default is not in the enum's names table");
}

const PortSpec* Spec::find_input(std::string_view name) const {
  for (const auto& p : inputs_)
    if (p.name == name) return &p;
  return nullptr;
}
const PortSpec* Spec::find_output(std::string_view name) const {
  for (const auto& p : outputs_)
    if (p.name == name) return &p;
  return nullptr;
}
const ParamSpec* Spec::find_param(std::string_view name) const {
  for (const auto& p : params_)
    if (p.name() == name) return &p;
  return nullptr;
}

}  // namespace perspecta
