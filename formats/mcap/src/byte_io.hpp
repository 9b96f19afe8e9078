#pragma once
// Little-endian primitive encoding of MCAP fields (private to the library).
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap::detail {

// Appends fields to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(Bytes& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { little_endian(v, 2); }
  void u32(std::uint32_t v) { little_endian(v, 4); }
  void u64(std::uint64_t v) { little_endian(v, 8); }
  void raw(const void* data, std::size_t size);
  void str(const std::string& s);  // uint32 length + bytes
  void string_map(const std::map<std::string, std::string>& m);
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m);
  std::size_t size() const { return out_.size(); }
  void patch_u32(std::size_t at, std::uint32_t v);
  std::uint32_t crc_since(std::size_t from) const;
  void patch_u64(std::size_t at, std::uint64_t v);

 private:
  void little_endian(std::uint64_t v, int bytes);
  Bytes& out_;
};

// Reads fields from a bounded buffer; every overrun throws std::runtime_error naming the field.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t u8(const char* field);
  std::uint16_t u16(const char* field);
  std::uint32_t u32(const char* field);
  std::uint64_t u64(const char* field);
  std::string str(const char* field);
  Bytes bytes(std::uint64_t size, const char* field);
  std::map<std::string, std::string> string_map(const char* field);
  std::map<std::uint16_t, std::uint64_t> u16_u64_map(const char* field);
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  const std::uint8_t* cursor() const { return data_ + pos_; }
  void skip(std::uint64_t n, const char* field);
  // A uint32 byte length, then entries: calls read_entry(reader) until those bytes are used.
  template <class ReadEntry>
  void block(const char* field, ReadEntry&& read_entry) {
    const std::uint32_t n = u32(field);
    need(n, field);
    ByteReader inner(data_ + pos_, n);
    pos_ += n;
    while (inner.remaining() > 0) read_entry(inner);
  }

 private:
  void need(std::uint64_t n, const char* field) const;
  std::uint64_t little_endian(int bytes, const char* field);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline std::uint64_t load_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace perspecta::mcap::detail
