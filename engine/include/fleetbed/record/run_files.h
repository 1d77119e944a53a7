#pragma once
/// \file run_files.h
/// Readers of a finished run's files (DESIGN.md, Measurement): plan.csv, trace.csv,
/// convergence.csv and the collisions of report.json, so that a run can be rendered
/// again without planning or simulating. The inverse of plan_csv(), trace_csv() and
/// convergence_csv() in output.h and trace.h: numbers read back bit-identically.
/// Columns are found by name in the header, in any order; columns a reader does not know
/// (added by later versions) are ignored, so older readers keep working.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/core/trajectory.h"

#include <string>
#include <vector>

namespace fleetbed {

/// A value read from a run file, or an error "file:line: message" (value then empty).
template <class T>
struct RunFileRead {
  T value{};
  std::string error;
  bool ok() const { return error.empty(); }
};

/// Parses plan.csv text (`vehicle,k,t,x,y,heading,curvature`): one Trajectory per vehicle
/// in order of first appearance, waypoints by k, dt from the times of waypoints 0 and 1
/// (1 for a single waypoint). `source` names the file in errors.
RunFileRead<std::vector<Trajectory>> parse_plan_csv(const std::string& text, const std::string& source = "plan.csv");

/// Parses trace.csv text (`t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd`), the
/// vehicle given by name and mapped to its index in `vehicle_names`. An unknown name is
/// an error.
RunFileRead<Trace> parse_trace_csv(const std::string& text, const std::vector<std::string>& vehicle_names,
                                   const std::string& source = "trace.csv");

/// Parses convergence.csv text (`iteration,grad_norm,cost_total,cost_smooth,
/// cost_obstacle,cost_interference,cost_curvature`, and `cost_speed` when present).
RunFileRead<std::vector<IterationRecord>> parse_convergence_csv(const std::string& text,
                                                                const std::string& source = "convergence.csv");

/// The collision events of report.json text: the array `collisions` (objects with t, a,
/// b, kind, x, y, relative_speed) at the top level or inside a top-level section. No such
/// array gives an empty list.
RunFileRead<std::vector<CollisionEvent>> parse_report_collisions(const std::string& text,
                                                                 const std::string& source = "report.json");

/// The vehicles whose plan was made with its start and goal headings as boundary
/// conditions: the names of the objects of report.json's `vehicles` array whose
/// `plan_end_headings` is true (a plan read back from plan.csv has lost that mark; see
/// Trajectory::end_headings). A report without the array or the keys gives none.
RunFileRead<std::vector<std::string>> parse_report_end_headings(const std::string& text,
                                                                const std::string& source = "report.json");

/// Reads a whole file. Returns false and fills `error` ("cannot read PATH: reason").
bool read_text_file(const std::string& path, std::string& contents, std::string& error);

}  // namespace fleetbed
