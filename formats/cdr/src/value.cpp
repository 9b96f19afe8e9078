#include "perspecta/cdr/value.hpp"

#include <stdexcept>

namespace perspecta::cdr {

const Value& Value::operator[](const std::string& field) const {
  for (const auto& [name, v] : fields) {
    if (name == field) return v;
  }
  throw std::out_of_range("message has no field '" + field + "'");
}

bool Value::has(const std::string& field) const {
  for (const auto& kv : fields) {
    if (kv.first == field) return true;
  }
  return false;
}

double Value::number() const {
  switch (kind) {
    case Kind::Bool: return b ? 1.0 : 0.0;
    case Kind::Int: return static_cast<double>(i);
    case Kind::Uint: return static_cast<double>(u);
    case Kind::Float: return f;
    default: throw std::invalid_argument("value is not a number");
  }
}

std::int64_t Value::integer() const {
  switch (kind) {
    case Kind::Bool: return b ? 1 : 0;
    case Kind::Int: return i;
    case Kind::Uint: return static_cast<std::int64_t>(u);
    default: throw std::invalid_argument("value is not an integer");
  }
}

const std::string& Value::text() const {
  if (kind != Kind::String) throw std::invalid_argument("value is not a string");
  return s;
}

}  // namespace perspecta::cdr
