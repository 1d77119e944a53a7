#include "check_report.h"

#include <cstdio>
#include <sstream>

namespace fleetbed::app {

nlohmann::json plan_check_json(const PlanVerdict& verdict) {
  nlohmann::json out;
  out["valid"] = verdict.valid();
  out["vehicles_checked"] = verdict.vehicles_checked;
  nlohmann::json counts = nlohmann::json::object();
  for (const PlanViolationKind kind :
       {PlanViolationKind::start_pose, PlanViolationKind::goal_pose, PlanViolationKind::curvature,
        PlanViolationKind::speed, PlanViolationKind::vehicle_overlap,
        PlanViolationKind::obstacle_overlap, PlanViolationKind::wall_overlap})
    counts[plan_violation_name(kind)] = 0;
  nlohmann::json list = nlohmann::json::array();
  for (const PlanViolation& v : verdict.violations) {
    counts[plan_violation_name(v.kind)] = counts[plan_violation_name(v.kind)].get<int>() + 1;
    nlohmann::json entry;
    entry["kind"] = plan_violation_name(v.kind);
    entry["vehicles"] = v.vehicles;
    if (v.kind == PlanViolationKind::obstacle_overlap) entry["obstacle"] = v.obstacle;
    entry["t"] = v.time;
    entry["x"] = v.place.x();
    entry["y"] = v.place.y();
    entry["amount"] = v.amount;
    list.push_back(entry);
  }
  out["violation_counts"] = counts;
  out["violations"] = list;
  return out;
}

std::string plan_check_summary(const PlanVerdict& verdict) {
  std::ostringstream out;
  if (verdict.valid()) {
    out << "plan check: valid (" << verdict.vehicles_checked << " vehicles)\n";
    return out.str();
  }
  out << "plan check: invalid, " << verdict.violations.size() << " violations\n";
  for (const PlanViolation& v : verdict.violations) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "  %-16s t = %8.3f s at (%.3f, %.3f), amount %.4g: ", plan_violation_name(v.kind),
                  v.time, v.place.x(), v.place.y(), v.amount);
    out << line;
    for (std::size_t i = 0; i < v.vehicles.size(); ++i) out << (i ? " and " : "") << v.vehicles[i];
    if (v.obstacle >= 0) out << ", obstacle " << v.obstacle;
    out << '\n';
  }
  return out.str();
}

}  // namespace fleetbed::app
