#include "perspecta/mcap/summary_reader.hpp"

#include <cstring>
#include <fstream>

#include "byte_io.hpp"
#include "perspecta/mcap/crc32.hpp"
#include "perspecta/mcap/error.hpp"
#include "perspecta/mcap/record_codec.hpp"

namespace perspecta::mcap {
namespace {

constexpr std::uint64_t kFooterRecord = kRecordPrefix + 20;

Bytes read_range(std::ifstream& in, const std::string& path, std::uint64_t offset, std::uint64_t n) {
  Bytes out(n);
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n))) {
    throw McapError(path, offset, "read error");
  }
  return out;
}

}  // namespace

std::optional<Summary> read_summary(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw McapError(path, 0, "cannot open");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  if (size < 8 || std::memcmp(read_range(in, path, 0, 8).data(), kMagic, 8) != 0) {
    throw McapError(path, 0, "bad magic: not an MCAP file (expected 89 4D 43 41 50 30 0D 0A)");
  }
  if (size < 8 + kFooterRecord + 8) throw McapError(path, 0, "file of " + std::to_string(size) + " bytes is too short for an MCAP file");
  const std::uint64_t footer_at = size - 8 - kFooterRecord;
  const Bytes tail = read_range(in, path, footer_at, kFooterRecord + 8);
  if (std::memcmp(tail.data() + kFooterRecord, kMagic, 8) != 0) {
    throw McapError(path, size - 8, "bad magic at the end of the file (truncated or not an MCAP file)");
  }
  if (tail[0] != static_cast<std::uint8_t>(Opcode::Footer) || detail::load_u64(tail.data() + 1) != 20) {
    throw McapError(path, footer_at, "no Footer record before the closing magic");
  }
  Summary summary;
  summary.footer = std::get<Footer>(decode_record(tail[0], tail.data() + kRecordPrefix, 20));
  const Footer& f = summary.footer;
  if (f.summary_start == 0) return std::nullopt;
  if (f.summary_start < 8 || f.summary_start > footer_at) {
    throw McapError(path, footer_at, "Footer: summary_start " + std::to_string(f.summary_start) + " is outside the file");
  }
  const Bytes section = read_range(in, path, f.summary_start, footer_at - f.summary_start);
  if (f.summary_crc != 0) {
    std::uint32_t crc = crc32_update(kCrc32Init, section.data(), section.size());
    crc = crc32_final(crc32_update(crc, tail.data(), kRecordPrefix + 16));
    if (crc != f.summary_crc) throw McapError(path, footer_at, "Footer: summary CRC mismatch");
  }
  std::size_t pos = 0;
  while (pos < section.size()) {
    const std::uint64_t at = f.summary_start + pos;
    if (section.size() - pos < kRecordPrefix) throw McapError(path, at, "truncated summary record header");
    const std::uint8_t opcode = section[pos];
    const std::uint64_t length = detail::load_u64(&section[pos + 1]);
    if (length > section.size() - pos - kRecordPrefix) {
      throw McapError(path, at, std::string(opcode_name(opcode)) + " record runs past the summary section");
    }
    Record r;
    try {
      r = decode_record(opcode, &section[pos + kRecordPrefix], length);
    } catch (const std::runtime_error& e) {
      throw McapError(path, at, std::string(opcode_name(opcode)) + " record: " + e.what());
    }
    if (auto* s = std::get_if<Schema>(&r)) summary.schemas[s->id] = std::move(*s);
    else if (auto* c = std::get_if<Channel>(&r)) summary.channels[c->id] = std::move(*c);
    else if (auto* st = std::get_if<Statistics>(&r)) summary.statistics = std::move(*st);
    else if (auto* ci = std::get_if<ChunkIndex>(&r)) summary.chunk_indexes.push_back(std::move(*ci));
    else if (auto* ai = std::get_if<AttachmentIndex>(&r)) summary.attachment_indexes.push_back(std::move(*ai));
    else if (auto* mi = std::get_if<MetadataIndex>(&r)) summary.metadata_indexes.push_back(std::move(*mi));
    pos += kRecordPrefix + length;
  }
  return summary;
}

}  // namespace perspecta::mcap
