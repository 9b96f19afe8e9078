#include "byte_io.hpp"

#include "perspecta/mcap/crc32.hpp"

namespace perspecta::mcap::detail {

void ByteWriter::little_endian(std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void ByteWriter::raw(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out_.insert(out_.end(), p, p + size);
}

void ByteWriter::str(const std::string& s) {
  u32(static_cast<std::uint32_t>(s.size()));
  raw(s.data(), s.size());
}

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  const std::size_t length_at = size();
  u32(0);
  for (const auto& [k, v] : m) {
    str(k);
    str(v);
  }
  patch_u32(length_at, static_cast<std::uint32_t>(size() - length_at - 4));
}

void ByteWriter::u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m) {
  u32(static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

void ByteWriter::patch_u32(std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void ByteWriter::patch_u64(std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint32_t ByteWriter::crc_since(std::size_t from) const {
  return crc32(out_.data() + from, out_.size() - from);
}

void ByteReader::need(std::uint64_t n, const char* field) const {
  if (n > size_ - pos_) {
    throw std::runtime_error(std::string("field '") + field + "' needs " + std::to_string(n) +
                             " bytes at body offset " + std::to_string(pos_) + " but only " +
                             std::to_string(size_ - pos_) + " remain");
  }
}

std::uint64_t ByteReader::little_endian(int bytes, const char* field) {
  need(bytes, field);
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | data_[pos_ + i];
  pos_ += bytes;
  return v;
}

std::uint8_t ByteReader::u8(const char* f) { return static_cast<std::uint8_t>(little_endian(1, f)); }
std::uint16_t ByteReader::u16(const char* f) { return static_cast<std::uint16_t>(little_endian(2, f)); }
std::uint32_t ByteReader::u32(const char* f) { return static_cast<std::uint32_t>(little_endian(4, f)); }
std::uint64_t ByteReader::u64(const char* f) { return little_endian(8, f); }

std::string ByteReader::str(const char* field) {
  const std::uint32_t n = u32(field);
  need(n, field);
  std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += n;
  return s;
}

Bytes ByteReader::bytes(std::uint64_t n, const char* field) {
  need(n, field);
  Bytes b(data_ + pos_, data_ + pos_ + n);
  pos_ += n;
  return b;
}

void ByteReader::skip(std::uint64_t n, const char* field) {
  need(n, field);
  pos_ += n;
}

std::map<std::string, std::string> ByteReader::string_map(const char* field) {
  std::map<std::string, std::string> m;
  block(field, [&](ByteReader& entry) {
    std::string key = entry.str(field);
    m[key] = entry.str(field);
  });
  return m;
}

std::map<std::uint16_t, std::uint64_t> ByteReader::u16_u64_map(const char* field) {
  std::map<std::uint16_t, std::uint64_t> m;
  block(field, [&](ByteReader& entry) {
    const std::uint16_t key = entry.u16(field);
    m[key] = entry.u64(field);
  });
  return m;
}

}  // namespace perspecta::mcap::detail
