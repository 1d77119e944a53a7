// summary.json of a batch: rates with Wilson intervals and time quantiles, computed from
// the rows in index order so that it does not depend on which run finished first.
#include "fleetbed/sim/batch.h"

#include <algorithm>
#include <map>

namespace fleetbed::sim {

nlohmann::json proportion_json(const Proportion& p) {
  return nlohmann::json{
      {"count", p.count}, {"runs", p.runs}, {"rate", p.rate}, {"wilson95", {p.lower, p.upper}}};
}

namespace {

nlohmann::json quantiles_json(const Quantiles& q) {
  return nlohmann::json{
      {"p50", q.p50}, {"p90", q.p90}, {"p99", q.p99}, {"max", q.max}, {"mean", q.mean}};
}

/// The share of `rows` (those passing `among`) for which `counted` holds, with its interval.
template <class Among, class Counted>
Proportion share(const std::vector<RunRow>& rows, Among among, Counted counted) {
  long runs = 0, count = 0;
  for (const RunRow& r : rows) {
    if (!among(r)) continue;
    ++runs;
    count += counted(r) ? 1 : 0;
  }
  return wilson_interval(count, runs);
}

/// The share of the vehicles of `rows` (those passing `among`) that `counted` (a number of
/// vehicles per row) covers, with its interval. The vehicles of one run are not independent
/// trials: the interval is narrower than the truth when failures come in groups.
template <class Among, class Counted>
Proportion vehicle_share(const std::vector<RunRow>& rows, Among among, Counted counted) {
  long vehicles = 0, count = 0;
  for (const RunRow& r : rows) {
    if (!among(r)) continue;
    vehicles += r.vehicles;
    count += counted(r);
  }
  return wilson_interval(count, vehicles);
}

/// Quantiles of a time of the successful runs, or null without any.
template <class Time>
nlohmann::json successful_quantiles(const std::vector<RunRow>& rows, Time time) {
  std::vector<double> values;
  for (const RunRow& r : rows)
    if (r.success && time(r)) values.push_back(*time(r));
  return values.empty() ? nlohmann::json() : quantiles_json(summarize_values(values));
}

}  // namespace

nlohmann::json batch_summary(std::vector<RunRow> rows, const nlohmann::json& manifest,
                             long expected_runs) {
  std::sort(rows.begin(), rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  // An invalid instance is outside every rate: counted apart, it is in neither "all" nor
  // "executed".
  auto all = [](const RunRow& r) { return !r.invalid_instance(); };
  auto executed = [](const RunRow& r) { return r.executed(); };
  auto planned_valid = [](const RunRow& r) { return r.executed() && r.plan_valid.value_or(false); };

  nlohmann::json s;
  s["runs"] = rows.size();
  s["expected_runs"] = expected_runs;
  s["complete"] = static_cast<long>(rows.size()) == expected_runs;
  s["executed_runs"] = std::count_if(rows.begin(), rows.end(), executed);
  s["invalid_instances"] =
      std::count_if(rows.begin(), rows.end(), [](const RunRow& r) { return r.invalid_instance(); });
  s["collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.collided(); }));
  s["vehicle_vehicle_collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.vehicle_vehicle > 0; }));
  s["vehicle_obstacle_collision"] = proportion_json(
      share(rows, executed, [](const RunRow& r) { return r.vehicle_obstacle > 0; }));
  s["vehicle_wall_collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.vehicle_wall > 0; }));
  s["success"] = proportion_json(share(rows, all, [](const RunRow& r) { return r.success; }));
  s["timeout"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.timed_out(); }));
  s["per_vehicle"] = {
      {"success", proportion_json(vehicle_share(
                      rows, executed, [](const RunRow& r) { return r.vehicles_succeeded; }))},
      {"collision", proportion_json(vehicle_share(
                        rows, executed, [](const RunRow& r) { return r.vehicles_collided; }))},
      {"timeout", proportion_json(vehicle_share(
                      rows, executed, [](const RunRow& r) { return r.vehicles_timed_out; }))},
      {"heading_off", proportion_json(vehicle_share(rows, executed, [](const RunRow& r) {
         return r.vehicles_heading_off;
       }))}};
  s["plan_valid"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.plan_valid == true; }));
  s["plan_turning_radius_violation"] = proportion_json(
      share(rows, executed, [](const RunRow& r) { return r.plan_curvature_violations > 0; }));
  s["plan_valid_collided"] =
      proportion_json(share(rows, planned_valid, [](const RunRow& r) { return r.collided(); }));
  s["steer_saturation"] = proportion_json(
      share(rows, executed, [](const RunRow& r) { return r.steer_saturation_s > 0.0; }));
  s["makespan_s"] = successful_quantiles(rows, [](const RunRow& r) { return r.makespan; });
  s["flowtime_s"] = successful_quantiles(rows, [](const RunRow& r) { return r.flowtime; });
  s["planner_failures"] =
      std::count_if(rows.begin(), rows.end(), [](const RunRow& r) { return r.planner_failed(); });
  s["generator_failures"] = std::count_if(
      rows.begin(), rows.end(), [](const RunRow& r) { return r.status == "generator_failed"; });

  std::map<std::string, long> planner_status, run_status;
  std::vector<double> separations, planning, simulation;
  for (const RunRow& r : rows) {
    if (!r.planner_status.empty()) ++planner_status[r.planner_status];
    ++run_status[r.status];
    if (r.min_vehicle_separation) separations.push_back(*r.min_vehicle_separation);
    if (r.status != "generator_failed" && !r.invalid_instance()) {
      planning.push_back(r.plan_wall_s);
      simulation.push_back(r.sim_wall_s);
    }
  }
  s["planner_status"] = planner_status;
  s["run_status"] = run_status;
  if (separations.empty()) {
    s["min_vehicle_separation"] = nullptr;
  } else {
    s["min_vehicle_separation"] = {
        {"min", *std::min_element(separations.begin(), separations.end())},
        {"p10", quantile(separations, 0.1)},
        {"p50", quantile(separations, 0.5)}};
  }
  s["batch"] = manifest;
  s["timing"] = {{"planning_s", quantiles_json(summarize_values(planning))},
                 {"simulation_s", quantiles_json(summarize_values(simulation))}};
  return s;
}

}  // namespace fleetbed::sim
