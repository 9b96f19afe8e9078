#include "perspecta/mcap/writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "perspecta/mcap/compression.hpp"
#include "perspecta/mcap/crc32.hpp"
#include "perspecta/mcap/record_codec.hpp"

namespace perspecta::mcap {

Writer::Writer(const std::string& path, const Header& header, WriterOptions options)
    : path_(path), options_(std::move(options)), data_crc_(kCrc32Init) {
  if (!is_supported_compression(options_.compression)) {
    throw std::invalid_argument("mcap writer: unknown compression '" + options_.compression +
                                "' (expected '', 'lz4' or 'zstd')");
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("mcap writer: cannot create " + path + ": " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  if (options_.use_chunks && !options_.compression.empty()) compressor_ = std::make_unique<Compressor>(options_.compression);
  write(Bytes(kMagic, kMagic + 8));
  write_record(header);
}

Writer::~Writer() {
  if (!closed_) {
    try {
      close();
    } catch (...) {
    }
  }
  if (file_) std::fclose(file_);
}

void Writer::write(const Bytes& bytes) { write(bytes.data(), bytes.size()); }

void Writer::write(const std::uint8_t* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size) {
    throw std::runtime_error("mcap writer: write to " + path_ + " failed: " + std::strerror(errno));
  }
  data_crc_ = crc32_update(data_crc_, data, size);
  position_ += size;
}

void Writer::write_record(const Record& record, std::uint64_t* length) {
  scratch_.clear();
  const std::uint64_t n = append_record(scratch_, record, options_.pad_records);
  if (length) *length = n;
  write(scratch_);
}

void Writer::put(const Record& record) {
  if (options_.use_chunks) {
    scratch_.clear();
    append_record(scratch_, record);  // records inside chunks are never padded (as the suite's files)
    chunk_.insert(chunk_.end(), scratch_.begin(), scratch_.end());
  } else {
    write_record(record);
  }
}

void Writer::add_schema(const Schema& schema) {
  if (schema.id == 0) throw std::invalid_argument("mcap writer: schema id 0 is reserved");
  if (!schemas_.count(schema.id)) schema_order_.push_back(schema.id);
  schemas_[schema.id] = schema;
}

void Writer::add_channel(const Channel& channel) {
  if (channel.schema_id != 0 && !schemas_.count(channel.schema_id)) {
    throw std::invalid_argument("mcap writer: channel '" + channel.topic + "' refers to unknown schema id " +
                                std::to_string(channel.schema_id));
  }
  if (!channels_.count(channel.id)) channel_order_.push_back(channel.id);
  channels_[channel.id] = channel;
}

void Writer::add_message(const Message& m) {
  add_message(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
}

void Writer::add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                         std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  add_message(channel_id, sequence, log_time, publish_time, size,
              [data, size](std::uint8_t* out) { if (size > 0) std::memcpy(out, data, size); });
}

void Writer::add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                         std::uint64_t publish_time, std::size_t size, const std::function<void(std::uint8_t*)>& fill) {
  const auto channel = channels_.find(channel_id);
  if (channel == channels_.end()) {
    throw std::invalid_argument("mcap writer: message on unknown channel id " + std::to_string(channel_id));
  }
  if (!written_channels_.count(channel_id)) {
    const std::uint16_t schema_id = channel->second.schema_id;
    if (schema_id != 0 && !written_schemas_.count(schema_id)) {
      put(schemas_.at(schema_id));
      written_schemas_.insert(schema_id);
    }
    put(channel->second);
    written_channels_.insert(channel_id);
    if (options_.use_chunks && options_.use_message_index && !chunk_message_index_.count(channel_id)) {
      chunk_index_order_.push_back(channel_id);
      chunk_message_index_[channel_id].channel_id = channel_id;
    }
  }
  // The message record, encoded straight into the chunk (or the file): `fill` writes the data
  // in place. A fill that throws leaves the chunk as it was.
  Bytes::size_type start = 0;
  std::uint8_t* p = nullptr;
  if (options_.use_chunks) {
    start = chunk_.size();
    chunk_.resize(start + kRecordPrefix + 22 + size);  // not zeroed: written below
    p = chunk_.data() + start;
  } else {
    scratch_.resize(kRecordPrefix + 22 + size);
    p = scratch_.data();
  }
  auto le = [&p](std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  };
  le(static_cast<std::uint8_t>(Opcode::Message), 1);
  le(22 + size, 8);
  le(channel_id, 2);
  le(sequence, 4);
  le(log_time, 8);
  le(publish_time, 8);
  try {
    fill(p);
  } catch (...) {
    if (options_.use_chunks) chunk_.resize(start);
    throw;
  }
  // Statistics and chunk times: min / max over log times.
  if (!any_message_ || log_time < statistics_.message_start_time) statistics_.message_start_time = log_time;
  if (!any_message_ || log_time > statistics_.message_end_time) statistics_.message_end_time = log_time;
  any_message_ = true;
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];
  if (options_.use_chunks) {
    if (!chunk_has_message_ || log_time < chunk_start_time_) chunk_start_time_ = log_time;
    if (!chunk_has_message_ || log_time > chunk_end_time_) chunk_end_time_ = log_time;
    chunk_has_message_ = true;
    if (options_.use_message_index) {
      auto& index = chunk_message_index_[channel_id];
      if (index.records.empty() && std::find(chunk_index_order_.begin(), chunk_index_order_.end(), channel_id) ==
                                       chunk_index_order_.end()) {
        chunk_index_order_.push_back(channel_id);
      }
      index.channel_id = channel_id;
      index.records.emplace_back(log_time, start);
    }
  }
  if (!options_.use_chunks) {
    write(scratch_);
  } else if (chunk_.size() > options_.chunk_size) {
    flush_chunk();
  }
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  // The chunk's records are written straight from chunk_ (or from the compressed copy), after a
  // record prefix encoded with no records and patched for them: no copy of megabytes.
  Chunk chunk;
  chunk.message_start_time = chunk_has_message_ ? chunk_start_time_ : 0;
  chunk.message_end_time = chunk_has_message_ ? chunk_end_time_ : 0;
  chunk.uncompressed_size = chunk_.size();
  chunk.uncompressed_crc = crc32(chunk_.data(), chunk_.size());
  chunk.compression = options_.compression;
  Compressor::Output records{chunk_.data(), chunk_.size()};
  if (compressor_) records = compressor_->compress(chunk_.data(), chunk_.size());
  const std::uint64_t chunk_start = position_;
  std::uint64_t chunk_length = 0;
  ChunkIndex index;
  index.message_start_time = chunk.message_start_time;
  index.message_end_time = chunk.message_end_time;
  index.compression = chunk.compression;
  index.compressed_size = records.size;
  index.uncompressed_size = chunk.uncompressed_size;
  scratch_.clear();
  append_record(scratch_, chunk);  // chunks are never padded
  auto patch_u64 = [this](std::size_t at, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) scratch_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  patch_u64(1, scratch_.size() - kRecordPrefix + records.size);  // the record's length
  patch_u64(scratch_.size() - 8, records.size);                  // the records' byte count
  write(scratch_);
  write(records.data, records.size);
  chunk_length = scratch_.size() + records.size;
  index.chunk_start_offset = chunk_start;
  index.chunk_length = chunk_length;
  if (options_.use_message_index) {
    for (const std::uint16_t id : chunk_index_order_) {
      index.message_index_offsets[id] = position_;
      std::uint64_t n = 0;
      write_record(chunk_message_index_[id], &n);
      index.message_index_length += n;
    }
  }
  if (options_.use_chunk_index) chunk_indexes_.push_back(std::move(index));
  ++statistics_.chunk_count;
  chunk_.clear();
  chunk_index_order_.clear();
  chunk_message_index_.clear();
  chunk_has_message_ = false;
}

void Writer::add_attachment(const Attachment& a) {
  const std::uint64_t offset = position_;
  std::uint64_t length = 0;
  write_record(a, &length);
  ++statistics_.attachment_count;
  if (options_.use_attachment_index) {
    attachment_indexes_.push_back({offset, length, a.log_time, a.create_time, a.data.size(), a.name, a.media_type});
  }
}

void Writer::add_metadata(const Metadata& m) {
  const std::uint64_t offset = position_;
  std::uint64_t length = 0;
  write_record(m, &length);
  ++statistics_.metadata_count;
  if (options_.use_metadata_index) metadata_indexes_.push_back({offset, length, m.name});
}

void Writer::write_summary() {
  const std::uint64_t summary_start = position_;
  std::vector<SummaryOffset> offsets;
  // Writes one group of summary records and remembers where it went.
  auto group = [&](Opcode opcode, auto&& write_records) {
    const std::uint64_t start = position_;
    write_records();
    if (position_ != start) offsets.push_back({static_cast<std::uint8_t>(opcode), start, position_ - start});
  };
  if (options_.repeat_schemas) {
    group(Opcode::Schema, [&] { for (auto id : schema_order_) write_record(schemas_.at(id)); });
  }
  if (options_.repeat_channels) {
    group(Opcode::Channel, [&] { for (auto id : channel_order_) write_record(channels_.at(id)); });
  }
  if (options_.use_statistics) {
    statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
    statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
    group(Opcode::Statistics, [&] { write_record(statistics_); });
  }
  group(Opcode::MetadataIndex, [&] { for (const auto& r : metadata_indexes_) write_record(r); });
  group(Opcode::AttachmentIndex, [&] { for (const auto& r : attachment_indexes_) write_record(r); });
  group(Opcode::ChunkIndex, [&] { for (const auto& r : chunk_indexes_) write_record(r); });
  const bool has_summary = position_ != summary_start;
  std::uint64_t summary_offset_start = 0;
  if (options_.use_summary_offsets && !offsets.empty()) {
    summary_offset_start = position_;
    for (const auto& o : offsets) write_record(o);
  }
  // The summary CRC covers the summary section and the footer up to its CRC field; data_crc_
  // was restarted after DataEnd, so it holds exactly that once the footer prefix is added.
  Footer footer{has_summary ? summary_start : 0, summary_offset_start, 0};
  scratch_.clear();
  append_record(scratch_, footer);
  std::uint32_t crc = crc32_update(data_crc_, scratch_.data(), scratch_.size() - 4);
  footer.summary_crc = crc32_final(crc);
  write_record(footer);
  write(Bytes(kMagic, kMagic + 8));
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  const std::uint32_t data_crc = crc32_final(data_crc_);
  write_record(DataEnd{data_crc});
  data_crc_ = kCrc32Init;  // from here on: the summary CRC
  write_summary();
  if (std::fflush(file_) != 0) throw std::runtime_error("mcap writer: flush of " + path_ + " failed");
}

}  // namespace perspecta::mcap
