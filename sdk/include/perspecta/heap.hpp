#pragma once
// Process-wide glibc malloc settings for frame-sized buffers, asked for by whoever streams them
// (the executor for its nodes' buffers, a plugin such as the DDS bridges for megabyte samples).
#include <string>

namespace perspecta {

// Serves blocks below 32 MiB (glibc's upper bound for M_MMAP_THRESHOLD on 64-bit) from the heap
// instead of fresh mappings, and keeps up to `mb` MiB of freed memory in the process (capped at
// 1 GiB) instead of returning it to the kernel: with glibc's defaults every 1-4 MB buffer is
// faulted in and zeroed by the kernel again on every frame (docs/benchmarks/transport.md, the
// executor's comment). The settings only grow: a caller asking for less than an earlier one
// leaves the larger amount (one process, one heap: the executor's 512 MiB is not lowered by a
// bridge's 256). `mb` <= 0 asks for nothing. Returns what is in force after the call (empty when
// nothing was ever asked for or off glibc), or the reason mallopt refused.
std::string keep_freed_memory(int mb);

// Whether keep_freed_memory can change anything in this build: glibc's malloc, and not
// AddressSanitizer's allocator in its place (a sanitizer build).
bool malloc_settings_apply();

}  // namespace perspecta
