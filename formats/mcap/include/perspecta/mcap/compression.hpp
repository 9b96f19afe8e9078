#pragma once
// Chunk compression: "" (none), "lz4" (LZ4 frame format) and "zstd" (Zstandard frame), as the
// MCAP specification names them.
#include <string>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

bool is_supported_compression(const std::string& name);
// Throws std::invalid_argument naming the compression when it is not supported.
Bytes compress(const std::string& compression, const std::uint8_t* data, std::size_t size);
// Throws std::runtime_error when the data do not decompress to exactly `uncompressed_size` bytes.
Bytes decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                 std::uint64_t uncompressed_size);

}  // namespace perspecta::mcap
