#pragma once
/// \file planner_params.h
/// Settings of the planners and their presets (`default`: the search planner;
/// `thesis2015`: multi-vehicle CHOMP exactly as the thesis' demonstrations).

#include "fleetbed/core/fields.h"

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// Which planner makes a scenario's plan (`planner.algorithm`, `--planner`), or none.
enum class PlannerChoice {
  chomp,         ///< plan_chomp(): multi-vehicle CHOMP with the scenario's planner settings
  straight,      ///< plan_straight(): the baseline, straight lines at constant speed
  external,      ///< a plan made elsewhere, read from a file; never a scenario's algorithm
  search,        ///< plan_search(): space-time hybrid A* per vehicle, prioritised (no CHOMP)
  search_chomp,  ///< plan_search_chomp(): plan_search(), then a feasible CHOMP stage
};

template <>
struct EnumTable<PlannerChoice> {
  static constexpr std::array<std::pair<PlannerChoice, const char*>, 5> entries{
      {{PlannerChoice::chomp, "chomp"},
       {PlannerChoice::straight, "straight"},
       {PlannerChoice::external, "external"},
       {PlannerChoice::search, "search"},
       {PlannerChoice::search_chomp, "search-chomp"}}};
};

/// Cost of a distance d (thesis eq. 3.12, 3.13).
enum class CostFunction {
  cubic,  ///< k D/3 (1 - d/D)^3 for 0 < d < D, else 0
  chomp,  ///< -d + eps/2 for d < 0, (d - eps)^2 / (2 eps) for 0 <= d <= eps, else 0
};

/// How two vehicles' waypoints of the same time index repel each other (thesis 3.3.1).
enum class InterferenceMethod {
  unit,      ///< c'(d) along the unit vector between the waypoints (eq. 3.16-3.18)
  obstacle,  ///< the other vehicle treated as an obstacle (eq. 3.19)
};

/// Frame in which the `obstacle` interference gradient of a pair is computed.
enum class InterferenceFrame {
  first_listed,  ///< the thesis demo: once, in the first-listed vehicle's frame, +/- to the pair
  own,           ///< each vehicle in its own frame (symmetric; stalls on symmetric cases)
};

/// What obstacle and interference distances are measured to.
enum class DistanceMode {
  center,   ///< the obstacle's centre, vehicles as points (the thesis)
  surface,  ///< signed distance to the obstacle surface and between vehicle footprints
};

/// The trajectory the optimisation starts from.
enum class InitialTrajectory {
  start,  ///< every waypoint at the start (the thesis)
  line,   ///< straight line from start to goal at constant speed (the CHOMP paper)
  route,  ///< the straight line where it is clear of obstacles, else a grid route around them
};

/// Finite difference used for a waypoint's velocity in the obstacle term.
enum class VelocityScheme {
  forward,  ///< (q_{t+1} - q_t) / dt, as the thesis
  central,  ///< (q_{t+1} - q_{t-1}) / (2 dt)
};

/// Scaling of the smoothness metric A.
enum class MetricScaling {
  total_waypoints,  ///< 1 / (dt^2 (N + 1)), N free waypoints over all vehicles (thesis demo)
  per_vehicle,      ///< 1 / (dt^2 (n + 1)), n free waypoints of one vehicle (DESIGN eq.)
};

template <>
struct EnumTable<CostFunction> {
  static constexpr std::array<std::pair<CostFunction, const char*>, 2> entries{
      {{CostFunction::cubic, "cubic"}, {CostFunction::chomp, "chomp"}}};
};
template <>
struct EnumTable<InterferenceMethod> {
  static constexpr std::array<std::pair<InterferenceMethod, const char*>, 2> entries{
      {{InterferenceMethod::unit, "unit"}, {InterferenceMethod::obstacle, "obstacle"}}};
};
template <>
struct EnumTable<InterferenceFrame> {
  static constexpr std::array<std::pair<InterferenceFrame, const char*>, 2> entries{
      {{InterferenceFrame::first_listed, "first_listed"}, {InterferenceFrame::own, "own"}}};
};
template <>
struct EnumTable<DistanceMode> {
  static constexpr std::array<std::pair<DistanceMode, const char*>, 2> entries{
      {{DistanceMode::center, "center"}, {DistanceMode::surface, "surface"}}};
};
template <>
struct EnumTable<InitialTrajectory> {
  static constexpr std::array<std::pair<InitialTrajectory, const char*>, 3> entries{
      {{InitialTrajectory::start, "start"},
       {InitialTrajectory::line, "line"},
       {InitialTrajectory::route, "route"}}};
};
template <>
struct EnumTable<VelocityScheme> {
  static constexpr std::array<std::pair<VelocityScheme, const char*>, 2> entries{
      {{VelocityScheme::forward, "forward"}, {VelocityScheme::central, "central"}}};
};
template <>
struct EnumTable<MetricScaling> {
  static constexpr std::array<std::pair<MetricScaling, const char*>, 2> entries{
      {{MetricScaling::total_waypoints, "total_waypoints"},
       {MetricScaling::per_vehicle, "per_vehicle"}}};
};

/// Every setting of the planner. Defaults here are those of the `default` preset; see
/// planner_preset() for `thesis2015`. Distances in metres, times in seconds. The CHOMP
/// settings below `algorithm` are those of plan_chomp() and of search-chomp's CHOMP stage.
struct PlannerParams {
  std::string preset = "default";  ///< the preset these values started from
  /// The planner that plans the scenario (never external: a plan file is run by --plan).
  PlannerChoice algorithm = PlannerChoice::search;
  int waypoints = 40;                  ///< n, free waypoints per vehicle
  double dt = 0.0;                     ///< s between waypoints; 0 = choose from distance and speed
  double cruise_speed_fraction = 0.6;  ///< auto dt: fraction of max_speed the slowest vehicle needs
  double smoothness_weight = 1.0;      ///< lambda
  double interference_weight = 1.0;    ///< mu
  double curvature_weight = 100.0;     ///< rho, weight of the turning-radius term
  double eta = 100.0;                  ///< step regulariser: xi -= (1/eta) A^-1 grad U
  CostFunction obstacle_cost = CostFunction::cubic;
  double obstacle_gain = 1.0;     ///< k of the cubic cost
  double obstacle_range = 1.0;    ///< D of the cubic cost, m
  double obstacle_epsilon = 1.0;  ///< epsilon of the chomp cost, m
  InterferenceMethod interference = InterferenceMethod::unit;
  InterferenceFrame interference_frame = InterferenceFrame::first_listed;
  CostFunction interference_cost = CostFunction::cubic;
  double interference_gain = 1.0;     ///< k of the cubic interference cost
  double interference_range = 1.0;    ///< D of the cubic interference cost, m
  double interference_epsilon = 1.0;  ///< epsilon of the chomp interference cost, m
  DistanceMode distance = DistanceMode::surface;
  double safety_margin = 0.2;  ///< m subtracted from every surface distance
  InitialTrajectory initial = InitialTrajectory::route;
  bool endpoint_headings =
      true;  ///< car-like vehicles leave along the start and arrive along the goal heading
  bool goal_heading_arc = false;  ///< with endpoint_headings: hold the arc into the goal heading to
                                  ///< the curvature limit too
  bool walls = true;  ///< the world's walls repel waypoints like obstacles (surface distance only)
  VelocityScheme velocity = VelocityScheme::forward;
  MetricScaling metric = MetricScaling::per_vehicle;
  double grad_tolerance = 0.01;  ///< stop when ||grad U|| falls below
  int max_iterations = 1000;     ///< stop after this many iterations
  double grid_cell = 0.0;        ///< m, cell of the pair-search grid; 0 = from the ranges
  double min_speed = 1e-3;       ///< m/s, waypoints slower than this get no obstacle-type gradient
  double interference_side_bias = 0.3;  ///< push to each vehicle's right near another one (0 = off)
  double curvature_margin = 0.9;        ///< share of kappa_max the curvature term tolerates
  double speed_weight = 100.0;          ///< sigma, weight of the speed-limit term (0 = off)
  double max_step = 0.02;  ///< m, largest waypoint move per iteration (trust region); 0 = unlimited
};

/// Ranges the loader enforces on the planner section (scenarios/README.md, Limits).
namespace limits {
/// Free waypoints per vehicle: the presets use 20 and 40; memory and time per iteration
/// grow with vehicles x waypoints.
inline constexpr int kMaxWaypoints = 10000;
/// Planner iterations: the presets stop after 1000.
inline constexpr int kMaxPlannerIterations = 100000;
}  // namespace limits

/// The named presets (`default`, `thesis2015`), or nullopt for an unknown name.
std::optional<PlannerParams> planner_preset(const std::string& name);

/// Names accepted by planner_preset().
std::vector<std::string> planner_preset_names();

/// Chooses the interference method. Under `thesis2015` the method also brings the cost the
/// thesis paired with it (`unit`: chomp cost, eps = 3; `obstacle`: cubic cost, k = 1, D = 3);
/// other presets keep their interference cost. The loader calls this for an `interference`
/// key given without `interference_cost`, and so does `--interference`.
void select_interference_method(PlannerParams& params, InterferenceMethod method);

/// Visits every scenario key of the planner section except `preset` (see fields.h).
template <class V>
void visit_fields(PlannerParams& p, V&& v) {
  v("algorithm", p.algorithm,
    "planner: search (hybrid A*), search-chomp (hybrid A*, then CHOMP), chomp or straight "
    "(external names a plan read from a file, never a scenario's planner)");
  v("waypoints", p.waypoints, "free waypoints per vehicle (n)");
  v("dt", p.dt, "s between waypoints; 0 chooses it from the distance and the vehicles' speed");
  v("cruise_speed_fraction", p.cruise_speed_fraction,
    "with dt 0: share of max_speed the slowest vehicle needs");
  v("smoothness_weight", p.smoothness_weight, "lambda, weight of the smoothness term");
  v("interference_weight", p.interference_weight, "mu, weight of the interference term");
  v("curvature_weight", p.curvature_weight, "rho, weight of the turning-radius term");
  v("eta", p.eta, "step regulariser: xi -= (1/eta) A^-1 grad U");
  v("obstacle_cost", p.obstacle_cost, "cost function of the obstacle distance");
  v("obstacle_gain", p.obstacle_gain, "k of the cubic obstacle cost");
  v("obstacle_range", p.obstacle_range, "m, D of the cubic obstacle cost");
  v("obstacle_epsilon", p.obstacle_epsilon, "m, epsilon of the chomp obstacle cost");
  v("interference", p.interference, "interference method between vehicles");
  v("interference_frame", p.interference_frame, "frame of the obstacle-method pair gradient");
  v("interference_cost", p.interference_cost, "cost function of the distance between vehicles");
  v("interference_gain", p.interference_gain, "k of the cubic interference cost");
  v("interference_range", p.interference_range, "m, D of the cubic interference cost");
  v("interference_epsilon", p.interference_epsilon, "m, epsilon of the chomp interference cost");
  v("distance", p.distance, "what distances are measured to");
  v("safety_margin", p.safety_margin, "m subtracted from every surface distance");
  v("initial", p.initial, "initial trajectory");
  v("walls", p.walls, "with surface distances: the world's bounds repel the plan like obstacles");
  v("endpoint_headings", p.endpoint_headings,
    "car-like vehicles: plan the start and goal headings (the arc from the start heading in the "
    "curvature term, virtual waypoints in the smoothness metric, heading-aware initial route)");
  v("goal_heading_arc", p.goal_heading_arc,
    "with endpoint_headings: the curvature term holds the arc into the goal heading (tangent to it "
    "through the last waypoint) to the limit, as the start's; false: the Menger curvature through "
    "the virtual waypoint past the goal, about half that arc");
  v("velocity", p.velocity, "finite difference for waypoint velocity");
  v("metric", p.metric, "scaling of the smoothness metric");
  v("grad_tolerance", p.grad_tolerance, "stop when ||grad U|| falls below this");
  v("max_iterations", p.max_iterations, "stop after this many iterations");
  v("grid_cell", p.grid_cell, "m, cell size of the pair-search grid; 0 chooses it");
  v("min_speed", p.min_speed, "m/s, slower waypoints get no obstacle or obstacle-method gradient");
  v("interference_side_bias", p.interference_side_bias,
    "push to each vehicle's own right near another vehicle (keep-right rule); 0 = off");
  v("curvature_margin", p.curvature_margin,
    "share of the model's kappa_max the curvature term tolerates");
  v("speed_weight", p.speed_weight,
    "sigma, weight of the speed-limit term (penalises steps faster than the model's max_speed); 0 "
    "= off");
  v("max_step", p.max_step,
    "m, largest waypoint move per iteration (the whole step is scaled down); 0 = unlimited");
}

}  // namespace fleetbed
