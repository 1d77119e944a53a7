// Large buffers in transparent huge pages (large_buffer.h).
#include "fleetbed/core/large_buffer.h"

#include <cstdlib>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace fleetbed {

namespace {

std::size_t round_up_to_huge_pages(std::size_t bytes) {
  return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

}  // namespace

void* allocate_large_buffer(std::size_t bytes) {
  if (bytes < kHugePageBytes) return ::operator new(bytes);
  const std::size_t rounded = round_up_to_huge_pages(bytes);
  if (rounded < bytes) throw std::bad_alloc();  // wrapped around
  void* data = std::aligned_alloc(kHugePageBytes, rounded);
  if (data == nullptr) throw std::bad_alloc();
#ifdef __linux__
  // The whole block, 2 MB aligned, is eligible. A refusal (no THP in this kernel) leaves
  // ordinary pages: nothing to report.
  (void)madvise(data, rounded, MADV_HUGEPAGE);
#endif
  return data;
}

void free_large_buffer(void* data, std::size_t bytes) noexcept {
  if (data == nullptr) return;
  if (bytes < kHugePageBytes) {
    ::operator delete(data);
    return;
  }
  std::free(data);
}

}  // namespace fleetbed
