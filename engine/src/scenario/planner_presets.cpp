#include "fleetbed/scenario/planner_params.h"

namespace fleetbed {

std::optional<PlannerParams> planner_preset(const std::string& name) {
  if (name == "default") {
    // The struct's defaults are the default preset; docs/planner.md says why each is so.
    PlannerParams p;
    p.preset = "default";
    return p;
  }
  if (name == "thesis2015") {
    // Every constant of the thesis' demonstrations (Table 4.1, section 4.3).
    PlannerParams p;
    p.preset = "thesis2015";
    p.algorithm = PlannerChoice::chomp;
    p.waypoints = 20;
    p.dt = 1.0;
    p.smoothness_weight = 1.0;
    p.interference_weight = 0.4;
    p.curvature_weight = 0.0;
    p.eta = 100.0;
    p.obstacle_cost = CostFunction::cubic;
    p.obstacle_gain = 10.0;
    p.obstacle_range = 4.0;
    p.obstacle_epsilon = 3.0;
    p.interference = InterferenceMethod::obstacle;
    p.interference_frame = InterferenceFrame::first_listed;
    p.interference_cost = CostFunction::cubic;
    p.interference_gain = 1.0;
    p.interference_range = 3.0;
    p.interference_epsilon = 3.0;
    p.distance = DistanceMode::center;
    p.safety_margin = 0.0;
    p.initial = InitialTrajectory::start;
    p.endpoint_headings = false;  // point robots: the thesis fixes positions only
    p.walls = false;              // the thesis' obstacles are its only obstacles
    p.velocity = VelocityScheme::forward;
    p.metric = MetricScaling::total_waypoints;
    p.grad_tolerance = 0.1;
    p.max_iterations = 1000;
    p.grid_cell = 0.0;
    p.min_speed = 1e-3;              // the demo skips |v| < 1e-3 (pixels per step)
    p.interference_side_bias = 0.0;  // the demo's asymmetry is the first-listed frame only
    p.curvature_margin = 1.0;
    p.speed_weight = 0.0;  // the thesis has no speed limit
    p.max_step = 0.0;      // plain covariant steps, no trust region
    return p;
  }
  return std::nullopt;
}

std::vector<std::string> planner_preset_names() { return {"default", "thesis2015"}; }

void select_interference_method(PlannerParams& params, InterferenceMethod method) {
  params.interference = method;
  if (params.preset != "thesis2015") return;
  if (method == InterferenceMethod::unit) {
    params.interference_cost = CostFunction::chomp;
    params.interference_epsilon = 3.0;
  } else {
    params.interference_cost = CostFunction::cubic;
    params.interference_gain = 1.0;
    params.interference_range = 3.0;
  }
}

}  // namespace fleetbed
