#include "perspecta/mcap/record_codec.hpp"

#include <type_traits>

#include "byte_io.hpp"
#include "perspecta/mcap/crc32.hpp"

namespace perspecta::mcap {
namespace {

using detail::ByteReader;
using detail::ByteWriter;

template <class>
inline constexpr bool always_false = false;

void encode_body(ByteWriter& w, const Record& record) {
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Header>) {
          w.str(r.profile);
          w.str(r.library);
        } else if constexpr (std::is_same_v<T, Footer>) {
          w.u64(r.summary_start);
          w.u64(r.summary_offset_start);
          w.u32(r.summary_crc);
        } else if constexpr (std::is_same_v<T, Schema>) {
          w.u16(r.id);
          w.str(r.name);
          w.str(r.encoding);
          w.u32(static_cast<std::uint32_t>(r.data.size()));
          w.raw(r.data.data(), r.data.size());
        } else if constexpr (std::is_same_v<T, Channel>) {
          w.u16(r.id);
          w.u16(r.schema_id);
          w.str(r.topic);
          w.str(r.message_encoding);
          w.string_map(r.metadata);
        } else if constexpr (std::is_same_v<T, Message>) {
          w.u16(r.channel_id);
          w.u32(r.sequence);
          w.u64(r.log_time);
          w.u64(r.publish_time);
          w.raw(r.data.data(), r.data.size());
        } else if constexpr (std::is_same_v<T, Chunk>) {
          w.u64(r.message_start_time);
          w.u64(r.message_end_time);
          w.u64(r.uncompressed_size);
          w.u32(r.uncompressed_crc);
          w.str(r.compression);
          w.u64(r.records.size());
          w.raw(r.records.data(), r.records.size());
        } else if constexpr (std::is_same_v<T, MessageIndex>) {
          w.u16(r.channel_id);
          w.u32(static_cast<std::uint32_t>(r.records.size() * 16));
          for (const auto& [time, offset] : r.records) {
            w.u64(time);
            w.u64(offset);
          }
        } else if constexpr (std::is_same_v<T, ChunkIndex>) {
          w.u64(r.message_start_time);
          w.u64(r.message_end_time);
          w.u64(r.chunk_start_offset);
          w.u64(r.chunk_length);
          w.u16_u64_map(r.message_index_offsets);
          w.u64(r.message_index_length);
          w.str(r.compression);
          w.u64(r.compressed_size);
          w.u64(r.uncompressed_size);
        } else if constexpr (std::is_same_v<T, Attachment>) {
          const std::size_t crc_from = w.size();
          w.u64(r.log_time);
          w.u64(r.create_time);
          w.str(r.name);
          w.str(r.media_type);
          w.u64(r.data.size());
          w.raw(r.data.data(), r.data.size());
          w.u32(w.crc_since(crc_from));  // always checksummed, whatever r.crc holds
        } else if constexpr (std::is_same_v<T, AttachmentIndex>) {
          w.u64(r.offset);
          w.u64(r.length);
          w.u64(r.log_time);
          w.u64(r.create_time);
          w.u64(r.data_size);
          w.str(r.name);
          w.str(r.media_type);
        } else if constexpr (std::is_same_v<T, Statistics>) {
          w.u64(r.message_count);
          w.u16(r.schema_count);
          w.u32(r.channel_count);
          w.u32(r.attachment_count);
          w.u32(r.metadata_count);
          w.u32(r.chunk_count);
          w.u64(r.message_start_time);
          w.u64(r.message_end_time);
          w.u16_u64_map(r.channel_message_counts);
        } else if constexpr (std::is_same_v<T, Metadata>) {
          w.str(r.name);
          w.string_map(r.metadata);
        } else if constexpr (std::is_same_v<T, MetadataIndex>) {
          w.u64(r.offset);
          w.u64(r.length);
          w.str(r.name);
        } else if constexpr (std::is_same_v<T, SummaryOffset>) {
          w.u8(r.group_opcode);
          w.u64(r.group_start);
          w.u64(r.group_length);
        } else if constexpr (std::is_same_v<T, DataEnd>) {
          w.u32(r.data_section_crc);
        } else if constexpr (std::is_same_v<T, UnknownRecord>) {
          w.raw(r.body.data(), r.body.size());
        } else {
          static_assert(always_false<T>, "record type without an encoder");
        }
      },
      record);
}

std::uint8_t opcode_of(const Record& record) {
  static constexpr Opcode kOpcodes[] = {
      Opcode::Header,     Opcode::Footer,          Opcode::Schema,     Opcode::Channel,
      Opcode::Message,    Opcode::Chunk,           Opcode::MessageIndex, Opcode::ChunkIndex,
      Opcode::Attachment, Opcode::AttachmentIndex, Opcode::Statistics, Opcode::Metadata,
      Opcode::MetadataIndex, Opcode::SummaryOffset, Opcode::DataEnd};
  if (const auto* u = std::get_if<UnknownRecord>(&record)) return u->opcode;
  return static_cast<std::uint8_t>(kOpcodes[record.index()]);
}

bool paddable(const Record& r) {
  return !(std::holds_alternative<Footer>(r) || std::holds_alternative<Message>(r) ||
           std::holds_alternative<Chunk>(r) || std::holds_alternative<DataEnd>(r) ||
           std::holds_alternative<UnknownRecord>(r));
}

}  // namespace

std::uint64_t append_record(Bytes& out, const Record& record, bool pad) {
  ByteWriter w(out);
  const std::size_t start = w.size();
  w.u8(opcode_of(record));
  w.u64(0);
  encode_body(w, record);
  if (pad && paddable(record)) {
    w.u8(0x01);
    w.u8(0xFF);
    w.u8(0xFF);
  }
  w.patch_u64(start + 1, w.size() - start - kRecordPrefix);
  return w.size() - start;
}

Record decode_record(std::uint8_t opcode, const std::uint8_t* body, std::size_t size) {
  ByteReader r(body, size);
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::Header: {
      Header h;
      h.profile = r.str("profile");
      h.library = r.str("library");
      return h;
    }
    case Opcode::Footer: {
      Footer f;
      f.summary_start = r.u64("summary_start");
      f.summary_offset_start = r.u64("summary_offset_start");
      f.summary_crc = r.u32("summary_crc");
      return f;
    }
    case Opcode::Schema: {
      Schema s;
      s.id = r.u16("id");
      s.name = r.str("name");
      s.encoding = r.str("encoding");
      s.data = r.bytes(r.u32("data"), "data");
      return s;
    }
    case Opcode::Channel: {
      Channel c;
      c.id = r.u16("id");
      c.schema_id = r.u16("schema_id");
      c.topic = r.str("topic");
      c.message_encoding = r.str("message_encoding");
      c.metadata = r.string_map("metadata");
      return c;
    }
    case Opcode::Message: {
      Message m;
      m.channel_id = r.u16("channel_id");
      m.sequence = r.u32("sequence");
      m.log_time = r.u64("log_time");
      m.publish_time = r.u64("publish_time");
      m.data.assign(r.cursor(), r.cursor() + r.remaining());
      return m;
    }
    case Opcode::Chunk: {
      Chunk c;
      c.message_start_time = r.u64("message_start_time");
      c.message_end_time = r.u64("message_end_time");
      c.uncompressed_size = r.u64("uncompressed_size");
      c.uncompressed_crc = r.u32("uncompressed_crc");
      c.compression = r.str("compression");
      c.records = r.bytes(r.u64("records"), "records");
      return c;
    }
    case Opcode::MessageIndex: {
      MessageIndex m;
      m.channel_id = r.u16("channel_id");
      const std::uint32_t n = r.u32("records");
      if (n % 16 != 0) throw std::runtime_error("field 'records' length " + std::to_string(n) + " is not a multiple of 16");
      ByteReader entries(r.cursor(), std::min<std::size_t>(n, r.remaining()));
      r.skip(n, "records");
      while (entries.remaining() > 0) {
        const std::uint64_t time = entries.u64("records");
        m.records.emplace_back(time, entries.u64("records"));
      }
      return m;
    }
    case Opcode::ChunkIndex: {
      ChunkIndex c;
      c.message_start_time = r.u64("message_start_time");
      c.message_end_time = r.u64("message_end_time");
      c.chunk_start_offset = r.u64("chunk_start_offset");
      c.chunk_length = r.u64("chunk_length");
      c.message_index_offsets = r.u16_u64_map("message_index_offsets");
      c.message_index_length = r.u64("message_index_length");
      c.compression = r.str("compression");
      c.compressed_size = r.u64("compressed_size");
      c.uncompressed_size = r.u64("uncompressed_size");
      return c;
    }
    case Opcode::Attachment: {
      Attachment a;
      a.log_time = r.u64("log_time");
      a.create_time = r.u64("create_time");
      a.name = r.str("name");
      a.media_type = r.str("media_type");
      a.data = r.bytes(r.u64("data"), "data");
      const std::size_t crc_end = r.position();
      a.crc = r.u32("crc");
      if (a.crc != 0 && crc32(body, crc_end) != a.crc) {
        throw std::runtime_error("attachment '" + a.name + "' CRC mismatch (stored " +
                                 std::to_string(a.crc) + ", computed " +
                                 std::to_string(crc32(body, crc_end)) + ")");
      }
      return a;
    }
    case Opcode::AttachmentIndex: {
      AttachmentIndex a;
      a.offset = r.u64("offset");
      a.length = r.u64("length");
      a.log_time = r.u64("log_time");
      a.create_time = r.u64("create_time");
      a.data_size = r.u64("data_size");
      a.name = r.str("name");
      a.media_type = r.str("media_type");
      return a;
    }
    case Opcode::Statistics: {
      Statistics s;
      s.message_count = r.u64("message_count");
      s.schema_count = r.u16("schema_count");
      s.channel_count = r.u32("channel_count");
      s.attachment_count = r.u32("attachment_count");
      s.metadata_count = r.u32("metadata_count");
      s.chunk_count = r.u32("chunk_count");
      s.message_start_time = r.u64("message_start_time");
      s.message_end_time = r.u64("message_end_time");
      s.channel_message_counts = r.u16_u64_map("channel_message_counts");
      return s;
    }
    case Opcode::Metadata: {
      Metadata m;
      m.name = r.str("name");
      m.metadata = r.string_map("metadata");
      return m;
    }
    case Opcode::MetadataIndex: {
      MetadataIndex m;
      m.offset = r.u64("offset");
      m.length = r.u64("length");
      m.name = r.str("name");
      return m;
    }
    case Opcode::SummaryOffset: {
      SummaryOffset s;
      s.group_opcode = r.u8("group_opcode");
      s.group_start = r.u64("group_start");
      s.group_length = r.u64("group_length");
      return s;
    }
    case Opcode::DataEnd: {
      DataEnd d;
      d.data_section_crc = r.u32("data_section_crc");
      return d;
    }
  }
  UnknownRecord u;
  u.opcode = opcode;
  u.body.assign(body, body + size);
  return u;
}

const char* opcode_name(std::uint8_t opcode) {
  static const char* const kNames[] = {"",           "Header",          "Footer",     "Schema",
                                       "Channel",    "Message",         "Chunk",      "MessageIndex",
                                       "ChunkIndex", "Attachment",      "AttachmentIndex",
                                       "Statistics", "Metadata",        "MetadataIndex",
                                       "SummaryOffset", "DataEnd"};
  if (opcode >= 1 && opcode <= 0x0F) return kNames[opcode];
  return "Unknown";
}

const char* record_name(const Record& record) { return opcode_name(opcode_of(record)); }

}  // namespace perspecta::mcap
