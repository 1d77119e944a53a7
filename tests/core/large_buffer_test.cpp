// Large buffers in huge pages (engine/include/fleetbed/core/large_buffer.h), the trace's storage.
#include "fleetbed/core/large_buffer.h"
#include "fleetbed/record/trace.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

namespace fleetbed {
namespace {

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

/// "THPeligible" of the mapping of /proc/self/smaps that holds `p`: whether the kernel may
/// back it with huge pages; nullopt where the kernel does not say (no Linux, old kernel).
std::optional<bool> huge_page_eligible(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= address(p) && address(p) < end;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0) return line.find('1') != std::string::npos;
  }
  return std::nullopt;
}

/// Whether transparent huge pages are enabled for madvised memory.
bool huge_pages_on_request() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(f, mode);
  return mode.find("[madvise]") != std::string::npos || mode.find("[always]") != std::string::npos;
}

TEST(LargeBuffer, LargeBlocksAreAlignedToHugePagesAndWholeUsable) {
  const std::size_t bytes = 3 * kHugePageBytes + 12345;
  auto* data = static_cast<unsigned char*>(allocate_large_buffer(bytes));
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(address(data) % kHugePageBytes, 0u);
  for (std::size_t i = 0; i < bytes; ++i) data[i] = static_cast<unsigned char>(i * 7);
  for (std::size_t i = 0; i < bytes; i += 4099) ASSERT_EQ(data[i], static_cast<unsigned char>(i * 7)) << i;
  EXPECT_EQ(data[bytes - 1], static_cast<unsigned char>((bytes - 1) * 7));
  free_large_buffer(data, bytes);
}

TEST(LargeBuffer, LargeBlocksAreEligibleForHugePagesWhereTheKernelGrantsThem) {
  if (!huge_pages_on_request()) GTEST_SKIP() << "transparent huge pages are off in this kernel";
  const std::size_t bytes = 4 * kHugePageBytes;
  void* data = allocate_large_buffer(bytes);
  std::memset(data, 1, bytes);
  const std::optional<bool> eligible = huge_page_eligible(data);
  free_large_buffer(data, bytes);
  if (!eligible) GTEST_SKIP() << "/proc/self/smaps has no THPeligible field";
  EXPECT_TRUE(*eligible);
}

TEST(LargeBuffer, SmallBlocksAreOrdinaryAllocations) {
  for (std::size_t bytes : {std::size_t{0}, std::size_t{1}, std::size_t{4096}, kHugePageBytes - 1}) {
    auto* data = static_cast<unsigned char*>(allocate_large_buffer(bytes));
    ASSERT_NE(data, nullptr) << bytes;
    EXPECT_EQ(address(data) % alignof(std::max_align_t), 0u) << bytes;
    for (std::size_t i = 0; i < bytes; ++i) data[i] = static_cast<unsigned char>(i * 3);
    for (std::size_t i = 0; i < bytes; ++i) ASSERT_EQ(data[i], static_cast<unsigned char>(i * 3)) << bytes;
    free_large_buffer(data, bytes);
  }
}

TEST(LargeBuffer, ImpossibleSizesThrowBadAlloc) {
  EXPECT_THROW(allocate_large_buffer(std::numeric_limits<std::size_t>::max() - 10), std::bad_alloc);
  EXPECT_THROW(allocate_large_buffer(std::numeric_limits<std::size_t>::max() / 2), std::bad_alloc);
  LargeBufferAllocator<TraceSample> allocator;
  EXPECT_THROW((void)allocator.allocate(std::numeric_limits<std::size_t>::max() / 8), std::bad_alloc);
}

TEST(LargeBuffer, TraceReservedForARunLivesInHugePageAlignedMemory) {
  Trace trace;
  const std::size_t samples = 100000;  // 7.2 MB: a 100-car run of 50 s
  trace.reserve(samples);
  const TraceSample* reserved = trace.data();
  EXPECT_EQ(address(reserved) % kHugePageBytes, 0u);
  for (std::size_t i = 0; i < samples; ++i) {
    TraceSample& s = trace.emplace_back();
    s.t = 0.05 * static_cast<double>(i / 100);
    s.vehicle = static_cast<int>(i % 100);
    s.x = static_cast<double>(i);
  }
  EXPECT_EQ(trace.data(), reserved);  // filled within its reservation: never moved
  const Trace copy = trace;
  ASSERT_EQ(copy.size(), samples);
  EXPECT_EQ(copy[77777].vehicle, 77);
  EXPECT_EQ(copy[77777].x, 77777.0);
  EXPECT_TRUE(LargeBufferAllocator<int>() == LargeBufferAllocator<double>());
  EXPECT_FALSE(LargeBufferAllocator<int>() != LargeBufferAllocator<double>());
}

}  // namespace
}  // namespace fleetbed
