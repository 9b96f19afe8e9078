#pragma once
// Generic decoder of CDR-serialised ROS 2 messages (the `cdr` message encoding: a 4-byte
// encapsulation header, then the fields little- or big-endian, each primitive aligned to its
// size counted from after the header, 8 at most; strings and sequences with a uint32 count).
#include <cstddef>
#include <cstdint>
#include <string>

#include "perspecta/cdr/msg_definition.hpp"
#include "perspecta/cdr/value.hpp"

namespace perspecta::cdr {

// Decodes `data` as `type`. Throws std::runtime_error naming the type, the field path and the
// byte offset when the data end early or hold an impossible length. Fuzzing entry point.
Value decode_cdr(const MessageRegistry& registry, const std::string& type, const std::uint8_t* data,
                 std::size_t size);

// Bytes of `data` the decoder consumed (header included) for `type`; for tests of framing.
std::size_t cdr_consumed(const MessageRegistry& registry, const std::string& type, const std::uint8_t* data,
                         std::size_t size);

}  // namespace perspecta::cdr
