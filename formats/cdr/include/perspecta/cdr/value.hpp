#pragma once
// A decoded message: a tree of values. Arrays of bytes (uint8, int8, byte, char) stay one
// contiguous buffer so that an image's pixels are not a vector of values.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace perspecta::cdr {

struct Value {
  enum class Kind { Bool, Int, Uint, Float, String, Bytes, Array, Struct } kind = Kind::Struct;
  bool b = false;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double f = 0.0;
  std::string s;
  std::vector<std::uint8_t> bytes;
  std::vector<Value> items;                          // Array
  std::vector<std::pair<std::string, Value>> fields;  // Struct

  // Struct member; throws std::out_of_range naming the field when absent.
  const Value& operator[](const std::string& field) const;
  bool has(const std::string& field) const;
  // Numeric value of Bool / Int / Uint / Float; throws std::invalid_argument otherwise.
  double number() const;
  std::int64_t integer() const;
  const std::string& text() const;  // String; throws otherwise
};

}  // namespace perspecta::cdr
