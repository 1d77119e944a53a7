#pragma once
// How close a moving footprint comes to something between two moments, by bisection: the
// rule the plan checker judges footprints by (plan_check.h), which the search planner keeps
// near tight starts and goals (search_vehicle.cpp). Private to the engine.

#include <algorithm>

namespace fleetbed::gap {

/// Bisection ends when the gap can change by at most this much (m) over an interval: a gap
/// within it of 0 may count as touching.
inline constexpr double kResolution = 1e-3;

/// The lowest value a gap g(t) (m; a distance less a contact distance) can take on [t0, t1],
/// given g0 = g(t0), g1 = g(t1) and that g changes no faster than `rate` (m per unit of t): a
/// bound that is positive only when g stays positive. Where the bound from the two ends,
/// (g0 + g1 - rate (t1 - t0)) / 2, is not positive, the interval is halved (g evaluated at
/// its middle), until over it g can change by at most kResolution.
template <class Gap>
double lowest_gap(const Gap& gap, double t0, double g0, double t1, double g1, double rate) {
  if (g0 <= 0.0 || g1 <= 0.0) return std::min(g0, g1);
  const double change = rate * (t1 - t0);
  const double bound = 0.5 * (g0 + g1 - change);
  if (bound > 0.0 || change <= kResolution) return bound;
  const double tm = 0.5 * (t0 + t1);
  const double gm = gap(tm);
  const double first = lowest_gap(gap, t0, g0, tm, gm, rate);
  if (first <= 0.0) return first;
  return std::min(first, lowest_gap(gap, tm, gm, t1, g1, rate));
}

}  // namespace fleetbed::gap
