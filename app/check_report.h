#pragma once
// The plan checker's verdict as lines for the terminal (its JSON form is
// plan_verdict_json() in fleetbed/record/run_folder.h).

#include "fleetbed/plan/plan_check.h"

#include <string>

namespace fleetbed::app {

/// "plan check: valid" or "plan check: invalid, N violations" and one line per violation.
std::string plan_check_summary(const PlanVerdict& verdict);

}  // namespace fleetbed::app
