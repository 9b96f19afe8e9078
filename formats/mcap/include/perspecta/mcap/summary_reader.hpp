#pragma once
// Reads an MCAP file's footer and summary section without touching the data section, so that
// `bag info` and seeking readers get schemas, channels, statistics and indexes at once.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/mcap/records.hpp"

namespace perspecta::mcap {

struct Summary {
  Footer footer;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  std::optional<Statistics> statistics;
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<AttachmentIndex> attachment_indexes;
  std::vector<MetadataIndex> metadata_indexes;
};

// nullopt when the file has no summary section (footer summary_start 0). Throws McapError
// naming the file and offset for a bad footer, bad trailing magic, summary CRC mismatch or a
// summary record that runs past the footer.
std::optional<Summary> read_summary(const std::string& path);

}  // namespace perspecta::mcap
