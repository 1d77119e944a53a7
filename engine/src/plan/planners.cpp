#include "fleetbed/plan/planners.h"

#include "fleetbed/plan/chomp.h"
#include "fleetbed/plan/search_chomp.h"
#include "fleetbed/plan/search_planner.h"

namespace fleetbed {

PlanResult plan_scenario(const Scenario& scenario, PlannerChoice planner) {
  switch (planner) {
    case PlannerChoice::chomp:
      return plan_chomp(scenario);
    case PlannerChoice::straight:
      return plan_straight(scenario);
    case PlannerChoice::search:
      return plan_search(scenario);
    case PlannerChoice::search_chomp:
      return plan_search_chomp(scenario);
    case PlannerChoice::external:
      break;
  }
  PlanResult none;
  none.status = PlannerStatus::invalid_input;
  none.message = "an external plan has no planner to call: run a plan file instead";
  return none;
}

}  // namespace fleetbed
