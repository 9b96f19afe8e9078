#pragma once
// Chunk compression: "" (none), "lz4" (LZ4 frame format) and "zstd" (Zstandard frame), as the
// MCAP specification names them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

bool is_supported_compression(const std::string& name);
// Throws std::invalid_argument naming the compression when it is not supported.
Bytes compress(const std::string& compression, const std::uint8_t* data, std::size_t size);

// Compresses chunk after chunk with one compression context and one output buffer, both kept
// from call to call (a writer compresses megabytes per chunk: no context set up, no buffer
// allocated and zeroed each time). The output is the same as compress()'s.
class Compressor {
 public:
  // Throws std::invalid_argument naming the compression when it is not "lz4" or "zstd".
  explicit Compressor(const std::string& compression);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  struct Output {
    const std::uint8_t* data;
    std::size_t size;
  };
  // The compressed bytes, valid until the next call.
  Output compress(const std::uint8_t* data, std::size_t size);

 private:
  std::string compression_;
  void* context_ = nullptr;  // ZSTD_CCtx or LZ4F_cctx
  std::unique_ptr<std::uint8_t[]> out_;
  std::size_t capacity_ = 0;
};
// Throws std::runtime_error when the data do not decompress to exactly `uncompressed_size` bytes.
Bytes decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                 std::uint64_t uncompressed_size);

}  // namespace perspecta::mcap
