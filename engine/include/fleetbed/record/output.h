#pragma once
/// \file output.h
/// Files a run writes, always through a temporary name and a rename so that a crash
/// never leaves a half-written file behind.

#include "fleetbed/plan/chomp.h"
#include "fleetbed/scenario/scenario.h"

#include <string>

namespace fleetbed {

/// Writes `contents` to `path` atomically and durably: a temporary file in the same folder
/// is written and fsync()ed, renamed to `path`, then the folder is fsync()ed. Readers see
/// either the old file or the whole new one, also after a crash or a power cut. Safe to call
/// from several threads, also for the same path. Throws std::runtime_error naming `path` on
/// failure; a failure before the rename removes the temporary file and leaves `path` as it
/// was. Costs two fsync() calls: a few milliseconds on a disk.
void write_file_atomic(const std::string& path, const std::string& contents);

/// A fresh temporary name beside `path` (same folder, so a rename stays atomic), unique
/// within this process and across processes: `path.tmp.PID.COUNTER`. For a file another
/// program writes (ffmpeg's video) before commit_file_atomic().
std::string temporary_path(const std::string& path);

/// Makes the finished file `temporary` the file `path`, atomically and durably, like the
/// end of write_file_atomic(): fsync()s its data, renames it to `path` (both in the same
/// folder), then fsync()s the folder. Throws std::runtime_error naming `path` on failure; a
/// failure before the rename removes `temporary` and leaves `path` as it was, a failure of
/// the folder sync leaves the complete `path` in place.
void commit_file_atomic(const std::string& temporary, const std::string& path);

/// fsync()s the folder holding `path`, so that the file's name (a creation, a rename)
/// survives a crash, not only its data. A folder that may not be opened for reading
/// (EACCES) or whose file system cannot sync folders (EINVAL) is skipped: there is no way
/// to do better. Throws std::runtime_error naming `path` otherwise.
void sync_parent_folder(const std::string& path);

/// Creates the folder `dir` and any missing parents (like `mkdir -p`, mode 0755), each new
/// folder synced into its parent (sync_parent_folder), so that files written durably inside
/// do not vanish with their folder in a crash. An existing folder is fine. Throws
/// std::runtime_error naming the folder that could not be created, or `dir` when it exists
/// but is not a folder.
void create_folders(const std::string& dir);

/// plan.csv: `vehicle,k,t,x,y,heading,curvature`, one row per waypoint k = 0 ... n + 1.
std::string plan_csv(const Scenario& scenario, const PlanResult& plan);

/// convergence.csv: `iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,
/// cost_interference,cost_curvature,cost_speed`, one row per iteration.
std::string convergence_csv(const PlanResult& plan);

/// Formats a double with enough digits to read it back bit-identically: the text of
/// printf's "%.17g" in the C locale.
std::string format_double(double value);

/// Appends format_double(value) to `out`, without a temporary string (trace.csv writes nine
/// numbers per sample).
void append_double(std::string& out, double value);

/// The shortest text that reads back as exactly `value` (integers without exponent: "100").
std::string format_shortest(double value);

}  // namespace fleetbed
