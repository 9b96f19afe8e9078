#pragma once
// CRC-32 (ISO-HDLC, polynomial 0xEDB88320, as zlib) used for every MCAP checksum.
#include <cstddef>
#include <cstdint>

namespace perspecta::mcap {

// Running form: start with kCrc32Init, feed with crc32_update, finish with crc32_final.
inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;
std::uint32_t crc32_update(std::uint32_t state, const void* data, std::size_t size);
inline std::uint32_t crc32_final(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }
inline std::uint32_t crc32(const void* data, std::size_t size) {
  return crc32_final(crc32_update(kCrc32Init, data, size));
}

}  // namespace perspecta::mcap
