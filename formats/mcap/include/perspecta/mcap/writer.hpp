#pragma once
// Writes an MCAP file: magic, header, data section (optionally in compressed chunks with message
// indexes), DataEnd with the data section CRC, summary (repeated schemas and channels,
// statistics, metadata / attachment / chunk indexes, summary offsets), footer with the summary
// CRC, magic. The layout matches the MCAP conformance suite's reference files feature by
// feature, so the suite's expected record lists (offsets and CRCs included) apply to it.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

class Compressor;

struct WriterOptions {
  bool use_chunks = true;
  std::uint64_t chunk_size = 1024 * 1024;  // uncompressed bytes after which a chunk is closed
  std::string compression = "zstd";        // "", "lz4" or "zstd"
  bool use_message_index = true;
  bool use_statistics = true;
  bool repeat_schemas = true;
  bool repeat_channels = true;
  bool use_attachment_index = true;
  bool use_metadata_index = true;
  bool use_chunk_index = true;
  bool use_summary_offsets = true;
  bool pad_records = false;  // conformance "pad" variants: 3 reserved bytes after paddable records
};

class Writer {
 public:
  // Opens (truncates) `path` and writes magic and header. Throws std::runtime_error naming the
  // path when it cannot be created, std::invalid_argument for an unknown compression.
  Writer(const std::string& path, const Header& header, WriterOptions options = {});
  ~Writer();  // closes if close() was not called (errors are then lost: call close())
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Schemas and channels are written in front of their first message, and repeated in the
  // summary. Ids are the caller's; schema id 0 is reserved for "no schema".
  void add_schema(const Schema& schema);
  void add_channel(const Channel& channel);
  void add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  void add_message(const Message& message);
  // A message of `size` bytes that `fill` writes straight into the chunk (or the record): a
  // producer that encodes its message anyway (JSON, base64) writes it once, with no copy.
  // `fill` must write exactly `size` bytes at the pointer it is given; when it throws, the
  // message is not written (and the exception passes on).
  void add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, std::size_t size, const std::function<void(std::uint8_t*)>& fill);
  void add_attachment(const Attachment& attachment);
  void add_metadata(const Metadata& metadata);
  // Writes the last chunk, the summary and the footer; throws on a write error.
  void close();

  std::uint64_t bytes_written() const { return position_; }

 private:
  void write(const Bytes& bytes);
  void write(const std::uint8_t* data, std::size_t size);
  void write_record(const Record& record, std::uint64_t* length = nullptr);
  void put(const Record& record);  // into the open chunk, or the data section
  void flush_chunk();
  void write_summary();

  std::string path_;
  std::FILE* file_ = nullptr;
  WriterOptions options_;
  std::uint64_t position_ = 0;
  std::uint32_t data_crc_;
  bool closed_ = false;

  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<std::uint16_t> schema_order_, channel_order_;
  std::set<std::uint16_t> written_schemas_, written_channels_;

  // A byte vector whose growth does not zero what the writer overwrites at once.
  struct NoInit : std::allocator<std::uint8_t> {
    template <class U>
    struct rebind {
      using other = NoInit;
    };
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
      if constexpr (sizeof...(Args) > 0) ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
      else ::new (static_cast<void*>(p)) U;
    }
  };
  std::vector<std::uint8_t, NoInit> chunk_;
  std::unique_ptr<Compressor> compressor_;  // when chunks are compressed
  std::vector<std::uint16_t> chunk_index_order_;  // channels in the order the chunk met them
  std::map<std::uint16_t, MessageIndex> chunk_message_index_;
  std::uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  bool chunk_has_message_ = false;

  Statistics statistics_;
  bool any_message_ = false;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Bytes scratch_;
};

}  // namespace perspecta::mcap
