#include "perspecta/cdr/cdr_encoder.hpp"

#include <cstring>
#include <stdexcept>

#include "perspecta/cdr/cdr_writer.hpp"

namespace perspecta::cdr {
namespace {

class Encoder {
 public:
  explicit Encoder(const MessageRegistry& registry) : registry_(registry) {}

  void message(const std::string& type, const Value& v, const std::string& path) {
    const MessageDef& def = registry_.get(type);
    if (v.kind != Value::Kind::Struct) fail(path, "expected a message of type " + type);
    if (def.fields.empty()) {
      out_.u8(0);  // rosidl's structure_needs_at_least_one_member
      return;
    }
    for (const auto& f : def.fields) {
      const std::string p = path.empty() ? f.name : path + "." + f.name;
      if (!v.has(f.name)) fail(p, "missing");
      field(f, v[f.name], p);
    }
  }

  std::vector<std::uint8_t> take() { return out_.take(); }

 private:
  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw std::invalid_argument("CDR encode field '" + path + "': " + what);
  }
  void raw(std::uint64_t v, std::size_t n) {
    switch (n) {
      case 1: out_.put(static_cast<std::uint8_t>(v)); break;
      case 2: out_.put(static_cast<std::uint16_t>(v)); break;
      case 4: out_.put(static_cast<std::uint32_t>(v)); break;
      default: out_.put(v); break;
    }
  }

  void primitive(Primitive p, const Value& v, const std::string& path) {
    switch (p) {
      case Primitive::Bool: raw(v.integer() != 0, 1); break;
      case Primitive::Byte: case Primitive::Char: case Primitive::Int8: case Primitive::Uint8:
        raw(static_cast<std::uint64_t>(v.integer()), 1);
        break;
      case Primitive::Int16: case Primitive::Uint16: raw(static_cast<std::uint64_t>(v.integer()), 2); break;
      case Primitive::Int32: case Primitive::Uint32: raw(static_cast<std::uint64_t>(v.integer()), 4); break;
      case Primitive::Int64: case Primitive::Uint64: raw(static_cast<std::uint64_t>(v.integer()), 8); break;
      case Primitive::Float32: {
        const float x = static_cast<float>(v.number());
        std::uint32_t bits;
        std::memcpy(&bits, &x, 4);
        raw(bits, 4);
        break;
      }
      case Primitive::Float64: {
        const double x = v.number();
        std::uint64_t bits;
        std::memcpy(&bits, &x, 8);
        raw(bits, 8);
        break;
      }
      case Primitive::String: {
        if (v.kind != Value::Kind::String) fail(path, "expected a string");
        out_.string(v.s);
        break;
      }
      default: fail(path, "type not supported by the encoder");
    }
  }

  void element(const FieldDef& f, const Value& v, const std::string& path) {
    if (f.primitive == Primitive::None) {
      message(f.type, v, path);
    } else {
      try {
        primitive(f.primitive, v, path);
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).rfind("CDR encode", 0) == 0) throw;
        fail(path, e.what());
      }
    }
  }

  void field(const FieldDef& f, const Value& v, const std::string& path) {
    if (f.array == FieldDef::Array::None) return element(f, v, path);
    const bool bytes = v.kind == Value::Kind::Bytes;
    if (!bytes && v.kind != Value::Kind::Array) fail(path, "expected an array");
    const std::size_t n = bytes ? v.bytes.size() : v.items.size();
    if (f.array == FieldDef::Array::Fixed && n != f.array_size) {
      fail(path, "expected " + std::to_string(f.array_size) + " elements, got " + std::to_string(n));
    }
    if (f.array == FieldDef::Array::Bounded && n > f.array_size) fail(path, "more elements than the bound");
    if (f.array != FieldDef::Array::Fixed) raw(n, 4);
    if (bytes) {
      out_.raw(v.bytes.data(), v.bytes.size());
      return;
    }
    for (std::size_t k = 0; k < n; ++k) element(f, v.items[k], path + "[" + std::to_string(k) + "]");
  }

  const MessageRegistry& registry_;
  CdrWriter out_;
};

}  // namespace

std::vector<std::uint8_t> encode_cdr(const MessageRegistry& registry, const std::string& type, const Value& value) {
  Encoder e(registry);
  e.message(type, value, "");
  return e.take();
}

namespace {
Value of_kind(Value::Kind kind) {
  Value x;
  x.kind = kind;
  return x;
}
}  // namespace

Value make_bool(bool v) {
  Value x = of_kind(Value::Kind::Bool);
  x.b = v;
  return x;
}
Value make_int(std::int64_t v) {
  Value x = of_kind(Value::Kind::Int);
  x.i = v;
  return x;
}
Value make_uint(std::uint64_t v) {
  Value x = of_kind(Value::Kind::Uint);
  x.u = v;
  return x;
}
Value make_float(double v) {
  Value x = of_kind(Value::Kind::Float);
  x.f = v;
  return x;
}
Value make_string(std::string v) {
  Value x = of_kind(Value::Kind::String);
  x.s = std::move(v);
  return x;
}
Value make_bytes(std::vector<std::uint8_t> v) {
  Value x = of_kind(Value::Kind::Bytes);
  x.bytes = std::move(v);
  return x;
}
Value make_array(std::vector<Value> items) {
  Value x = of_kind(Value::Kind::Array);
  x.items = std::move(items);
  return x;
}
Value make_struct(std::vector<std::pair<std::string, Value>> fields) {
  Value x = of_kind(Value::Kind::Struct);
  x.fields = std::move(fields);
  return x;
}

}  // namespace perspecta::cdr
