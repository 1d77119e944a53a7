#pragma once
/// \file output.h
/// Files a run writes, always through a temporary name and a rename so that a crash
/// never leaves a half-written file behind.

#include "fleetbed/chomp.h"
#include "fleetbed/scenario.h"

#include <string>

namespace fleetbed {

/// Writes `contents` to `path` atomically and durably: a temporary file in the same folder
/// is written and fsync()ed, renamed to `path`, then the folder is fsync()ed. Readers see
/// either the old file or the whole new one, also after a crash or a power cut. Safe to call
/// from several threads, also for the same path. Throws std::runtime_error naming `path` on
/// failure; a failure before the rename removes the temporary file and leaves `path` as it
/// was. Costs two fsync() calls: a few milliseconds on a disk.
void write_file_atomic(const std::string& path, const std::string& contents);

/// plan.csv: `vehicle,k,t,x,y,heading,curvature`, one row per waypoint k = 0 ... n + 1.
std::string plan_csv(const Scenario& scenario, const PlanResult& plan);

/// convergence.csv: `iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,
/// cost_interference,cost_curvature,cost_speed`, one row per iteration.
std::string convergence_csv(const PlanResult& plan);

/// Formats a double with enough digits to read it back bit-identically.
std::string format_double(double value);

/// The shortest text that reads back as exactly `value` (integers without exponent: "100").
std::string format_shortest(double value);

}  // namespace fleetbed
