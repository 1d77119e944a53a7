// results.csv: one row per run, its text form and its reading back (docs/batch.md lists
// the columns).
#include "fleetbed/sim/batch.h"

#include "fleetbed/record/csv.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/output.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace fleetbed::sim {
namespace {

constexpr const char* kColumns[] = {"index",
                                    "scenario",
                                    "seed",
                                    "vehicles",
                                    "success",
                                    "status",
                                    "collisions",
                                    "vehicle_vehicle",
                                    "vehicle_obstacle",
                                    "vehicle_wall",
                                    "goals_reached",
                                    "vehicles_succeeded",
                                    "vehicles_collided",
                                    "vehicles_timed_out",
                                    "vehicles_heading_off",
                                    "makespan",
                                    "flowtime",
                                    "min_vehicle_separation",
                                    "min_obstacle_clearance",
                                    "plan_valid",
                                    "plan_violations",
                                    "plan_curvature_violations",
                                    "steer_saturation_s",
                                    "planner_status",
                                    "planner_iterations",
                                    "plan_wall_s",
                                    "sim_wall_s",
                                    "checksum"};
constexpr std::size_t kColumnCount = sizeof kColumns / sizeof kColumns[0];

/// The header of results.csv before the vehicles' outcomes and the plan checker's verdict
/// (its plan_violations counted waypoints): recognised only to refuse it clearly.
constexpr const char* kHeaderBeforeOutcomes =
    "index,scenario,seed,vehicles,success,status,collisions,vehicle_vehicle,vehicle_obstacle,"
    "vehicle_wall,goals_reached,min_vehicle_separation,min_obstacle_clearance,plan_violations,"
    "steer_saturation_s,planner_status,planner_iterations,plan_wall_s,sim_wall_s,checksum";

/// The last column: FNV-1a (64 bit) of the row's text before it, as 16 hex digits. A row
/// edited by hand (or by a disk) no longer matches, and --resume and merge refuse it.
std::string row_checksum(const std::string& fields) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : fields) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string optional_double(const std::optional<double>& v) {
  return v ? format_double(*v) : std::string();
}

/// Wall times vary from run to run; six digits are plenty.
std::string wall_time(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", seconds);
  return buf;
}

bool parse_long(const std::string& text, long& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtol(text.c_str(), &end, 10);
  return *end == '\0' && errno == 0;
}

bool parse_int(const std::string& text, int& out) {
  long v = 0;
  if (!parse_long(text, v) || v < -2147483647L || v > 2147483647L) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

}  // namespace

bool RunRow::planner_failed() const {
  return status == "plan_failed" || planner_status == "diverged" ||
         planner_status == "invalid_input" || planner_status == "failed";
}

std::string results_csv_header() {
  std::string header;
  for (std::size_t i = 0; i < kColumnCount; ++i)
    header += (i ? "," : "") + std::string(kColumns[i]);
  return header;
}

std::string format_row(const RunRow& r) {
  std::ostringstream out;
  out << r.index << ',' << csv_cell(r.scenario) << ','
      << (r.seed ? std::to_string(*r.seed) : std::string()) << ',' << r.vehicles << ','
      << (r.success ? 1 : 0) << ',' << csv_cell(r.status) << ',' << r.collisions << ','
      << r.vehicle_vehicle << ',' << r.vehicle_obstacle << ',' << r.vehicle_wall << ','
      << r.goals_reached << ',' << r.vehicles_succeeded << ',' << r.vehicles_collided << ','
      << r.vehicles_timed_out << ',' << r.vehicles_heading_off << ',' << optional_double(r.makespan)
      << ',' << optional_double(r.flowtime) << ',' << optional_double(r.min_vehicle_separation)
      << ',' << optional_double(r.min_obstacle_clearance) << ','
      << (r.plan_valid ? (*r.plan_valid ? "1" : "0") : "") << ',' << r.plan_violations << ','
      << r.plan_curvature_violations << ',' << format_double(r.steer_saturation_s) << ','
      << csv_cell(r.planner_status) << ',' << r.planner_iterations << ','
      << wall_time(r.plan_wall_s) << ',' << wall_time(r.sim_wall_s);
  const std::string fields = out.str();
  return fields + ',' + row_checksum(fields) + '\n';
}

std::optional<std::string> parse_row(const std::string& line, RunRow& r) {
  std::vector<std::string> f;
  if (!split_csv_line(line, f)) return std::string("unterminated quote");
  if (f.size() != kColumnCount)
    return "expected " + std::to_string(kColumnCount) + " columns, found " +
           std::to_string(f.size());
  if (f.back() != row_checksum(line.substr(0, line.rfind(','))))
    return "checksum " + f.back() + " does not match the row (edited or corrupted)";
  r = RunRow{};
  auto bad = [&](std::size_t column) {
    return std::string("bad value '") + f[column] + "' in column " + kColumns[column];
  };
  if (!parse_long(f[0], r.index) || r.index < 0) return bad(0);
  r.scenario = f[1];
  if (!f[2].empty()) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long seed = std::strtoull(f[2].c_str(), &end, 10);
    if (*end != '\0' || errno != 0 || f[2][0] == '-') return bad(2);
    r.seed = seed;
  }
  if (!parse_int(f[3], r.vehicles)) return bad(3);
  if (f[4] != "0" && f[4] != "1") return bad(4);
  r.success = f[4] == "1";
  r.status = f[5];
  int* counts[] = {&r.collisions,        &r.vehicle_vehicle,    &r.vehicle_obstacle,
                   &r.vehicle_wall,      &r.goals_reached,      &r.vehicles_succeeded,
                   &r.vehicles_collided, &r.vehicles_timed_out, &r.vehicles_heading_off};
  for (std::size_t k = 0; k < 9; ++k)
    if (!parse_int(f[6 + k], *counts[k])) return bad(6 + k);
  std::optional<double>* optionals[] = {&r.makespan, &r.flowtime, &r.min_vehicle_separation,
                                        &r.min_obstacle_clearance};
  for (std::size_t k = 0; k < 4; ++k) {
    if (f[15 + k].empty()) continue;
    double v = 0.0;
    if (!parse_double(f[15 + k], v)) return bad(15 + k);
    *optionals[k] = v;
  }
  if (f[19] == "0" || f[19] == "1")
    r.plan_valid = f[19] == "1";
  else if (!f[19].empty())
    return bad(19);
  if (!parse_int(f[20], r.plan_violations)) return bad(20);
  if (!parse_int(f[21], r.plan_curvature_violations)) return bad(21);
  if (!parse_double(f[22], r.steer_saturation_s)) return bad(22);
  r.planner_status = f[23];
  if (!parse_int(f[24], r.planner_iterations)) return bad(24);
  if (!parse_double(f[25], r.plan_wall_s)) return bad(25);
  if (!parse_double(f[26], r.sim_wall_s)) return bad(26);
  return std::nullopt;
}

RunRow make_row(long index, const std::string& scenario_id, std::optional<std::uint64_t> seed,
                const RunResult& run) {
  RunRow r;
  r.index = index;
  r.scenario = scenario_id;
  r.seed = seed;
  r.vehicles = static_cast<int>(run.vehicles.size());
  r.success = run.success;
  r.status = enum_name(run.status);
  r.collisions = static_cast<int>(run.collisions.size());
  r.vehicle_vehicle = run.collision_count(CollisionKind::vehicle_vehicle);
  r.vehicle_obstacle = run.collision_count(CollisionKind::vehicle_obstacle);
  r.vehicle_wall = run.collision_count(CollisionKind::vehicle_wall);
  bool all_arrived = !run.vehicles.empty();
  double makespan = 0.0, flowtime = 0.0;
  for (const VehicleMetrics& v : run.vehicles) {
    const auto has = [&](VehicleFailure f) {
      return std::find(v.outcome.failures.begin(), v.outcome.failures.end(), f) !=
             v.outcome.failures.end();
    };
    r.goals_reached += v.reached_goal ? 1 : 0;
    r.vehicles_succeeded += v.outcome.succeeded() ? 1 : 0;
    r.vehicles_collided += v.outcome.collisions > 0 ? 1 : 0;
    r.vehicles_timed_out += has(VehicleFailure::timeout) ? 1 : 0;
    r.vehicles_heading_off += has(VehicleFailure::heading) ? 1 : 0;
    r.steer_saturation_s += v.steer_saturation_s;
    all_arrived = all_arrived && v.reached_goal;
    makespan = std::max(makespan, v.time_to_goal);
    flowtime += v.time_to_goal;
  }
  if (all_arrived) {
    r.makespan = makespan;
    r.flowtime = flowtime;
  }
  if (run.plan_check) {
    r.plan_valid = run.plan_check->valid();
    r.plan_violations = static_cast<int>(run.plan_check->violations.size());
    for (const PlanViolation& v : run.plan_check->violations)
      r.plan_curvature_violations += v.kind == PlanViolationKind::curvature ? 1 : 0;
  }
  r.min_vehicle_separation = run.min_vehicle_separation;
  r.min_obstacle_clearance = run.min_obstacle_clearance;
  r.planner_status = enum_name(run.plan.status);
  r.planner_iterations = run.plan.iterations;
  r.plan_wall_s = run.profile.plan_s;
  r.sim_wall_s = std::max(0.0, run.profile.total_s - run.profile.plan_s);
  return r;
}

RunRow generator_failed_row(long index, const std::string& scenario_id, std::uint64_t seed,
                            int vehicles) {
  RunRow r;
  r.index = index;
  r.scenario = scenario_id;
  r.seed = seed;
  r.vehicles = vehicles;
  r.status = "generator_failed";
  return r;
}

RunRow invalid_instance_row(long index, const std::string& scenario_id,
                            std::optional<std::uint64_t> seed, int vehicles) {
  RunRow r;
  r.index = index;
  r.scenario = scenario_id;
  r.seed = seed;
  r.vehicles = vehicles;
  r.status = "invalid_instance";
  return r;
}

RunRow without_wall_times(RunRow row) {
  row.plan_wall_s = 0.0;
  row.sim_wall_s = 0.0;
  return row;
}

bool operator==(const RunRow& a, const RunRow& b) { return format_row(a) == format_row(b); }

ResultsFile read_results_csv(const std::string& path) {
  ResultsFile file;
  const std::optional<std::string> contents = read_file_if_exists(path);
  if (!contents) return file;
  const std::string& text = *contents;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    const std::size_t newline = text.find('\n', pos);
    if (newline == std::string::npos) {
      // A row cut by a kill mid-write: never complete, so drop it; --resume reruns that run.
      file.dropped_partial_line = true;
      break;
    }
    ++line_number;
    const std::string line = text.substr(pos, newline - pos);
    if (line_number == 1) {
      if (line == kHeaderBeforeOutcomes)
        throw BatchInputError(path +
                              ":1: written by an older fleetbed, before the vehicles' outcomes "
                              "and the plan checker's verdict were columns; rerun that batch "
                              "into a new folder");
      if (line != results_csv_header())
        throw BatchInputError(path + ":1: not a fleetbed results.csv (unexpected header)");
    } else {
      RunRow row;
      if (auto error = parse_row(line, row))
        throw BatchInputError(path + ":" + std::to_string(line_number) + ": " + *error);
      file.rows.push_back(std::move(row));
    }
    pos = newline + 1;
    file.complete_bytes = pos;
  }
  return file;
}

std::string results_csv_text(const std::vector<RunRow>& rows) {
  std::string text = results_csv_header() + "\n";
  for (const RunRow& r : rows) text += format_row(r);
  return text;
}

}  // namespace fleetbed::sim
