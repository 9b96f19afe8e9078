#pragma once
// Encoding and decoding of single MCAP records (opcode, uint64 length, body).
#include <cstddef>
#include <cstdint>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

// Bytes of opcode + length in front of every record body.
inline constexpr std::size_t kRecordPrefix = 9;

// Appends one whole record to `out` and returns its length (prefix included). `pad` appends
// three reserved bytes to records whose bodies may grow in later versions (as the conformance
// suite's "pad" variants do); readers must skip them. Footer, Message, Chunk and DataEnd cannot
// be padded and ignore it.
std::uint64_t append_record(Bytes& out, const Record& record, bool pad = false);

// Decodes a record body. Extra bytes after the known fields are skipped (the spec's rule for
// forward compatibility). Throws std::runtime_error naming the field that runs past the body.
// Unknown opcodes give UnknownRecord. This is the fuzzing entry point for a single record.
Record decode_record(std::uint8_t opcode, const std::uint8_t* body, std::size_t size);

}  // namespace perspecta::mcap
