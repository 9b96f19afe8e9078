#pragma once
// Reads an MCAP file front to back, one record at a time, in bounded memory (one record or one
// decompressed chunk). Chunks are replaced by the records they hold. Every damage is a McapError
// naming the file and the offset; in recovery mode the reader instead stops at the damage after
// yielding every complete record before it (what `mcap recover` keeps).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "perspecta/mcap/error.hpp"
#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

struct ReadOptions {
  bool validate_crcs = true;
  bool recover = false;  // stop at damage and keep it in damage() instead of throwing
  // Larger records or chunks are damage: corrupt lengths must not allocate gigabytes.
  std::uint64_t max_record_size = std::uint64_t{1} << 31;
};

struct StreamRecord {
  Record record;
  std::uint64_t offset = 0;  // of the record; for a record inside a chunk, of the chunk
  bool in_chunk = false;
};

class StreamReader {
 public:
  explicit StreamReader(const std::string& path, ReadOptions options = {});
  // Reads from memory (the buffer must outlive the reader); `name` appears in errors.
  StreamReader(const std::uint8_t* data, std::size_t size, std::string name, ReadOptions options = {});
  ~StreamReader();
  StreamReader(const StreamReader&) = delete;
  StreamReader& operator=(const StreamReader&) = delete;

  // The next record, or nullopt after the closing magic (or at damage in recovery mode).
  std::optional<StreamRecord> next();

  const std::optional<McapError>& damage() const { return damage_; }
  const std::string& name() const { return name_; }
  std::uint64_t file_size() const;
  // Schemas and channels seen so far (data section, chunks and summary).
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }

 private:
  class Source;
  std::optional<StreamRecord> next_unchecked();
  std::optional<StreamRecord> next_in_chunk();
  void open_chunk(const Chunk& chunk, std::uint64_t offset);
  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const;

  std::unique_ptr<Source> source_;
  std::string name_;
  ReadOptions options_;
  std::optional<McapError> damage_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;

  std::uint64_t pos_ = 0;
  bool started_ = false, done_ = false, seen_header_ = false, seen_data_end_ = false,
       seen_footer_ = false;
  std::uint64_t data_end_end_ = 0;
  std::uint32_t data_crc_, summary_crc_;
  Bytes body_;
  Bytes chunk_records_;
  std::size_t chunk_pos_ = 0;
  std::uint64_t chunk_offset_ = 0;
};

// Fuzzing entry point: reads a whole file image from memory with the stream reader and returns
// how many records it held; throws McapError on damage.
std::size_t count_records(const std::uint8_t* data, std::size_t size);

}  // namespace perspecta::mcap
