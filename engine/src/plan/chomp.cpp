#include "fleetbed/plan/chomp.h"

#include "plan/banded_solver.h"
#include "plan/chomp_problem.h"
#include "plan/chomp_terms.h"
#include "plan/wall_clock.h"

#include <chrono>
#include <cmath>

namespace fleetbed {

namespace {

// The changing state of a run (STYLE.md item 4): trajectory, gradients, buffers.
struct ChompState {
  Waypoints xi;
  Waypoints directions;
  Waypoints gradient;
  Waypoints term_gradient;
  Waypoints step;
  InterferenceScratch interference;
};

// Evaluates U and grad U at state.xi into state.gradient (DESIGN.md, Objective).
IterationRecord evaluate_objective(const ChompProblem& problem, ChompState& state,
                                   PlannerProfile& profile) {
  const PlannerParams& p = problem.params;
  IterationRecord record;
  // Footprint directions, held fixed by every term.
  waypoint_directions(problem, state.xi, state.directions);
  // Smoothness (exact gradient A xi + b).
  auto t0 = Clock::now();
  record.cost_smooth = smoothness_term(problem, state.xi, state.gradient);
  state.gradient *= p.smoothness_weight;
  profile.smoothness_s += seconds_since(t0);
  // Obstacles (functional gradient, eq. 3.10).
  t0 = Clock::now();
  record.cost_obstacle = obstacle_term(problem, state.xi, state.directions, state.term_gradient);
  state.gradient += state.term_gradient;
  profile.obstacle_s += seconds_since(t0);
  // Interference between vehicles at equal time index.
  t0 = Clock::now();
  if (p.interference_weight > 0.0) {
    record.cost_interference = interference_term(problem, state.xi, state.directions,
                                                 state.interference, state.term_gradient);
    state.gradient += p.interference_weight * state.term_gradient;
    profile.close_pairs += state.interference.pair_count;
  }
  profile.interference_s += seconds_since(t0);
  // Turning radius.
  t0 = Clock::now();
  if (p.curvature_weight > 0.0) {
    record.cost_curvature = curvature_term(problem, state.xi, state.term_gradient);
    state.gradient += p.curvature_weight * state.term_gradient;
  }
  // Speed limit (counted with the curvature phase).
  if (p.speed_weight > 0.0) {
    record.cost_speed = speed_term(problem, state.xi, state.term_gradient);
    state.gradient += p.speed_weight * state.term_gradient;
  }
  profile.curvature_s += seconds_since(t0);
  record.cost_total = record.cost_obstacle + p.smoothness_weight * record.cost_smooth +
                      p.interference_weight * record.cost_interference +
                      p.curvature_weight * record.cost_curvature +
                      p.speed_weight * record.cost_speed;
  record.grad_norm = state.gradient.norm();
  return record;
}

bool finite_record(const IterationRecord& r) {
  return std::isfinite(r.grad_norm) && std::isfinite(r.cost_total) &&
         std::isfinite(r.cost_smooth) && std::isfinite(r.cost_obstacle) &&
         std::isfinite(r.cost_interference) && std::isfinite(r.cost_curvature) &&
         std::isfinite(r.cost_speed);
}

// Waypoints beyond this (m) are a blow-up even while still finite.
constexpr double kDivergedCoordinate = 1e12;

std::vector<Trajectory> trajectories_of(const Scenario& scenario, const ChompProblem& problem,
                                        const Waypoints& xi) {
  std::vector<Trajectory> out;
  for (int r = 0; r < problem.vehicles; ++r) {
    Trajectory tr;
    tr.vehicle = scenario.vehicles[static_cast<size_t>(r)].name;
    tr.dt = problem.dt;
    tr.points.reserve(static_cast<size_t>(problem.waypoints) + 2);
    for (int k = 0; k <= problem.waypoints + 1; ++k) tr.points.push_back(problem.point(xi, r, k));
    const size_t i = static_cast<size_t>(r);
    if (problem.endpoint_headings[i])
      tr.end_headings = EndHeadings{problem.start_headings[i], problem.goal_headings[i]};
    out.push_back(std::move(tr));
  }
  return out;
}

}  // namespace

PlanResult plan_chomp(const Scenario& scenario) {
  const auto t_start = Clock::now();
  PlanResult result;
  // Phase 1: validate and build the constant problem.
  ChompProblem problem;
  if (auto error = build_problem(scenario, problem)) {
    result.status = PlannerStatus::invalid_input;
    result.message = *error;
    result.wall_time_s = seconds_since(t_start);
    return result;
  }
  const PlannerParams& p = problem.params;
  // Phase 2: factorise the metric once: one block shared by every vehicle and axis, and
  // one with raised ends for the vehicles whose endpoint headings are planned.
  TridiagonalLdlt metric;
  TridiagonalLdlt headed_metric;
  bool any_headed = false;
  for (int r = 0; r < problem.vehicles; ++r)
    any_headed = any_headed || problem.endpoint_headings[static_cast<size_t>(r)];
  if (!metric.factorize(problem.waypoints, 2.0 * problem.metric_scale, -problem.metric_scale) ||
      (any_headed &&
       !headed_metric.factorize(problem.waypoints, 2.0 * problem.metric_scale,
                                -problem.metric_scale, endpoint_metric_extra(problem)))) {
    result.status = PlannerStatus::invalid_input;
    result.message = "the smoothness metric could not be factorised";
    result.wall_time_s = seconds_since(t_start);
    return result;
  }
  ChompState state;
  state.xi = initial_waypoints(problem);
  const int n = problem.waypoints;
  result.status = PlannerStatus::max_iterations;
  for (int iteration = 0;; ++iteration) {
    // Phase 3: objective and gradient at the current trajectory, recorded.
    IterationRecord record = evaluate_objective(problem, state, result.profile);
    record.iteration = iteration;
    result.history.push_back(record);
    result.final_grad_norm = record.grad_norm;
    if (!finite_record(record) || !state.gradient.allFinite()) {
      result.status = PlannerStatus::diverged;
      result.message = "non-finite objective or gradient at iteration " + std::to_string(iteration);
      break;
    }
    // Phase 4: termination.
    if (record.grad_norm < p.grad_tolerance) {
      result.status = PlannerStatus::converged;
      break;
    }
    if (iteration >= p.max_iterations) {
      result.status = PlannerStatus::max_iterations;
      break;
    }
    // Phase 5: covariant step xi -= (1/eta) A^-1 grad U, per vehicle and axis in O(n).
    const auto t_solve = Clock::now();
    state.step = state.gradient;
    for (int r = 0; r < problem.vehicles; ++r) {
      const TridiagonalLdlt& block =
          problem.endpoint_headings[static_cast<size_t>(r)] ? headed_metric : metric;
      block.solve_xy_in_place(state.step.data() + 2 * static_cast<size_t>(r) * n);
    }
    result.profile.solve_s += seconds_since(t_solve);
    state.step /= p.eta;
    if (p.max_step > 0.0) {
      // Trust region: scale the whole step so that no waypoint moves more than max_step.
      const double largest = state.step.colwise().norm().maxCoeff();
      if (largest > p.max_step) state.step *= p.max_step / largest;
    }
    const Waypoints previous = state.xi;
    state.xi -= state.step;
    result.iterations = iteration + 1;
    if (!state.xi.allFinite() || state.xi.cwiseAbs().maxCoeff() > kDivergedCoordinate) {
      state.xi = previous;
      result.status = PlannerStatus::diverged;
      result.message = "the trajectory left the finite range at iteration " +
                       std::to_string(iteration + 1) + "; returning the last finite one";
      break;
    }
  }
  result.trajectories = trajectories_of(scenario, problem, state.xi);
  result.wall_time_s = seconds_since(t_start);
  return result;
}

}  // namespace fleetbed
