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

}  // namespace

nlohmann::json batch_summary(std::vector<RunRow> rows, const nlohmann::json& manifest,
                             long expected_runs) {
  std::sort(rows.begin(), rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  auto all = [](const RunRow&) { return true; };
  auto executed = [](const RunRow& r) { return r.executed(); };

  nlohmann::json s;
  s["runs"] = rows.size();
  s["expected_runs"] = expected_runs;
  s["complete"] = static_cast<long>(rows.size()) == expected_runs;
  s["executed_runs"] = std::count_if(rows.begin(), rows.end(), executed);
  s["collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.collided(); }));
  s["vehicle_vehicle_collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.vehicle_vehicle > 0; }));
  s["vehicle_obstacle_collision"] = proportion_json(
      share(rows, executed, [](const RunRow& r) { return r.vehicle_obstacle > 0; }));
  s["vehicle_wall_collision"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.vehicle_wall > 0; }));
  s["success"] = proportion_json(share(rows, all, [](const RunRow& r) { return r.success; }));
  s["plan_turning_radius_violation"] =
      proportion_json(share(rows, executed, [](const RunRow& r) { return r.plan_violations > 0; }));
  s["steer_saturation"] = proportion_json(
      share(rows, executed, [](const RunRow& r) { return r.steer_saturation_s > 0.0; }));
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
    if (r.status != "generator_failed") {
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
