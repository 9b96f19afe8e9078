// perspecta::keep_freed_memory: glibc keeps frame-sized blocks and freed memory in the process,
// and a later, smaller request never lowers what an earlier one set. Each TEST runs in its own
// process (ctest), so every test starts from glibc's defaults.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "perspecta/heap.hpp"

using perspecta::keep_freed_memory;

#if defined(__GLIBC__)

// What a run's log says: the setting in force with glibc's malloc, and that it does not apply
// under AddressSanitizer (scripts/test --sanitize), whose allocator replaces glibc's.
TEST(Heap, SaysWhetherTheSettingsApply) {
  EXPECT_EQ(keep_freed_memory(0), "");
  const std::string said = keep_freed_memory(64);
  if (perspecta::malloc_settings_apply())
    EXPECT_EQ(said.rfind("malloc: blocks below 32 MiB from the heap, up to 64 MiB", 0), 0u) << said;
  else
    EXPECT_NE(said.find("do not apply under AddressSanitizer"), std::string::npos) << said;
}

namespace {

// Touches the block so that the allocation cannot be optimised away.
void* touched(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p) std::memset(p, 1, bytes);
  return p;
}

}  // namespace

TEST(Heap, NothingAskedForSaysNothing) {
  if (!perspecta::malloc_settings_apply()) GTEST_SKIP() << "AddressSanitizer's allocator: the settings do not apply";
  EXPECT_EQ(keep_freed_memory(0), "");
  EXPECT_EQ(keep_freed_memory(-5), "");
}

TEST(Heap, ALaterSmallerRequestDoesNotLowerTheSetting) {
  if (!perspecta::malloc_settings_apply()) GTEST_SKIP() << "AddressSanitizer's allocator: the settings do not apply";
  EXPECT_NE(keep_freed_memory(64).find("up to 64 MiB of freed memory kept"), std::string::npos);
  EXPECT_NE(keep_freed_memory(32).find("up to 64 MiB"), std::string::npos) << keep_freed_memory(32);
  EXPECT_NE(keep_freed_memory(0).find("up to 64 MiB"), std::string::npos);
  EXPECT_NE(keep_freed_memory(512).find("up to 512 MiB"), std::string::npos);
  EXPECT_NE(keep_freed_memory(256).find("up to 512 MiB"), std::string::npos) << "the executor's 512 MiB lowered";
  EXPECT_NE(keep_freed_memory(1 << 20).find("up to 1024 MiB"), std::string::npos) << "capped at 1 GiB";
  EXPECT_EQ(keep_freed_memory(1).rfind("malloc: blocks below 32 MiB from the heap", 0), 0u);
}

// What the setting is for: with glibc's defaults a 16 MiB block is a fresh mapping (glibc's
// threshold starts at 128 KiB and only grows to the size of mapped blocks freed); afterwards it
// comes from the heap (mallinfo2's hblks counts the mapped blocks), and when it is freed the
// memory stays with the process (keepcost: the top of the heap glibc could give back).
TEST(Heap, MegabyteBlocksComeFromTheHeapAndStayAfterFree) {
  if (!perspecta::malloc_settings_apply()) GTEST_SKIP() << "AddressSanitizer's allocator: the settings do not apply";
  ASSERT_FALSE(keep_freed_memory(64).empty());
  const std::size_t mapped = mallinfo2().hblks;
  void* b = touched(16u << 20);
  ASSERT_TRUE(b);
  EXPECT_EQ(mallinfo2().hblks, mapped) << "16 MiB is mapped although below the 32 MiB threshold";
  std::free(b);
  EXPECT_GE(mallinfo2().keepcost, 16u << 20) << "the freed 16 MiB went back to the kernel";
}

#else

TEST(Heap, GlibcOnly) { GTEST_SKIP() << "keep_freed_memory applies to glibc only"; }

#endif
