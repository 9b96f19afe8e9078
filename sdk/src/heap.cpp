#include "perspecta/heap.hpp"

#include <algorithm>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace perspecta {

#if defined(__SANITIZE_ADDRESS__)
#define PERSPECTA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PERSPECTA_ASAN 1
#endif
#endif

bool malloc_settings_apply() {
#if defined(PERSPECTA_ASAN) || !defined(__GLIBC__)
  return false;
#else
  return true;
#endif
}

std::string keep_freed_memory(int mb) {
#if defined(PERSPECTA_ASAN)
  // AddressSanitizer's allocator replaces glibc's: mallopt refuses, and there is nothing to keep.
  return mb > 0 ? "malloc settings do not apply under AddressSanitizer (its allocator replaces glibc's)" : "";
#elif defined(__GLIBC__)
  static std::mutex m;
  static long kept = 0;   // bytes of freed memory glibc keeps, as set by the largest request so far
  std::lock_guard<std::mutex> lock(m);
  const long want = mb > 0 ? std::min<long>(long(mb) << 20, 1L << 30) : 0;
  if (want > kept) {
    constexpr int kMmapThreshold = 32 << 20;
    if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) != 1 || mallopt(M_TRIM_THRESHOLD, int(want)) != 1)
      return "malloc settings for large buffers could not be applied (mallopt refused them)";
    kept = want;
  }
  if (kept == 0) return {};
  return "malloc: blocks below 32 MiB from the heap, up to " + std::to_string(kept >> 20) +
         " MiB of freed memory kept, for megabyte buffers without page faults";
#else
  (void)mb;
  return {};
#endif
}

}  // namespace perspecta
