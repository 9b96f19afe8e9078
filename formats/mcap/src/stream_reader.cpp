#include "perspecta/mcap/stream_reader.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "byte_io.hpp"
#include "perspecta/mcap/compression.hpp"
#include "perspecta/mcap/crc32.hpp"
#include "perspecta/mcap/record_codec.hpp"

namespace perspecta::mcap {

// Random-access bytes: a file or a memory buffer.
class StreamReader::Source {
 public:
  Source(const std::string& path) : file_(std::fopen(path.c_str(), "rb")) {
    if (!file_) throw McapError(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    fstat(fileno(file_), &st);
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  Source(const std::uint8_t* data, std::size_t size) : memory_(data), size_(size) {}
  ~Source() {
    if (file_) std::fclose(file_);
  }
  std::uint64_t size() const { return size_; }
  // Reads exactly n bytes at offset (the caller checked the bounds).
  bool read(std::uint64_t offset, std::uint64_t n, std::uint8_t* out) {
    if (memory_) {
      std::memcpy(out, memory_ + offset, n);
      return true;
    }
    if (offset != file_pos_ && fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) return false;
    const bool ok = std::fread(out, 1, n, file_) == n;
    file_pos_ = ok ? offset + n : ~std::uint64_t{0};
    return ok;
  }

 private:
  std::FILE* file_ = nullptr;
  const std::uint8_t* memory_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t file_pos_ = 0;
};

StreamReader::StreamReader(const std::string& path, ReadOptions options)
    : source_(std::make_unique<Source>(path)), name_(path), options_(options),
      data_crc_(kCrc32Init), summary_crc_(kCrc32Init) {}

StreamReader::StreamReader(const std::uint8_t* data, std::size_t size, std::string name, ReadOptions options)
    : source_(std::make_unique<Source>(data, size)), name_(std::move(name)), options_(options),
      data_crc_(kCrc32Init), summary_crc_(kCrc32Init) {}

StreamReader::~StreamReader() = default;

std::uint64_t StreamReader::file_size() const { return source_->size(); }

void StreamReader::fail(std::uint64_t offset, const std::string& what) const {
  throw McapError(name_, offset, what);
}

std::optional<StreamRecord> StreamReader::next() {
  if (done_) return std::nullopt;
  try {
    return next_unchecked();
  } catch (const McapError& e) {
    done_ = true;
    chunk_records_.clear();
    if (!options_.recover) throw;
    damage_ = e;
    return std::nullopt;
  }
}

namespace {

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

}  // namespace

std::optional<StreamRecord> StreamReader::next_in_chunk() {
  const std::size_t inner = chunk_pos_;
  const std::size_t remain = chunk_records_.size() - inner;
  if (remain < kRecordPrefix) {
    fail(chunk_offset_, "Chunk: record at byte " + std::to_string(inner) +
                            " of its records has a truncated header (" + std::to_string(remain) + " bytes left)");
  }
  const std::uint8_t opcode = chunk_records_[inner];
  const std::uint64_t length = detail::load_u64(&chunk_records_[inner + 1]);
  if (length > remain - kRecordPrefix) {
    fail(chunk_offset_, std::string("Chunk: ") + opcode_name(opcode) + " record at byte " + std::to_string(inner) +
                            " of its records has length " + std::to_string(length) +
                            ", past the chunk's end (" + std::to_string(remain - kRecordPrefix) + " bytes left)");
  }
  StreamRecord out;
  out.offset = chunk_offset_;
  out.in_chunk = true;
  try {
    out.record = decode_record(opcode, &chunk_records_[inner + kRecordPrefix], length);
  } catch (const std::runtime_error& e) {
    fail(chunk_offset_, std::string("Chunk: ") + opcode_name(opcode) + " record at byte " +
                            std::to_string(inner) + " of its records: " + e.what());
  }
  chunk_pos_ = inner + kRecordPrefix + length;
  if (chunk_pos_ == chunk_records_.size()) {
    chunk_records_.clear();
    chunk_records_.shrink_to_fit();
    chunk_pos_ = 0;
  }
  if (const auto* s = std::get_if<Schema>(&out.record)) schemas_[s->id] = *s;
  if (const auto* c = std::get_if<Channel>(&out.record)) channels_[c->id] = *c;
  return out;
}

void StreamReader::open_chunk(const Chunk& chunk, std::uint64_t offset) {
  if (!is_supported_compression(chunk.compression)) {
    fail(offset, "Chunk: unknown compression '" + chunk.compression + "' (expected '', 'lz4' or 'zstd')");
  }
  if (chunk.uncompressed_size > options_.max_record_size) {
    fail(offset, "Chunk: uncompressed size " + std::to_string(chunk.uncompressed_size) +
                     " exceeds the reader's limit of " + std::to_string(options_.max_record_size) + " bytes");
  }
  try {
    chunk_records_ = decompress(chunk.compression, chunk.records.data(), chunk.records.size(),
                                chunk.uncompressed_size);
  } catch (const std::exception& e) {
    fail(offset, std::string("Chunk: ") + e.what());
  }
  if (options_.validate_crcs && chunk.uncompressed_crc != 0) {
    const std::uint32_t computed = crc32(chunk_records_.data(), chunk_records_.size());
    if (computed != chunk.uncompressed_crc) {
      fail(offset, "Chunk: CRC mismatch (stored " + hex32(chunk.uncompressed_crc) + ", computed " +
                       hex32(computed) + ")");
    }
  }
  chunk_pos_ = 0;
  chunk_offset_ = offset;
}

std::optional<StreamRecord> StreamReader::next_unchecked() {
  while (true) {
    if (!chunk_records_.empty()) return next_in_chunk();
    const std::uint64_t size = source_->size();
    if (!started_) {
      std::uint8_t magic[8] = {};
      if (size < 8 || !source_->read(0, 8, magic) || std::memcmp(magic, kMagic, 8) != 0) {
        fail(0, "bad magic: not an MCAP file (expected 89 4D 43 41 50 30 0D 0A)");
      }
      data_crc_ = crc32_update(data_crc_, magic, 8);
      started_ = true;
      pos_ = 8;
    }
    if (seen_footer_) {
      std::uint8_t magic[8] = {};
      if (size - pos_ < 8 || !source_->read(pos_, 8, magic) || std::memcmp(magic, kMagic, 8) != 0) {
        fail(pos_, "bad magic after the Footer (expected 89 4D 43 41 50 30 0D 0A)");
      }
      done_ = true;
      return std::nullopt;
    }
    if (pos_ == size) fail(pos_, "file ends without a Footer record (truncated)");
    if (size - pos_ < kRecordPrefix) {
      fail(pos_, "truncated record header: " + std::to_string(size - pos_) + " bytes left, 9 needed");
    }
    std::uint8_t prefix[kRecordPrefix];
    if (!source_->read(pos_, kRecordPrefix, prefix)) fail(pos_, "read error");
    const std::uint8_t opcode = prefix[0];
    const std::uint64_t length = detail::load_u64(prefix + 1);
    const std::uint64_t left = size - pos_ - kRecordPrefix;
    if (length > left) {
      fail(pos_, std::string(opcode_name(opcode)) + " record of length " + std::to_string(length) +
                     " runs past the end of the file (" + std::to_string(left) + " bytes left)");
    }
    if (length > options_.max_record_size) {
      fail(pos_, std::string(opcode_name(opcode)) + " record of length " + std::to_string(length) +
                     " exceeds the reader's limit of " + std::to_string(options_.max_record_size) + " bytes");
    }
    body_.resize(length);
    if (length > 0 && !source_->read(pos_ + kRecordPrefix, length, body_.data())) fail(pos_, "read error");
    const auto op = static_cast<Opcode>(opcode);
    if (!seen_header_ && op != Opcode::Header) {
      fail(pos_, std::string("first record is a ") + opcode_name(opcode) + ", expected a Header");
    }
    if (!seen_data_end_ && op != Opcode::DataEnd) {
      data_crc_ = crc32_update(data_crc_, prefix, kRecordPrefix);
      data_crc_ = crc32_update(data_crc_, body_.data(), body_.size());
    } else if (seen_data_end_) {
      summary_crc_ = crc32_update(summary_crc_, prefix, kRecordPrefix);
      // The Footer's own CRC field is not part of the summary CRC.
      summary_crc_ = crc32_update(summary_crc_, body_.data(), op == Opcode::Footer ? std::min<std::size_t>(16, body_.size()) : body_.size());
    }
    StreamRecord out;
    out.offset = pos_;
    try {
      out.record = decode_record(opcode, body_.data(), body_.size());
    } catch (const std::runtime_error& e) {
      fail(pos_, std::string(opcode_name(opcode)) + " record: " + e.what());
    }
    const std::uint64_t record_at = pos_;
    pos_ += kRecordPrefix + length;
    switch (op) {
      case Opcode::Header:
        if (seen_header_) fail(record_at, "a second Header record");
        seen_header_ = true;
        break;
      case Opcode::Chunk:
        open_chunk(std::get<Chunk>(out.record), record_at);
        continue;  // its records are yielded instead of it
      case Opcode::DataEnd: {
        const std::uint32_t stored = std::get<DataEnd>(out.record).data_section_crc;
        const std::uint32_t computed = crc32_final(data_crc_);
        if (options_.validate_crcs && stored != 0 && stored != computed) {
          fail(record_at, "DataEnd: data section CRC mismatch (stored " + hex32(stored) + ", computed " +
                              hex32(computed) + ")");
        }
        seen_data_end_ = true;
        data_end_end_ = pos_;
        break;
      }
      case Opcode::Footer: {
        const Footer& f = std::get<Footer>(out.record);
        const std::uint32_t computed = crc32_final(summary_crc_);
        // The running CRC starts after DataEnd, where the summary starts when there is one.
        const bool comparable = seen_data_end_ && (f.summary_start == 0 || f.summary_start == data_end_end_);
        if (options_.validate_crcs && f.summary_crc != 0 && comparable && f.summary_crc != computed) {
          fail(record_at, "Footer: summary CRC mismatch (stored " + hex32(f.summary_crc) + ", computed " +
                              hex32(computed) + ")");
        }
        seen_footer_ = true;
        break;
      }
      case Opcode::Schema: {
        const auto& s = std::get<Schema>(out.record);
        schemas_[s.id] = s;
        break;
      }
      case Opcode::Channel: {
        const auto& c = std::get<Channel>(out.record);
        channels_[c.id] = c;
        break;
      }
      default:
        break;
    }
    return out;
  }
}

std::size_t count_records(const std::uint8_t* data, std::size_t size) {
  StreamReader reader(data, size, "<buffer>");
  std::size_t n = 0;
  while (reader.next()) ++n;
  return n;
}

}  // namespace perspecta::mcap
