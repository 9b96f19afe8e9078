// GTest helper for the readers' memory rule (issue 16): before a reader refuses a file,
// the process's peak memory stays within 4x the file's size + 256 MB. ctest runs every
// test case in its own process, so the peak resident set of the process is the test's.
#pragma once

#include <sys/resource.h>

#include <cstddef>
#include <cstdint>

namespace perspecta::testing {

// Peak resident set size of this process so far, in bytes.
inline std::size_t peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::size_t(u.ru_maxrss) * 1024;  // Linux reports kilobytes
}

// The memory a reader may use before refusing a file of `file_bytes`.
inline std::size_t refusal_memory_budget(std::uintmax_t file_bytes) {
  return std::size_t(4 * file_bytes) + (std::size_t(256) << 20);
}

}  // namespace perspecta::testing
