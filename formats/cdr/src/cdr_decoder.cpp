#include "perspecta/cdr/cdr_decoder.hpp"

#include <cstring>
#include <stdexcept>

#include "perspecta/data_text.hpp"

namespace perspecta::cdr {
namespace {

constexpr int kMaxDepth = 64;  // a self-referencing definition must not recurse forever

class Decoder {
 public:
  Decoder(const MessageRegistry& registry, const std::string& type, const std::uint8_t* data, std::size_t size)
      : registry_(registry), type_(type), data_(data), size_(size) {
    if (size < 4) fail("", "CDR data of " + std::to_string(size) + " bytes lack the 4-byte encapsulation header");
    // Encapsulation kinds: 0x0000 CDR_BE, 0x0001 CDR_LE (plain CDR, as ROS 2 writes it).
    if (data[0] != 0 || data[1] > 1) {
      fail("", "unsupported CDR encapsulation 0x" + hex(data[0]) + hex(data[1]) + " (expected CDR_LE or CDR_BE)");
    }
    little_ = data[1] == 1;
    pos_ = 4;
  }

  Value message(const std::string& type, const std::string& path, int depth) {
    if (depth > kMaxDepth) fail(path, "messages nest deeper than " + std::to_string(kMaxDepth) + " levels");
    const MessageDef* def = nullptr;
    try {
      def = &registry_.get(type);
    } catch (const std::out_of_range& e) {
      fail(path, e.what());
    }
    Value v;
    v.kind = Value::Kind::Struct;
    if (def->fields.empty()) {
      // rosidl gives an empty message one uint8 member (structure_needs_at_least_one_member).
      read_primitive(Primitive::Uint8, path);
      return v;
    }
    v.fields.reserve(def->fields.size());
    for (const auto& f : def->fields) {
      const std::string p = path.empty() ? f.name : path + "." + f.name;
      v.fields.emplace_back(f.name, field(f, p, depth));
    }
    return v;
  }

  std::size_t position() const { return pos_; }

 private:
  static std::string hex(std::uint8_t b) {
    const char* digits = "0123456789ABCDEF";
    return {digits[b >> 4], digits[b & 15]};
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    // The type and field names come from the bag's own definitions: never let them break UTF-8.
    throw std::runtime_error(escape_invalid_utf8("CDR " + type_ + (path.empty() ? "" : " field '" + path + "'")) +
                             " at byte " + std::to_string(pos_) + ": " + what);
  }

  void align(std::size_t n) {
    const std::size_t rel = pos_ - 4;
    const std::size_t pad = (n - rel % n) % n;
    pos_ = std::min(size_, pos_ + pad);
  }

  void need(std::size_t n, const std::string& path) const {
    if (n > size_ - pos_) fail(path, "needs " + std::to_string(n) + " bytes, " + std::to_string(size_ - pos_) + " left");
  }

  std::uint64_t raw(std::size_t n, const std::string& path) {
    align(n);
    need(n, path);
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint8_t byte = data_[pos_ + (little_ ? n - 1 - k : k)];
      v = (v << 8) | byte;
    }
    pos_ += n;
    return v;
  }

  std::uint32_t count(const std::string& path) { return static_cast<std::uint32_t>(raw(4, path)); }

  static std::size_t size_of(Primitive p) {
    switch (p) {
      case Primitive::Bool: case Primitive::Byte: case Primitive::Char: case Primitive::Int8: case Primitive::Uint8:
        return 1;
      case Primitive::Int16: case Primitive::Uint16: return 2;
      case Primitive::Int32: case Primitive::Uint32: case Primitive::Float32: return 4;
      case Primitive::Int64: case Primitive::Uint64: case Primitive::Float64: return 8;
      default: return 0;
    }
  }

  Value read_primitive(Primitive p, const std::string& path) {
    Value v;
    switch (p) {
      case Primitive::Bool:
        v.kind = Value::Kind::Bool;
        v.b = raw(1, path) != 0;
        break;
      case Primitive::Byte: case Primitive::Char: case Primitive::Uint8: case Primitive::Uint16:
      case Primitive::Uint32: case Primitive::Uint64:
        v.kind = Value::Kind::Uint;
        v.u = raw(size_of(p), path);
        break;
      case Primitive::Int8: case Primitive::Int16: case Primitive::Int32: case Primitive::Int64: {
        const std::size_t n = size_of(p);
        const std::uint64_t u = raw(n, path);
        const int shift = static_cast<int>(64 - 8 * n);
        v.kind = Value::Kind::Int;
        v.i = static_cast<std::int64_t>(u << shift) >> shift;  // sign extension
        break;
      }
      case Primitive::Float32: {
        const auto bits = static_cast<std::uint32_t>(raw(4, path));
        float x;
        std::memcpy(&x, &bits, 4);
        v.kind = Value::Kind::Float;
        v.f = x;
        break;
      }
      case Primitive::Float64: {
        const std::uint64_t bits = raw(8, path);
        std::memcpy(&v.f, &bits, 8);
        v.kind = Value::Kind::Float;
        break;
      }
      case Primitive::String: {
        const std::uint32_t n = count(path);  // length including the terminating NUL
        need(n, path);
        v.kind = Value::Kind::String;
        v.s.assign(reinterpret_cast<const char*>(data_ + pos_), n > 0 ? n - 1 : 0);
        pos_ += n;
        break;
      }
      case Primitive::WString: {
        // Fast CDR: a uint32 count of characters, each as 4 bytes; kept as raw bytes.
        const std::uint32_t n = count(path);
        if (n > (size_ - pos_) / 4) fail(path, "wstring of " + std::to_string(n) + " characters runs past the end");
        v.kind = Value::Kind::Bytes;
        v.bytes.assign(data_ + pos_, data_ + pos_ + 4 * n);
        pos_ += 4 * std::size_t{n};
        break;
      }
      case Primitive::None:
        fail(path, "internal: not a primitive");
    }
    return v;
  }

  Value element(const FieldDef& f, const std::string& path, int depth) {
    if (f.primitive == Primitive::None) return message(f.type, path, depth + 1);
    return read_primitive(f.primitive, path);
  }

  Value field(const FieldDef& f, const std::string& path, int depth) {
    if (f.array == FieldDef::Array::None) return element(f, path, depth);
    std::uint64_t n = f.array_size;
    if (f.array != FieldDef::Array::Fixed) {
      n = count(path);
      if (f.array == FieldDef::Array::Bounded && n > f.array_size) {
        fail(path, "sequence of " + std::to_string(n) + " exceeds its bound " + std::to_string(f.array_size));
      }
    }
    // Every element takes at least one byte: a count beyond the data is damage, not a huge allocation.
    if (n > size_ - pos_) fail(path, "array of " + std::to_string(n) + " elements runs past the end");
    Value v;
    const std::size_t width = size_of(f.primitive);
    if (width == 1 && f.primitive != Primitive::Bool) {
      v.kind = Value::Kind::Bytes;
      v.bytes.assign(data_ + pos_, data_ + pos_ + n);
      pos_ += n;
      return v;
    }
    v.kind = Value::Kind::Array;
    v.items.reserve(n);
    for (std::uint64_t k = 0; k < n; ++k) v.items.push_back(element(f, path + "[" + std::to_string(k) + "]", depth));
    return v;
  }

  const MessageRegistry& registry_;
  std::string type_;
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool little_ = true;
};

}  // namespace

Value decode_cdr(const MessageRegistry& registry, const std::string& type, const std::uint8_t* data, std::size_t size) {
  Decoder d(registry, type, data, size);
  return d.message(type, "", 0);
}

std::size_t cdr_consumed(const MessageRegistry& registry, const std::string& type, const std::uint8_t* data,
                         std::size_t size) {
  Decoder d(registry, type, data, size);
  d.message(type, "", 0);
  return d.position();
}

}  // namespace perspecta::cdr
