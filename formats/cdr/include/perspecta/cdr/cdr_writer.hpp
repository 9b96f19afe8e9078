#pragma once
// A CDR_LE writer as ROS 2 serialises messages (rmw_fastrtps / Fast-CDR, plain CDR, XCDR1): the
// 4-byte encapsulation header {0x00, 0x01, 0x00, 0x00}, then every primitive little-endian and
// aligned to its own size (1, 2, 4 or 8 bytes) counted from after the header; strings as a
// uint32 length including the NUL, the characters and the NUL; sequences as a uint32 count and
// the elements; fixed arrays as the elements alone. Used by encode_cdr (Value trees) and by
// the typed message encoders of sink.mcap, which write straight into one buffer.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "CdrWriter writes CDR_LE by copying host values: a big-endian host needs byte swaps"
#endif

namespace perspecta::cdr {

class CdrWriter {
 public:
  // `reserve`: bytes expected, so that large payloads (images, clouds) are not reallocated.
  explicit CdrWriter(std::size_t reserve = 0) {
    out_.reserve(reserve + 4);
    reset();
  }
  // Starts a new message, keeping the buffer's capacity (a writer reused for every frame does
  // not allocate, nor fault in fresh pages, for each one).
  void reset() { out_.assign({0x00, 0x01, 0x00, 0x00}); }
  void reserve(std::size_t bytes) { out_.reserve(bytes + 4); }

  void align(std::size_t n) {
    const std::size_t rem = (out_.size() - 4) % n;
    if (rem) out_.resize(out_.size() + (n - rem), 0);
  }
  template <typename T>
  void put(T v) {  // a primitive of sizeof(T) bytes, aligned to its size (host is little-endian)
    static_assert(sizeof(T) <= 8, "CDR primitives are at most 8 bytes");
    align(sizeof(T));
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &v, sizeof(T));
  }
  void boolean(bool v) { put<std::uint8_t>(v ? 1 : 0); }
  void u8(std::uint8_t v) { put(v); }
  void u32(std::uint32_t v) { put(v); }
  void i32(std::int32_t v) { put(v); }
  void f32(float v) { put(v); }
  void f64(double v) { put(v); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  // The count of a sequence (uint32); its elements follow.
  void sequence_size(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }
  // uint8[] (or byte[] / char[]): count and the bytes.
  void byte_sequence(const void* data, std::size_t size) {
    sequence_size(size);
    raw(data, size);
  }
  // Bytes appended as they are (no alignment): fixed uint8 arrays, the body of a byte sequence.
  void raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + size);  // one pass (resize would zero the bytes first)
  }
  // Room for `size` bytes written by the caller (e.g. converted pixels); returns their start.
  std::uint8_t* grow(std::size_t size) {
    const std::size_t at = out_.size();
    out_.resize(at + size);
    return out_.data() + at;
  }

  std::size_t size() const { return out_.size(); }
  const std::vector<std::uint8_t>& bytes() const { return out_; }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::vector<std::uint8_t> out_;
};

}  // namespace perspecta::cdr
