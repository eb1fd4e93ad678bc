// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: handing the pages of big freed buffers back to the OS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace nscd::detail {

// glibc keeps the pages of freed heap blocks resident, and after the first large
// free it serves blocks of up to that size from the heap rather than by mmap. The
// step's big buffers (contacts, triangulation, candidate pairs) are freed and
// re-allocated every step in a changing order, so the holes they leave added
// ~40 % to the peak resident memory of the dry-deposit benchmark (3D N = 1e4,
// first 0.06 s: 1830 B per grain, 1310 with glibc's mmap threshold pinned).
// So, when StepSettings::returnFreedMemory asks for it, the pages of a big
// buffer of our own are handed back just before it is freed (one madvise), and
// after a neighbour-list rebuild, whose triangulation is freed inside CGAL in
// many blocks, glibc's own malloc_trim does it (a walk over the heap's free
// blocks: too slow to run every step, ~10 % of a small step, but rebuilds are
// rarer). Only for at least 128 KiB, glibc's initial mmap threshold (what it
// would have mapped and unmapped anyway). Off by default: a host program that
// allocates between steps faults the pages in again.
inline constexpr std::size_t kReleaseThreshold = std::size_t(128) << 10;

// The whole pages inside [data, data + bytes), minus a margin at both ends for
// the allocator's own headers, become zero-fill-on-demand: the content is lost,
// so this is for a buffer about to be freed.
inline void releasePages(const void* data, std::size_t bytes) {
#if defined(__linux__)
  if (bytes < kReleaseThreshold) return;
  const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + 64 + page - 1) & ~(page - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes - 64) & ~(page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
#else
  (void)data;
  (void)bytes;
#endif
}

template<class T> void freeVector(std::vector<T>& v, bool returnPages) {
  if (returnPages) releasePages(v.data(), v.capacity() * sizeof(T));
  std::vector<T>().swap(v);
}

}  // namespace nscd::detail
