#pragma once
// CDR encoding (CDR_LE, as ROS 2 writes it) of a Value tree by its message definition: the
// inverse of decode_cdr, for recording ROS 2 messages and for building test bags.
#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/cdr/msg_definition.hpp"
#include "perspecta/cdr/value.hpp"

namespace perspecta::cdr {

// Throws std::invalid_argument naming the field path when the value lacks a field or has the
// wrong kind or array size.
std::vector<std::uint8_t> encode_cdr(const MessageRegistry& registry, const std::string& type, const Value& value);

// Value builders.
Value make_bool(bool v);
Value make_int(std::int64_t v);
Value make_uint(std::uint64_t v);
Value make_float(double v);
Value make_string(std::string v);
Value make_bytes(std::vector<std::uint8_t> v);
Value make_array(std::vector<Value> items);
Value make_struct(std::vector<std::pair<std::string, Value>> fields);

}  // namespace perspecta::cdr
