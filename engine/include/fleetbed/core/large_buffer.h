#pragma once
/// \file large_buffer.h
/// Memory for large buffers that are written once, front to back, over a long time (an
/// execution trace, every car's path table): aligned to 2 MB and backed by transparent huge
/// pages where Linux grants them ("madvise" mode), so that first touching them costs one
/// page fault per 2 MB instead of one per 4 kB. On a virtual machine a fault is expensive
/// (about 10 us a 4 kB page was measured here, bench/README.md), and a run writes its trace
/// into fresh memory at every sample. Only a hint to the kernel: contents are untouched, and
/// elsewhere the memory is ordinary.

#include <cstddef>
#include <new>

namespace fleetbed {

/// Bytes of a transparent huge page (x86-64).
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

/// Allocates `bytes`: below kHugePageBytes with operator new, from kHugePageBytes on aligned
/// to and rounded up to a multiple of kHugePageBytes and advised for huge pages. Throws
/// std::bad_alloc when there is no memory.
void* allocate_large_buffer(std::size_t bytes);

/// Frees what allocate_large_buffer(bytes) returned (the same `bytes`).
void free_large_buffer(void* data, std::size_t bytes) noexcept;

/// A standard allocator over allocate_large_buffer(): a std::vector with it that reserves
/// its final size up front lives in huge pages. Stateless; all instances are equal.
template <class T>
struct LargeBufferAllocator {
  using value_type = T;

  LargeBufferAllocator() noexcept = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_large_buffer(n * sizeof(T)));
  }
  void deallocate(T* data, std::size_t n) noexcept { free_large_buffer(data, n * sizeof(T)); }
};

template <class T, class U>
bool operator==(const LargeBufferAllocator<T>&, const LargeBufferAllocator<U>&) noexcept {
  return true;
}
template <class T, class U>
bool operator!=(const LargeBufferAllocator<T>&, const LargeBufferAllocator<U>&) noexcept {
  return false;
}

}  // namespace fleetbed
