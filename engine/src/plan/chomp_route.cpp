#include "plan/chomp_route.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace fleetbed {

ClearanceGrid::ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area,
                             double cell, int max_cells)
    : ClearanceGrid(obstacles, area, cell, max_cells, false) {}

ClearanceGrid::ClearanceGrid(const std::vector<Obstacle>& obstacles, const Bounds& area,
                             double cell, int max_cells, bool walls)
    : obstacles_(obstacles), area_(area), walls_(walls) {
  const double w = std::max(area.width(), 1e-3);
  const double h = std::max(area.height(), 1e-3);
  grid_ = UniformGrid::covering(area, std::max({cell, std::sqrt(w * h / max_cells), 1e-3}));
  clearance_.resize(grid_.cell_count());
  for (int y = 0; y < grid_.rows; ++y)
    for (int x = 0; x < grid_.columns; ++x)
      clearance_[grid_.index(x, y)] = clearance_at(grid_.center(x, y));
}

ClearanceGrid ClearanceGrid::walled(const std::vector<Obstacle>& obstacles, const Bounds& area,
                                    double cell) {
  return ClearanceGrid(obstacles, area, cell, 160000, true);
}

double ClearanceGrid::clearance_at(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : obstacles_) best = std::min(best, signed_distance(o, p).value);
  if (walls_)
    best = std::min({best, p.x() - area_.min.x(), area_.max.x() - p.x(), p.y() - area_.min.y(),
                     area_.max.y() - p.y()});
  return best;
}

bool ClearanceGrid::segment_clear(const Vec2& a, const Vec2& b, double clearance) const {
  return segment_clear(a, b, clearance, {});
}

bool ClearanceGrid::segment_clear(const Vec2& a, const Vec2& b, double clearance,
                                  const std::vector<HeadingKeepout>& keepouts) const {
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * grid_.cell))));
  for (int i = 0; i <= samples; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / samples);
    if (clearance_at(p) < clearance) return false;
    if (!keepouts.empty() && in_keepout(p, keepouts)) return false;
  }
  return true;
}

bool ClearanceGrid::in_keepout(const Vec2& p, const std::vector<HeadingKeepout>& keepouts) const {
  for (const HeadingKeepout& k : keepouts) {
    if (!(k.radius > 0.0)) continue;
    const Vec2 d = p - k.point;
    const double along = d.dot(k.direction);
    const double across =
        k.direction.x() * d.y() - k.direction.y() * d.x();  // left of the heading > 0
    // The turning circles, one cell smaller: a grid path may leave at up to ~40 deg.
    const double disc = std::max(k.radius - grid_.cell, 0.0);
    if (Vec2(along, across - k.radius).squaredNorm() < disc * disc) return true;
    if (Vec2(along, across + k.radius).squaredNorm() < disc * disc) return true;
    // The band between them behind the pose (ahead of it when arriving).
    const double behind = k.arriving ? along : -along;
    if (behind > 0.5 * grid_.cell && behind < k.radius && std::abs(across) < k.radius) return true;
  }
  return false;
}

std::vector<Vec2> ClearanceGrid::route(const Vec2& from, const Vec2& to, double clearance) const {
  return route(from, to, clearance, {});
}

std::vector<Vec2> ClearanceGrid::route(const Vec2& from, const Vec2& to, double clearance,
                                       const std::vector<HeadingKeepout>& keepouts) const {
  if (segment_clear(from, to, clearance, keepouts)) return {from, to};
  const auto cell_of = [&](const Vec2& p) {
    const auto [x, y] = grid_.cell_of(p);
    return index(x, y);
  };
  const int source = cell_of(from);
  const int target = cell_of(to);
  const auto free = [&](int c) {
    if (c == source || c == target) return true;
    if (clearance_[static_cast<size_t>(c)] < clearance) return false;
    return keepouts.empty() || !in_keepout(center(c), keepouts);
  };
  // A* with 8 neighbours; ties broken by cell index so the route is deterministic.
  const size_t cells = clearance_.size();
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<int> parent(cells, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const Vec2 goal = center(target);
  const auto heuristic = [&](int c) { return (center(c) - goal).norm(); };
  cost[static_cast<size_t>(source)] = 0.0;
  open.push({heuristic(source), source});
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (c == target) break;
    if (f > cost[static_cast<size_t>(c)] + heuristic(c) + 1e-9) continue;  // stale entry
    const int cx = c % grid_.columns;
    const int cy = c / grid_.columns;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int x = cx + dx;
        const int y = cy + dy;
        if (x < 0 || y < 0 || x >= grid_.columns || y >= grid_.rows) continue;
        const int n = index(x, y);
        if (!free(n)) continue;
        const double step = grid_.cell * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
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
  for (int c = target; c != -1; c = parent[static_cast<size_t>(c)]) cells_path.push_back(center(c));
  std::reverse(cells_path.begin(), cells_path.end());
  cells_path.front() = from;
  cells_path.back() = to;
  // Shorten by line of sight: from each kept point jump to the farthest visible one.
  std::vector<Vec2> route{from};
  size_t at = 0;
  while (at + 1 < cells_path.size()) {
    size_t next = at + 1;
    for (size_t j = cells_path.size() - 1; j > at + 1; --j)
      if (segment_clear(cells_path[at], cells_path[j], clearance, keepouts)) {
        next = j;
        break;
      }
    route.push_back(cells_path[next]);
    at = next;
  }
  return route;
}

std::vector<Vec2> ClearanceGrid::round_corners(const std::vector<Vec2>& polyline, double radius,
                                               double clearance,
                                               const std::vector<HeadingKeepout>& keepouts) const {
  if (polyline.size() < 3 || !(radius > 0.0)) return polyline;
  std::vector<Vec2> out{polyline.front()};
  for (size_t i = 1; i + 1 < polyline.size(); ++i) {
    const Vec2& a = polyline[i - 1];
    const Vec2& b = polyline[i];
    const Vec2& c = polyline[i + 1];
    const double la = (a - b).norm();
    const double lc = (c - b).norm();
    const double turn = la > 1e-9 && lc > 1e-9
                            ? std::acos(std::clamp((b - a).dot(c - b) / (la * lc), -1.0, 1.0))
                            : 0.0;
    if (turn < 1e-3 || turn > kPi - 1e-3) {  // straight on, or a reversal no arc can round
      out.push_back(b);
      continue;
    }
    const Vec2 u = (a - b) / la;
    const Vec2 w = (c - b) / lc;
    const double half_interior = 0.5 * (kPi - turn);  // half the angle between u and w
    const double side = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x() > 0.0 ? 1.0 : -1.0;
    const Vec2 bisector = (u + w).normalized();
    bool rounded = false;
    for (double r = radius; r >= radius / 4.0 - 1e-12 && !rounded; r *= 0.5) {
      // Tangent length r / tan(half interior angle), at most half of either segment.
      const double tangent = std::min(r / std::tan(half_interior), 0.5 * std::min(la, lc));
      const double fitted = tangent * std::tan(half_interior);
      const Vec2 center = b + bisector * (fitted / std::sin(half_interior));
      const Vec2 from = b + tangent * u;
      const double start_angle = std::atan2(from.y() - center.y(), from.x() - center.x());
      const int samples =
          std::max(2, static_cast<int>(std::ceil(fitted * turn / (0.5 * grid_.cell))));
      std::vector<Vec2> arc;
      bool clear = true;
      for (int j = 0; j <= samples && clear; ++j) {
        const double angle = start_angle + side * turn * j / samples;
        const Vec2 q = center + fitted * Vec2(std::cos(angle), std::sin(angle));
        clear = clearance_at(q) >= clearance && (keepouts.empty() || !in_keepout(q, keepouts));
        arc.push_back(q);
      }
      if (!clear) continue;
      out.insert(out.end(), arc.begin(), arc.end());
      rounded = true;
    }
    if (!rounded) out.push_back(b);
  }
  out.push_back(polyline.back());
  return out;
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
    while (segment + 2 < polyline.size() &&
           walked + (polyline[segment + 1] - polyline[segment]).norm() < s) {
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
