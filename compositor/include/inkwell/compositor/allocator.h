// Keep large image buffers in the heap between nodes and frames instead of mapping fresh pages
// for each one. glibc maps every allocation above its mmap threshold (dynamic, at most 32 MiB
// by default) and unmaps it on free, so each new 1440p+ plane costs page faults and zeroing by
// the kernel: measured on the 2-core machine, the in-memory ink at 2560x1440 took 1.6 s with
// the default and 0.2 s with this (1080p planes sit under the threshold: 0.12 s either way).
// It also keeps every thread on the one heap (M_ARENA_MAX = 1): otherwise each frame thread of
// a sequence gets its own glibc arena, whose big blocks are fresh mappings again (an 8-frame
// 1080p sequence on 2 threads: 159k page faults with per-thread arenas, 16.5k with one).
// Process-wide: the CLI calls it first thing, before any thread starts; a host application
// decides for itself.
#pragma once

namespace inkwell::compositor {

/// mallopt(M_MMAP_THRESHOLD, 512 MiB), mallopt(M_TRIM_THRESHOLD, 1 GiB) and
/// mallopt(M_ARENA_MAX, 1) on glibc, and 508 MiB of heap reserved in huge pages; false when the
/// C library refused one of the mallopts (or is not glibc: nothing is changed).
bool keep_large_buffers_in_heap();

}  // namespace inkwell::compositor
