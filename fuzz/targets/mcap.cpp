// Fuzz target: an MCAP file, as `perspecta bag info` and sensor.rosbag2 meet it: the stream
// reader front to back (CRCs checked, chunks decompressed with lz4 / zstd), the summary reader
// (footer, summary CRC, indexes), and the stream reader again in recovery mode, which must never
// throw: it stops at the damage and keeps it, after every complete record before it.
#include "fuzz_support.hpp"
#include "perspecta/mcap/error.hpp"
#include "perspecta/mcap/stream_reader.hpp"
#include "perspecta/mcap/summary_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace mcap = perspecta::mcap;
  const auto f = perspecta::fuzz::input_file(data, size, "fuzz.mcap");
  // Small record cap: a corrupt length must be refused, not allocated.
  mcap::ReadOptions strict;
  strict.max_record_size = std::uint64_t{1} << 24;
  perspecta::fuzz::expect_clean_as<mcap::McapError>(
      [&] {
        mcap::StreamReader reader(f.string(), strict);
        while (reader.next()) {
        }
      },
      f.string());
  perspecta::fuzz::expect_clean_as<mcap::McapError>([&] { mcap::read_summary(f.string()); }, f.string());
  mcap::ReadOptions recover = strict;
  recover.recover = true;
  perspecta::fuzz::expect_clean_as<>(
      [&] {
        mcap::StreamReader reader(f.string(), recover);
        while (reader.next()) {
        }
      },
      f.string());
  return 0;
}
