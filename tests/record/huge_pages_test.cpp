// Huge pages for the run's large buffers (engine/src/record/huge_pages.cpp, reserve_trace in
// engine/src/record/trace.cpp): the hint changes no address and no bit of what is stored, and
// only whole 2 MiB pages inside the buffer are advised.
#include "record/huge_pages.h"
#include "fleetbed/record/trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace fleetbed {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

TEST(HugePages, OnlyWholeAlignedPagesInsideTheBufferAreAdvised) {
  std::vector<unsigned char> buffer(5 * kHugePage + 12345);
  const auto begin = reinterpret_cast<std::uintptr_t>(buffer.data());
  const std::uintptr_t first = (begin + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t last = (begin + buffer.size()) / kHugePage * kHugePage;
  const std::size_t advised = advise_huge_pages(buffer.data(), buffer.size());
  // Either the kernel took the hint for exactly the aligned interior, or it has none.
  if (advised != 0) {
    EXPECT_EQ(advised, last - first);
  }
  EXPECT_EQ(advise_huge_pages(buffer.data(), kHugePage - 1), 0u);  // no whole page in it
  EXPECT_EQ(advise_huge_pages(nullptr, 8 * kHugePage), 0u);
  EXPECT_EQ(advise_huge_pages(buffer.data(), 0), 0u);
}

TEST(HugePages, ContentsAreTheSameBitsAsWithoutTheHint) {
  std::vector<double> plain(3 * kHugePage / sizeof(double));
  for (std::size_t i = 0; i < plain.size(); ++i) plain[i] = 1.0 / static_cast<double>(i + 1);
  std::vector<double> advised = plain;
  const double* where = advised.data();
  advise_huge_pages(advised.data(), advised.size() * sizeof(double));
  EXPECT_EQ(advised.data(), where);
  EXPECT_EQ(std::memcmp(plain.data(), advised.data(), plain.size() * sizeof(double)), 0);
  for (std::size_t i = 0; i < advised.size(); i += 4096) advised[i] = -plain[i];  // still writable
  EXPECT_EQ(advised[4096], -plain[4096]);
}

TEST(ReserveTrace, ReservesLikeVectorReserveAndKeepsTheSamples) {
  Trace trace;
  TraceSample first;
  first.t = 0.25;
  first.vehicle = 3;
  first.x = 1.0 / 3.0;
  first.steer_cmd = -0.1;
  trace.push_back(first);
  const std::size_t samples = 4 * kHugePage / sizeof(TraceSample);
  reserve_trace(trace, samples);
  EXPECT_GE(trace.capacity(), samples);
  ASSERT_EQ(trace.size(), 1u);
  EXPECT_EQ(std::memcmp(&trace[0], &first, sizeof(TraceSample)), 0);
  // A trace recorded into the reserved room writes the same trace.csv as a plain vector's.
  Trace plain = trace;
  for (int k = 1; k < 50000; ++k) {
    TraceSample s = first;
    s.t = 0.05 * k;
    s.x = std::sqrt(static_cast<double>(k));
    trace.push_back(s);
    plain.push_back(s);
  }
  const std::vector<std::string> names = {"a", "b", "c", "d"};
  EXPECT_EQ(trace_csv(trace, names), trace_csv(plain, names));
  EXPECT_EQ(trace.capacity(), samples);  // no reallocation within the reserve
}

}  // namespace
}  // namespace fleetbed
