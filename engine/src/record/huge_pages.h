#pragma once
// Private to fleetbed::engine: transparent huge pages for a run's two large output buffers,
// the trace and trace.csv's text (bench/README.md, "Simulation", says what they buy and why
// they stay). The one place fleetbed talks to the kernel's memory manager.

#include <cstddef>

namespace fleetbed {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with transparent
/// huge pages when they are first touched (madvise MADV_HUGEPAGE): a buffer written once from
/// start to end then costs one page fault per 2 MiB instead of one per 4 kB. The buffer's
/// addresses, contents and ownership are unchanged, and the kernel may ignore the hint. Returns
/// the bytes advised: 0 when the range holds no whole 2 MiB page, on a system without the hint,
/// or when the kernel refuses it.
std::size_t advise_huge_pages(void* data, std::size_t bytes);

}  // namespace fleetbed
