#include "check_report.h"

#include <cstdio>
#include <sstream>

namespace fleetbed::app {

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
