#include "run_report.h"

#include "fleetbed/sim/run_report.h"
#include "report.h"

namespace fleetbed::app {

nlohmann::json run_report(const Scenario& scenario, const sim::RunResult& run) {
  nlohmann::json report;
  report["scenario"] = scenario.name;
  report["planner_choice"] = enum_name(run.planner);
  report["planner"] = planner_section(scenario, run.plan);
  report["plan"] = plan_section(scenario, run.plan);
  nlohmann::json execution = sim::execution_report(scenario, run);
  nlohmann::json vehicles = plan_vehicle_entries(scenario, run.plan);
  const nlohmann::json& measured = execution["vehicles"];
  for (size_t i = 0; i < vehicles.size() && i < measured.size(); ++i)
    for (const auto& item : measured[i].items()) vehicles[i][item.key()] = item.value();
  if (vehicles.empty()) vehicles = measured;  // nothing was planned: only what the run knows
  execution.erase("vehicles");
  for (const auto& item : execution.items()) report[item.key()] = item.value();
  report["vehicles"] = vehicles;
  report["timing"] = sim::timing_report(run);
  return report;
}

}  // namespace fleetbed::app
