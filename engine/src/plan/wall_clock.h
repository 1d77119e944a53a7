#pragma once
/// \file wall_clock.h
/// Private: the clock of the planners' wall_time_s and profile figures (PlanResult).

#include <chrono>

namespace fleetbed {

/// Steady: a figure never jumps with the system time.
using Clock = std::chrono::steady_clock;

/// s of wall time from `t0` to now.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace fleetbed
