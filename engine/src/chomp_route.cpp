#include "chomp_route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace fleetbed {

ClearanceGrid::ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area, double cell, int max_cells)
    : obstacles_(&obstacles), area_(area) {
  const double w = std::max(area.width(), 1e-3);
  const double h = std::max(area.height(), 1e-3);
  cell_ = std::max({cell, std::sqrt(w * h / max_cells), 1e-3});
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  clearance_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), 0.0);
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) clearance_[static_cast<size_t>(index(x, y))] = clearance_at(center(x, y));
}

Vec2 ClearanceGrid::center(int x, int y) const { return area_.min + cell_ * Vec2(x + 0.5, y + 0.5); }

double ClearanceGrid::clearance_at(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : *obstacles_) best = std::min(best, signed_distance(o, p).value);
  return best;
}

bool ClearanceGrid::segment_clear(const Vec2& a, const Vec2& b, double clearance) const {
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * cell_))));
  for (int i = 0; i <= samples; ++i)
    if (clearance_at(a + (b - a) * (static_cast<double>(i) / samples)) < clearance) return false;
  return true;
}

std::vector<Vec2> ClearanceGrid::route(const Vec2& from, const Vec2& to, double clearance) const {
  if (segment_clear(from, to, clearance)) return {from, to};
  const auto cell_of = [&](const Vec2& p) {
    const int x = std::clamp(static_cast<int>(std::floor((p.x() - area_.min.x()) / cell_)), 0, nx_ - 1);
    const int y = std::clamp(static_cast<int>(std::floor((p.y() - area_.min.y()) / cell_)), 0, ny_ - 1);
    return index(x, y);
  };
  const int source = cell_of(from);
  const int target = cell_of(to);
  const auto free = [&](int c) { return c == source || c == target || clearance_[static_cast<size_t>(c)] >= clearance; };
  // A* with 8 neighbours; ties broken by cell index so the route is deterministic.
  const size_t cells = clearance_.size();
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<int> parent(cells, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const Vec2 goal = center(target % nx_, target / nx_);
  const auto heuristic = [&](int c) { return (center(c % nx_, c / nx_) - goal).norm(); };
  cost[static_cast<size_t>(source)] = 0.0;
  open.push({heuristic(source), source});
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == target) break;
    if (f > cost[static_cast<size_t>(c)] + heuristic(c) + 1e-9) continue;  // stale entry
    const int cx = c % nx_;
    const int cy = c / nx_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int x = cx + dx;
        const int y = cy + dy;
        if (x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        const int n = index(x, y);
        if (!free(n)) continue;
        const double step = cell_ * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        const double g = cost[static_cast<size_t>(c)] + step;
        if (g < cost[static_cast<size_t>(n)]) {
          cost[static_cast<size_t>(n)] = g;
          parent[static_cast<size_t>(n)] = c;
          open.push({g + heuristic(n), n});
        }
      }
  }
  if (!std::isfinite(cost[static_cast<size_t>(target)])) return {};
  // Cell path, from the start.
  std::vector<Vec2> cells_path;
  for (int c = target; c != -1; c = parent[static_cast<size_t>(c)]) cells_path.push_back(center(c % nx_, c / nx_));
  std::reverse(cells_path.begin(), cells_path.end());
  cells_path.front() = from;
  cells_path.back() = to;
  // Shorten by line of sight: from each kept point jump to the farthest visible one.
  std::vector<Vec2> route{from};
  size_t at = 0;
  while (at + 1 < cells_path.size()) {
    size_t next = at + 1;
    for (size_t j = cells_path.size() - 1; j > at + 1; --j)
      if (segment_clear(cells_path[at], cells_path[j], clearance)) {
        next = j;
        break;
      }
    route.push_back(cells_path[next]);
    at = next;
  }
  return route;
}

double polyline_length(const std::vector<Vec2>& polyline) {
  double length = 0.0;
  for (size_t i = 1; i < polyline.size(); ++i) length += (polyline[i] - polyline[i - 1]).norm();
  return length;
}

std::vector<Vec2> resample_polyline(const std::vector<Vec2>& polyline, int count) {
  std::vector<Vec2> out;
  if (polyline.empty() || count < 1) return out;
  const double total = polyline_length(polyline);
  size_t segment = 0;
  double walked = 0.0;  // arc length at the start of `segment`
  for (int i = 0; i < count; ++i) {
    const double s = count == 1 ? 0.0 : total * i / (count - 1);
    while (segment + 2 < polyline.size() && walked + (polyline[segment + 1] - polyline[segment]).norm() < s) {
      walked += (polyline[segment + 1] - polyline[segment]).norm();
      ++segment;
    }
    if (polyline.size() == 1) {
      out.push_back(polyline[0]);
      continue;
    }
    const Vec2 a = polyline[segment];
    const Vec2 b = polyline[segment + 1];
    const double len = (b - a).norm();
    const double f = len > 0.0 ? std::clamp((s - walked) / len, 0.0, 1.0) : 0.0;
    out.push_back(a + f * (b - a));
  }
  out.front() = polyline.front();
  out.back() = polyline.back();
  return out;
}

}  // namespace fleetbed
