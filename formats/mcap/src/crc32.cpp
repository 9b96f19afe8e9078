#include "perspecta/mcap/crc32.hpp"

#include <zlib.h>

namespace perspecta::mcap {

// zlib's crc32_z computes the same CRC-32 (it takes and returns the finished value, so the
// running state is its complement); its braided implementation is several times faster than
// a table-driven loop, and the sink checksums every byte it records (chunk and data CRCs).
std::uint32_t crc32_update(std::uint32_t state, const void* data, std::size_t size) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong crc = state ^ 0xFFFFFFFFu;
  crc = crc32_z(crc, p, size);
  return static_cast<std::uint32_t>(crc) ^ 0xFFFFFFFFu;
}

}  // namespace perspecta::mcap
