#pragma once
// The plan checker's verdict as JSON (`fleetbed check --json`, report.json's `plan_check`)
// and as lines for the terminal.

#include "fleetbed/plan/plan_check.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fleetbed::app {

/// {"valid", "vehicles_checked", "violation_counts": {kind: n}, "violations": [{kind,
/// vehicles, obstacle (obstacle_overlap only), t, x, y, amount}]}.
nlohmann::json plan_check_json(const PlanVerdict& verdict);

/// "plan check: valid" or "plan check: invalid, N violations" and one line per violation.
std::string plan_check_summary(const PlanVerdict& verdict);

}  // namespace fleetbed::app
