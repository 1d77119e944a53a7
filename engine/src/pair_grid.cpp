#include "pair_grid.h"

#include <algorithm>
#include <cmath>

namespace fleetbed {

// Cell coordinate of a scaled position, clamped so that the conversion never overflows.
static std::int64_t cell_index(double scaled) {
  const double limit = 1e15;
  return static_cast<std::int64_t>(std::floor(std::clamp(scaled, -limit, limit)));
}

void PairGrid::find_pairs(const std::vector<Vec2>& points, double cutoff, double cell,
                          std::vector<VehiclePair>& pairs) {
  const int count = static_cast<int>(points.size());
  if (count < 2 || !(cutoff > 0.0)) return;
  const double size = std::max(cell, cutoff);
  // Phase 1: bucket every point by its cell, sorted so that a cell is one contiguous run.
  entries_.clear();
  for (int i = 0; i < count; ++i) {
    const Vec2& p = points[static_cast<size_t>(i)];
    entries_.push_back({cell_index(p.x() / size), cell_index(p.y() / size), i});
  }
  const auto before = [](const Entry& a, const Entry& b) {
    if (a.cx != b.cx) return a.cx < b.cx;
    if (a.cy != b.cy) return a.cy < b.cy;
    return a.index < b.index;
  };
  std::sort(entries_.begin(), entries_.end(), before);
  // Phase 2: each point looks at its own and the eight neighbouring cells.
  found_.clear();
  const double cutoff2 = cutoff * cutoff;
  for (const Entry& e : entries_) {
    const Vec2& p = points[static_cast<size_t>(e.index)];
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const Entry key{e.cx + dx, e.cy + dy, -1};
        auto it = std::lower_bound(entries_.begin(), entries_.end(), key, before);
        for (; it != entries_.end() && it->cx == key.cx && it->cy == key.cy; ++it) {
          if (it->index <= e.index) continue;
          if ((points[static_cast<size_t>(it->index)] - p).squaredNorm() < cutoff2) found_.emplace_back(e.index, it->index);
        }
      }
    }
  }
  // Phase 3: one canonical order, whatever the cells were.
  std::sort(found_.begin(), found_.end());
  pairs.insert(pairs.end(), found_.begin(), found_.end());
}

void find_pairs_all(const std::vector<Vec2>& points, double cutoff, std::vector<VehiclePair>& pairs) {
  const int count = static_cast<int>(points.size());
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j)
      if ((points[static_cast<size_t>(j)] - points[static_cast<size_t>(i)]).squaredNorm() < cutoff2)
        pairs.emplace_back(i, j);
}

}  // namespace fleetbed
