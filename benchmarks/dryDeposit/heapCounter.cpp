// SPDX-License-Identifier: GPL-3.0-or-later
// Live and peak heap bytes of the whole process, for the memory column of the
// benchmark (heapCounter.hpp). Linked into the driver, these definitions take the
// place of glibc's malloc family for every library of the process (libnscd, CGAL's
// containers, libstdc++'s operator new), forward to glibc's own implementation and
// count malloc_usable_size of each block: the bytes the allocator hands out,
// padding included, but not its headers, free lists or retained pages (pvalloc, obsolete,
// is left to glibc and would not be counted). glibc only;
// elsewhere the counter reports zeros (heapCounterActive() == false).
#include "heapCounter.hpp"

#include <cstdlib>  // defines __GLIBC__ under glibc

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

std::atomic<long long> liveBytes{0};
std::atomic<long long> peakBytes{0};

void counted(void* p) {
  if (!p) return;
  const long long bytes = static_cast<long long>(malloc_usable_size(p));
  const long long now = liveBytes.fetch_add(bytes) + bytes;
  long long peak = peakBytes.load();
  while (now > peak && !peakBytes.compare_exchange_weak(peak, now)) {
  }
}

void uncounted(void* p) {
  if (p) liveBytes.fetch_sub(static_cast<long long>(malloc_usable_size(p)));
}

}  // namespace

extern "C" {

void* malloc(std::size_t bytes) {
  void* p = __libc_malloc(bytes);
  counted(p);
  return p;
}

void* calloc(std::size_t count, std::size_t bytes) {
  void* p = __libc_calloc(count, bytes);
  counted(p);
  return p;
}

void* realloc(void* old, std::size_t bytes) {
  const long long oldBytes = old ? static_cast<long long>(malloc_usable_size(old)) : 0;
  void* p = __libc_realloc(old, bytes);
  if (p) {
    liveBytes.fetch_sub(oldBytes);
    counted(p);
  } else if (bytes == 0) {
    liveBytes.fetch_sub(oldBytes);  // realloc(p, 0) freed p
  }
  return p;
}

void free(void* p) {
  uncounted(p);
  __libc_free(p);
}

void* memalign(std::size_t alignment, std::size_t bytes) {
  void* p = __libc_memalign(alignment, bytes);
  counted(p);
  return p;
}

void* aligned_alloc(std::size_t alignment, std::size_t bytes) { return memalign(alignment, bytes); }

void* valloc(std::size_t bytes) { return memalign(static_cast<std::size_t>(sysconf(_SC_PAGESIZE)), bytes); }

int posix_memalign(void** out, std::size_t alignment, std::size_t bytes) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = memalign(alignment, bytes);
  if (!p && bytes != 0) return ENOMEM;
  *out = p;
  return 0;
}

}  // extern "C"

bool heapCounterActive() { return true; }
long long heapLiveBytes() { return liveBytes.load(); }
long long heapPeakBytes() { return peakBytes.load(); }
void heapResetPeak() { peakBytes.store(liveBytes.load()); }

#else

bool heapCounterActive() { return false; }
long long heapLiveBytes() { return 0; }
long long heapPeakBytes() { return 0; }
void heapResetPeak() {}

#endif
