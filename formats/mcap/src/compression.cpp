#include "perspecta/mcap/compression.hpp"

#define LZ4F_STATIC_LINKING_ONLY  // LZ4F_compressFrame_usingCDict: a frame on a kept context
#include <lz4frame.h>
#include <zstd.h>

#include <stdexcept>

namespace perspecta::mcap {

bool is_supported_compression(const std::string& name) {
  return name.empty() || name == "lz4" || name == "zstd";
}

Compressor::Compressor(const std::string& compression) : compression_(compression) {
  if (compression == "zstd") {
    context_ = ZSTD_createCCtx();
  } else if (compression == "lz4") {
    LZ4F_cctx* ctx = nullptr;
    if (!LZ4F_isError(LZ4F_createCompressionContext(&ctx, LZ4F_VERSION))) context_ = ctx;
  } else {
    throw std::invalid_argument("unknown compression '" + compression + "' (expected 'lz4' or 'zstd')");
  }
  if (!context_) throw std::runtime_error(compression + ": cannot create a compression context");
}

Compressor::~Compressor() {
  if (compression_ == "zstd") ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(context_));
  if (compression_ == "lz4") LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(context_));
}

Compressor::Output Compressor::compress(const std::uint8_t* data, std::size_t size) {
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = size;
  const std::size_t bound = compression_ == "zstd" ? ZSTD_compressBound(size) : LZ4F_compressFrameBound(size, &prefs);
  if (bound > capacity_) {
    out_.reset(new std::uint8_t[bound]);  // not zeroed: the compressor writes what is used
    capacity_ = bound;
  }
  if (compression_ == "zstd") {
    // Level 1: the recorder runs beside the graph; higher levels cost more than they save.
    // ZSTD_compressCCtx at a level is ZSTD_compress on a kept context (the same bytes).
    const std::size_t n = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(context_), out_.get(), capacity_, data, size, 1);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    return {out_.get(), n};
  }
  // LZ4F_compressFrame is this on a context of its own (the same bytes).
  const std::size_t n = LZ4F_compressFrame_usingCDict(static_cast<LZ4F_cctx*>(context_), out_.get(), capacity_, data,
                                                      size, nullptr, &prefs);
  if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
  return {out_.get(), n};
}

Bytes compress(const std::string& compression, const std::uint8_t* data, std::size_t size) {
  if (compression.empty()) return Bytes(data, data + size);
  if (compression != "zstd" && compression != "lz4") {
    throw std::invalid_argument("unknown compression '" + compression + "' (expected '', 'lz4' or 'zstd')");
  }
  Compressor c(compression);
  const Compressor::Output out = c.compress(data, size);
  return Bytes(out.data, out.data + out.size);
}

namespace {

Bytes decompress_lz4(const std::uint8_t* data, std::size_t size, std::uint64_t expected) {
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
    throw std::runtime_error("lz4: cannot create a decompression context");
  }
  Bytes out(expected);
  std::size_t in_pos = 0, out_pos = 0;
  std::size_t status = 1;
  while (in_pos < size && status != 0) {
    std::size_t in_n = size - in_pos, out_n = out.size() - out_pos;
    status = LZ4F_decompress(ctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
    if (LZ4F_isError(status)) {
      LZ4F_freeDecompressionContext(ctx);
      throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(status));
    }
    in_pos += in_n;
    out_pos += out_n;
    if (in_n == 0 && out_n == 0) break;  // no progress: output full or input exhausted
  }
  LZ4F_freeDecompressionContext(ctx);
  if (status != 0 || out_pos != expected) {
    throw std::runtime_error("lz4: data decompress to " + std::to_string(out_pos) +
                             " bytes (frame " + (status == 0 ? "complete" : "incomplete") +
                             "), the chunk states " + std::to_string(expected));
  }
  return out;
}

}  // namespace

Bytes decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                 std::uint64_t expected) {
  if (compression.empty()) {
    if (size != expected) {
      throw std::runtime_error("uncompressed chunk holds " + std::to_string(size) +
                               " bytes, the chunk states " + std::to_string(expected));
    }
    return Bytes(data, data + size);
  }
  if (compression == "zstd") {
    Bytes out(expected);
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    if (n != expected) {
      throw std::runtime_error("zstd: data decompress to " + std::to_string(n) +
                               " bytes, the chunk states " + std::to_string(expected));
    }
    return out;
  }
  if (compression == "lz4") return decompress_lz4(data, size, expected);
  throw std::invalid_argument("unknown compression '" + compression + "' (expected '', 'lz4' or 'zstd')");
}

}  // namespace perspecta::mcap
