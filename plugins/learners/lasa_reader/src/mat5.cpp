#include "perspecta/learning/mat5.hpp"

#include <cstring>
#include <fstream>
#include <limits>

#include <zlib.h>

#include "perspecta/errors.hpp"

namespace perspecta::learning {

std::size_t MatArray::count() const {
  std::size_t n = 1;
  for (const std::int64_t d : dims) n *= std::size_t(d);  // bounded when parsed
  return n;
}

const MatArray* MatArray::field(const std::string& name, std::size_t element) const {
  if (kind != Kind::structure || fields.empty()) return nullptr;
  for (std::size_t f = 0; f < fields.size(); ++f)
    if (fields[f] == name) {
      const std::size_t i = element * fields.size() + f;
      return i < field_values.size() ? &field_values[i] : nullptr;
    }
  return nullptr;
}

namespace {

// Data element types (MAT-File Format, table "MAT-File Data Types").
enum : std::uint32_t {
  miINT8 = 1,
  miUINT8 = 2,
  miINT16 = 3,
  miUINT16 = 4,
  miINT32 = 5,
  miUINT32 = 6,
  miSINGLE = 7,
  miDOUBLE = 9,
  miINT64 = 12,
  miUINT64 = 13,
  miMATRIX = 14,
  miCOMPRESSED = 15,
};
constexpr int kCell = 1, kStruct = 2, kFirstNumeric = 6, kLastNumeric = 15;
// zlib's deflate cannot compress better than about 1032:1; a compressed element whose tag
// declares more than that is corrupt, whatever it says.
constexpr std::size_t kMaxDeflateRatio = 1032;

std::uint32_t le32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // little-endian files on a little-endian host
  return v;
}

std::size_t numeric_size(std::uint32_t type) {
  switch (type) {
    case miINT8:
    case miUINT8: return 1;
    case miINT16:
    case miUINT16: return 2;
    case miINT32:
    case miUINT32:
    case miSINGLE: return 4;
    case miDOUBLE:
    case miINT64:
    case miUINT64: return 8;
    default: return 0;
  }
}

double numeric_value(std::uint32_t type, const std::uint8_t* p) {
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return double(v);
  };
  switch (type) {
    case miINT8: return get(std::int8_t());
    case miUINT8: return get(std::uint8_t());
    case miINT16: return get(std::int16_t());
    case miUINT16: return get(std::uint16_t());
    case miINT32: return get(std::int32_t());
    case miUINT32: return get(std::uint32_t());
    case miSINGLE: return get(float());
    case miDOUBLE: return get(double());
    case miINT64: return get(std::int64_t());
    default: return get(std::uint64_t());
  }
}

struct Tag {
  std::uint32_t type = 0;
  std::size_t size = 0;  // bytes of data
  std::size_t data = 0;  // offset of the data
  std::size_t next = 0;  // offset of the next element (after padding)
};

class Parser {
 public:
  Parser(const std::string& what, const Mat5Limits& limits) : what_(what), limits_(limits) {}

  std::vector<MatArray> file(const std::uint8_t* p, std::size_t n) {
    if (n < 128) fail(0, "shorter than the 128-byte MAT-file header (" + std::to_string(n) + " bytes)");
    if (std::memcmp(p, "MATLAB 5.0 MAT-file", 19) != 0)
      fail(0, "not a MATLAB level-5 MAT-file (the header does not start with 'MATLAB 5.0 MAT-file')");
    if (p[126] == 'M' && p[127] == 'I') fail(126, "a big-endian MAT-file (only little-endian files are read)");
    if (p[126] != 'I' || p[127] != 'M') fail(126, "no endian indicator 'IM' in the header");
    if (p[124] != 0x00 || p[125] != 0x01) fail(124, "MAT-file version is not 0x0100");
    std::vector<MatArray> vars;
    std::size_t pos = 128;
    while (pos < n) {
      data_ = p;
      size_ = n;
      context_.clear();
      const Tag t = tag(pos);
      if (t.type == miCOMPRESSED) {
        vars.push_back(compressed(p + t.data, t.size, t.data));
        pos = t.data + t.size;  // compressed elements are not padded
      } else if (t.type == miMATRIX) {
        vars.push_back(matrix(t, 0));
        pos = t.next;
      } else {
        fail(pos, "top-level element of type " + std::to_string(t.type) + " (expected a matrix, 14, or a compressed "
                  "element, 15)");
      }
    }
    return vars;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InvalidInput(what_ + ": " + context_ + "byte " + std::to_string(at) + ": " + what);
  }

  Tag tag(std::size_t pos) const {
    if (pos + 8 > size_)
      fail(pos, "truncated: a data element tag needs 8 bytes, " + std::to_string(size_ - pos) + " remain");
    Tag t;
    const std::uint32_t first = le32(data_ + pos);
    if (first >> 16) {  // small data element: size and type in 4 bytes, data in the next 4
      t.type = first & 0xffff;
      t.size = first >> 16;
      if (t.size > 4) fail(pos, "small data element declares " + std::to_string(t.size) + " bytes (at most 4)");
      t.data = pos + 4;
      t.next = pos + 8;
      return t;
    }
    t.type = first;
    t.size = le32(data_ + pos + 4);
    if (t.size > size_ - pos - 8)
      fail(pos, "truncated or corrupt: the element declares " + std::to_string(t.size) + " bytes, " +
                    std::to_string(size_ - pos - 8) + " remain");
    t.data = pos + 8;
    t.next = std::min(size_, t.data + ((t.size + 7) & ~std::size_t(7)));  // padded to 8 bytes
    return t;
  }

  Tag expect(std::size_t pos, std::size_t end, std::uint32_t type, const char* what) const {
    if (pos >= end) fail(pos, std::string("the matrix ends before its ") + what);
    const Tag t = tag(pos);
    if (t.type != type)
      fail(pos, std::string(what) + " has element type " + std::to_string(t.type) + ", expected " +
                    std::to_string(type));
    if (t.data + t.size > end) fail(pos, std::string(what) + " runs past the end of its matrix");
    return t;
  }

  MatArray compressed(const std::uint8_t* src, std::size_t n, std::size_t at) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) fail(at, "zlib cannot be initialised");
    struct End {
      z_stream* z;
      ~End() { inflateEnd(z); }
    } end{&z};
    z.next_in = const_cast<Bytef*>(src);
    z.avail_in = uInt(std::min<std::size_t>(n, std::numeric_limits<uInt>::max()));
    std::uint8_t head[8];
    z.next_out = head;
    z.avail_out = 8;
    int rc = inflate(&z, Z_NO_FLUSH);
    if (z.avail_out != 0)
      fail(at, "corrupt compressed element: it does not inflate to a data element tag (zlib: " +
                   std::string(z.msg ? z.msg : "data ends early") + ")");
    const std::uint32_t type = le32(head);
    const std::size_t declared = le32(head + 4);
    if (type != miMATRIX) fail(at, "compressed element holds type " + std::to_string(type) + ", expected a matrix (14)");
    const std::size_t total = declared + 8;
    if (total > limits_.max_inflated_bytes)
      fail(at, "compressed element declares " + std::to_string(total) + " bytes, more than the limit of " +
                   std::to_string(limits_.max_inflated_bytes));
    if (total > n * kMaxDeflateRatio + 64)
      fail(at, "corrupt compressed element: it declares " + std::to_string(total) + " bytes, more than " +
                   std::to_string(n) + " compressed bytes can hold");
    std::vector<std::uint8_t> buf(total);
    std::memcpy(buf.data(), head, 8);
    z.next_out = buf.data() + 8;
    z.avail_out = uInt(total - 8);
    while (rc == Z_OK && z.avail_out > 0) rc = inflate(&z, Z_NO_FLUSH);
    if (rc == Z_OK) {  // every declared byte is out: the stream must end exactly here
      std::uint8_t extra;
      z.next_out = &extra;
      z.avail_out = 1;
      rc = inflate(&z, Z_FINISH);
      if (z.avail_out == 0) fail(at, "corrupt compressed element: it inflates to more than its tag declares");
    } else if (rc == Z_STREAM_END && z.avail_out != 0) {
      fail(at, "corrupt compressed element: it inflates to " + std::to_string(z.total_out) + " of the " +
                   std::to_string(total) + " bytes its tag declares");
    }
    if (rc != Z_STREAM_END)
      fail(at, "truncated or corrupt compressed element (zlib: " +
                   std::string(z.msg ? z.msg : rc == Z_BUF_ERROR ? "data ends early" : "error " + std::to_string(rc)) +
                   ")");
    if (z.avail_in != 0)
      fail(at + n - z.avail_in, std::to_string(z.avail_in) + " bytes after the end of the compressed stream");
    // Parse the inflated matrix with offsets relative to it.
    const std::uint8_t* saved_data = data_;
    const std::size_t saved_size = size_;
    data_ = buf.data();
    size_ = buf.size();
    context_ = "compressed element at byte " + std::to_string(at) + ", inflated ";
    MatArray m = matrix(tag(0), 0);
    data_ = saved_data;
    size_ = saved_size;
    context_.clear();
    return m;
  }

  MatArray matrix(const Tag& t, int depth) {
    if (t.type != miMATRIX) fail(t.data - 8, "element type " + std::to_string(t.type) + ", expected a matrix (14)");
    if (depth > limits_.max_depth)
      fail(t.data, "arrays nested deeper than " + std::to_string(limits_.max_depth) + " levels");
    if (++arrays_ > limits_.max_arrays)
      fail(t.data, "more than " + std::to_string(limits_.max_arrays) + " arrays in the file");
    MatArray m;
    if (t.size == 0) {  // an empty array (e.g. an unset struct field)
      m.dims = {0, 0};
      return m;
    }
    const std::size_t end = t.data + t.size;
    const Tag flags = expect(t.data, end, miUINT32, "array flags");
    if (flags.size != 8) fail(flags.data, "array flags of " + std::to_string(flags.size) + " bytes (expected 8)");
    const std::uint32_t f = le32(data_ + flags.data);
    m.class_id = int(f & 0xff);
    m.complex = (f & 0x0800) != 0;

    const Tag dims = expect(flags.next, end, miINT32, "dimensions");
    if (dims.size % 4 != 0 || dims.size < 8 || dims.size > 32 * 4)
      fail(dims.data, "dimensions of " + std::to_string(dims.size) + " bytes (2 to 32 int32 expected)");
    std::size_t count = 1;
    for (std::size_t i = 0; i < dims.size / 4; ++i) {
      std::int32_t d;
      std::memcpy(&d, data_ + dims.data + 4 * i, 4);
      if (d < 0) fail(dims.data + 4 * i, "negative dimension " + std::to_string(d));
      m.dims.push_back(d);
      // Only the product is bounded here; each class checks its elements against its bytes.
      if (d != 0 && count > (std::size_t(1) << 62) / std::size_t(d))
        fail(dims.data + 4 * i, "dimension " + std::to_string(d) + " makes more than 2^62 elements");
      count *= std::size_t(d);
    }
    const Tag name = expect(dims.next, end, miINT8, "array name");
    m.name.assign(reinterpret_cast<const char*>(data_ + name.data), name.size);
    std::size_t pos = name.next;

    if (m.class_id >= kFirstNumeric && m.class_id <= kLastNumeric) {
      m.kind = MatArray::Kind::numeric;
      m.real = numbers(pos, end, count, "real part", &pos);
      if (m.complex) numbers(pos, end, count, "imaginary part", &pos);
    } else if (m.class_id == kCell) {
      m.kind = MatArray::Kind::cell;
      if (count > (end - pos) / 8)
        fail(pos, std::to_string(count) + " cells cannot fit in the " + std::to_string(end - pos) + " bytes left");
      if (count > limits_.max_arrays - arrays_)
        fail(pos, std::to_string(count) + " cells, more than the " + std::to_string(limits_.max_arrays) +
                      " arrays a file may hold");
      m.cells.reserve(count);
      for (std::size_t i = 0; i < count; ++i) {
        const Tag c = expect(pos, end, miMATRIX, "cell");
        m.cells.push_back(matrix(c, depth + 1));
        pos = c.next;
      }
    } else if (m.class_id == kStruct) {
      m.kind = MatArray::Kind::structure;
      const Tag len = expect(pos, end, miINT32, "field name length");
      if (len.size != 4) fail(len.data, "field name length of " + std::to_string(len.size) + " bytes (expected 4)");
      std::int32_t L;
      std::memcpy(&L, data_ + len.data, 4);
      if (L < 1 || L > 4096) fail(len.data, "field name length " + std::to_string(L) + " (1 to 4096 expected)");
      const Tag names = expect(len.next, end, miINT8, "field names");
      if (names.size % std::size_t(L) != 0)
        fail(names.data, std::to_string(names.size) + " bytes of field names are not a multiple of " +
                             std::to_string(L));
      for (std::size_t k = 0; k < names.size / std::size_t(L); ++k) {
        const char* s = reinterpret_cast<const char*>(data_ + names.data + k * std::size_t(L));
        m.fields.emplace_back(s, strnlen(s, std::size_t(L)));
      }
      pos = names.next;
      const std::size_t nf = m.fields.size();
      if (nf != 0 && count > (end - pos) / 8 / nf)
        fail(pos, std::to_string(count) + " struct elements of " + std::to_string(nf) +
                      " fields cannot fit in the " + std::to_string(end - pos) + " bytes left");
      if (count * nf > limits_.max_arrays - arrays_)
        fail(pos, std::to_string(count * nf) + " struct fields, more than the " +
                      std::to_string(limits_.max_arrays) + " arrays a file may hold");
      m.field_values.reserve(count * nf);
      for (std::size_t i = 0; i < count * nf; ++i) {
        const Tag v = expect(pos, end, miMATRIX, "struct field");
        m.field_values.push_back(matrix(v, depth + 1));
        pos = v.next;
      }
    }  // other classes (char, sparse, objects, functions) are skipped by their size
    return m;
  }

  std::vector<double> numbers(std::size_t pos, std::size_t end, std::size_t count, const char* what,
                              std::size_t* next) {
    if (pos >= end) fail(pos, std::string("the matrix ends before its ") + what);
    const Tag t = tag(pos);
    const std::size_t bytes = numeric_size(t.type);
    if (bytes == 0) fail(pos, std::string(what) + " has element type " + std::to_string(t.type) + ", not a number type");
    if (t.data + t.size > end) fail(pos, std::string(what) + " runs past the end of its matrix");
    if (t.size % bytes != 0 || t.size / bytes != count)
      fail(pos, std::string(what) + " holds " + std::to_string(t.size / bytes) + " values, the dimensions say " +
                    std::to_string(count));
    if (count > limits_.max_values - values_)
      fail(pos, "more than " + std::to_string(limits_.max_values) + " numbers in the file");
    values_ += count;
    std::vector<double> v(count);
    for (std::size_t i = 0; i < count; ++i) v[i] = numeric_value(t.type, data_ + t.data + i * bytes);
    *next = t.next;
    return v;
  }

  const std::string& what_;
  Mat5Limits limits_;
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  std::string context_;
  std::size_t arrays_ = 0, values_ = 0;  // counted against the limits over the whole file
};

}  // namespace

std::vector<MatArray> parse_mat5(const std::uint8_t* data, std::size_t size, const std::string& what,
                                 const Mat5Limits& limits) {
  return Parser(what, limits).file(data, size);
}

std::vector<MatArray> read_mat5(const std::filesystem::path& file, const Mat5Limits& limits) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InvalidInput(name + ": no such file (MAT-file expected)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(name + ": cannot open for reading");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InvalidInput(name + ": cannot read its size: " + ec.message());
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
    throw InvalidInput(name + ": cannot read " + std::to_string(size) + " bytes");
  return parse_mat5(bytes.data(), bytes.size(), name, limits);
}

}  // namespace perspecta::learning
