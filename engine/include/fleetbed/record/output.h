#pragma once
/// \file output.h
/// The CSV files of a run folder (DESIGN.md, Measurement), each writer beside its reader:
/// plan.csv, convergence.csv, and the reader of trace.csv (its writer, trace_csv(), is in
/// trace.h). Numbers are written by format_double() (core/number_text.h) and read back
/// bit-identically.
/// Readers find columns by name in the header, in any order; columns a reader does not
/// know (added by later versions) are ignored, so older readers keep working. Whole run
/// folders are written and read by run_folder.h, files by files.h.

#include "fleetbed/core/number_text.h"  // format_double(), the numbers of every file
#include "fleetbed/plan/plan_result.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/scenario/scenario.h"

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

/// plan.csv: `vehicle,k,t,x,y,heading,curvature,direction`, one row per waypoint
/// k = 0 ... n + 1. heading is the car's (waypoint_headings(): the chord direction + pi on
/// a reverse segment), curvature waypoint_curvatures(), direction the gear of the segment
/// that leaves waypoint k (1 forward, -1 reverse; the last row repeats the last segment's).
std::string plan_csv(const Scenario& scenario, const PlanResult& plan);

/// Parses plan.csv text: one Trajectory per vehicle in order of first appearance,
/// waypoints by k, dt from the times of waypoints 0 and 1 (1 for a single waypoint), the
/// gears from the direction column (optional: absent means all forward; a value other than
/// 1 or -1 is an error naming the file and line; the last row's is checked, not used). A plan
/// driven forward throughout comes back with empty gears. Heading and curvature are derived, not
/// read. The end headings are not in the file (run_folder.h restores them from
/// report.json). `source` names the file in errors.
RunFileRead<std::vector<Trajectory>> parse_plan_csv(const std::string& text,
                                                    const std::string& source = "plan.csv");

/// convergence.csv: `iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,
/// cost_interference,cost_curvature,cost_speed`, one row per iteration.
std::string convergence_csv(const PlanResult& plan);

/// Parses convergence.csv text (`cost_speed` is read when present: older files lack it).
RunFileRead<std::vector<IterationRecord>> parse_convergence_csv(
    const std::string& text, const std::string& source = "convergence.csv");

/// Parses trace.csv text (`t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd`, the
/// format of trace_csv()), the vehicle given by name and mapped to its index in
/// `vehicle_names`. An unknown name is an error.
RunFileRead<Trace> parse_trace_csv(const std::string& text,
                                   const std::vector<std::string>& vehicle_names,
                                   const std::string& source = "trace.csv");

}  // namespace fleetbed
