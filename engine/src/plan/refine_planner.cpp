#include "fleetbed/plan/plan_check.h"
#include "fleetbed/plan/search_chomp.h"
#include "plan/chomp_problem.h"
#include "plan/chomp_terms.h"
#include "plan/refine_offsets.h"
#include "plan/wall_clock.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fleetbed {

namespace {

// What the stage holds fixed (STYLE.md item 4): the CHOMP terms' data over the samples of
// the start plan, padded at the goal to one length, and each vehicle's offset path.
struct RefineProblem {
  ChompProblem chomp;
  std::vector<Trajectory> start;
  std::vector<OffsetPath> paths;  // over the padded samples
  std::vector<std::vector<GearStretch>> stretches;
  std::vector<std::vector<double>> curvature_bound;     // 1/m at each sample, centre curvature
  std::vector<std::vector<double>> chord_bound;         // m at each segment
  std::vector<std::vector<double>> chord_change_bound;  // m at each interior sample
  int samples = 0;                                      // padded count, n + 2
};

// The changing state: offsets per vehicle and sample, and what the objective made of them.
struct RefineState {
  std::vector<std::vector<double>> offsets;
  std::vector<std::vector<double>> offset_gradient;
  IterationRecord record;
};

// Buffers of one objective evaluation.
struct Scratch {
  Waypoints xi;
  Waypoints directions;
  Waypoints gradient;
  Waypoints term;
  InterferenceScratch interference;
};

// Why `start` cannot be refined, or empty.
std::string check_start(const Scenario& scenario, const PlanResult& start) {
  if (start.trajectories.size() != scenario.vehicles.size() || scenario.vehicles.empty())
    return "the start plan needs one trajectory per vehicle";
  const double dt = start.trajectories.front().dt;
  for (const Trajectory& t : start.trajectories) {
    if (t.points.size() < 2 || !(t.dt > 0.0) || t.dt != dt)
      return "the start plan needs trajectories of two samples or more at one dt";
    if (!t.gears.empty() && t.gears.size() + 1 != t.points.size())
      return "the start plan has gears that are not one per segment";
  }
  for (const VehicleSpec& v : scenario.vehicles)
    if (v.model.point) return "the CHOMP stage plans car-like vehicles only";
  if (!check_plan(scenario, start.trajectories).valid())
    return "the plan checker rejects the start plan";
  return {};
}

// Phase 1 of refine_plan(): the constant problem.
std::string build_refine_problem(const Scenario& scenario, const PlanResult& start,
                                 const RefineParams& p, RefineProblem& problem) {
  problem.start = start.trajectories;
  const double dt = start.trajectories.front().dt;
  for (const Trajectory& t : start.trajectories)
    problem.samples = std::max(problem.samples, static_cast<int>(t.points.size()));
  if (problem.samples < 3) return "the start plan has no sample to move";
  // The CHOMP terms over n = samples - 2 free waypoints at the plan's dt; the initial
  // trajectory and the heading terms are not used.
  Scenario terms = scenario;
  terms.planner.waypoints = problem.samples - 2;
  terms.planner.dt = dt;
  terms.planner.initial = InitialTrajectory::line;
  terms.planner.endpoint_headings = false;
  terms.planner.interference_side_bias = 0.0;
  if (auto error = build_problem(terms, problem.chomp)) return *error;
  for (size_t r = 0; r < problem.start.size(); ++r) {
    const Trajectory& t = problem.start[r];
    const VehicleModel& model = scenario.vehicles[r].model;
    problem.chomp.starts[r] = t.points.front();
    problem.chomp.goals[r] = t.points.back();
    Trajectory padded = t;
    padded.points.resize(static_cast<size_t>(problem.samples), t.points.back());
    if (!padded.gears.empty()) padded.gears.resize(padded.points.size() - 1, t.gears.back());
    OffsetPath path;
    const double slowest = std::min(
        model.max_speed, model.max_reverse_speed > 0.0 ? model.max_reverse_speed : model.max_speed);
    if (!make_offset_path(padded, p.free_speed_fraction * slowest * dt, path))
      return "the bending metric of " + t.vehicle + " could not be factorised";
    problem.paths.push_back(std::move(path));
    problem.stretches.push_back(gear_stretches(t));
    // Bounds: the stage's, or the start's own value where that is beyond them.
    const double axle_radius = p.turn_radius_factor * model.min_turning_radius();
    const double centre_bound = 1.0 / std::hypot(axle_radius, 0.5 * model.wheelbase);
    const size_t last = t.points.size() - 1;
    std::vector<double> kappa(t.points.size(), 0.0), chord(last, 0.0), change(t.points.size(), 0);
    for (size_t k = 0; k < last; ++k) {
      const double limit = t.gear(k) == Gear::reverse ? model.max_reverse_speed : model.max_speed;
      const double length = (t.points[k + 1] - t.points[k]).norm();
      chord[k] = std::max(p.speed_fraction * limit * dt, length);
    }
    for (size_t k = 1; k < last; ++k) {
      kappa[k] = std::max(
          centre_bound, std::abs(menger_curvature(t.points[k - 1], t.points[k], t.points[k + 1])));
      const double was =
          (t.points[k + 1] - t.points[k]).norm() - (t.points[k] - t.points[k - 1]).norm();
      change[k] = std::max(p.accel_fraction * model.max_accel * dt * dt, std::abs(was));
    }
    problem.curvature_bound.push_back(std::move(kappa));
    problem.chord_bound.push_back(std::move(chord));
    problem.chord_change_bound.push_back(std::move(change));
  }
  return {};
}

// U and its offset gradient at `state.offsets` (the CHOMP terms of chomp_terms.h).
void evaluate(const RefineProblem& problem, const RefineParams& p, RefineState& state, Scratch& s,
              PlannerProfile& profile) {
  const ChompProblem& c = problem.chomp;
  const int n = c.waypoints;
  s.xi.resize(2, static_cast<Eigen::Index>(c.vehicles) * n);
  std::vector<std::vector<Vec2>> positions;
  for (int r = 0; r < c.vehicles; ++r) {
    positions.push_back(offset_positions(problem.paths[static_cast<size_t>(r)],
                                         state.offsets[static_cast<size_t>(r)]));
    for (int k = 1; k <= n; ++k)
      s.xi.col(c.column(r, k)) = positions.back()[static_cast<size_t>(k)];
  }
  waypoint_directions(c, s.xi, s.directions);
  IterationRecord& rec = state.record;
  rec = IterationRecord{};
  // Smoothness (thesis eq. 3.2-3.9).
  auto t0 = Clock::now();
  rec.cost_smooth = smoothness_term(c, s.xi, s.term);
  s.gradient = p.smoothness_weight * s.term;
  profile.smoothness_s += seconds_since(t0);
  // Obstacles and walls (eq. 3.10).
  t0 = Clock::now();
  rec.cost_obstacle = p.obstacle_weight * obstacle_term(c, s.xi, s.directions, s.term);
  s.gradient += p.obstacle_weight * s.term;
  profile.obstacle_s += seconds_since(t0);
  // Interference at equal sample, per second of plan.
  t0 = Clock::now();
  const double mu = p.interference_weight * c.dt;
  rec.cost_interference = interference_term(c, s.xi, s.directions, s.interference, s.term);
  s.gradient += mu * s.term;
  profile.interference_s += seconds_since(t0);
  profile.close_pairs += s.interference.pair_count;
  rec.cost_total =
      p.smoothness_weight * rec.cost_smooth + rec.cost_obstacle + mu * rec.cost_interference;
  // The chain rule onto the offsets.
  state.offset_gradient.resize(static_cast<size_t>(c.vehicles));
  double squared = 0.0;
  for (int r = 0; r < c.vehicles; ++r) {
    std::vector<Vec2> g(static_cast<size_t>(problem.samples), Vec2::Zero());
    for (int k = 1; k <= n; ++k) g[static_cast<size_t>(k)] = s.gradient.col(c.column(r, k));
    state.offset_gradient[static_cast<size_t>(r)] =
        offset_gradient(problem.paths[static_cast<size_t>(r)], g);
    for (double v : state.offset_gradient[static_cast<size_t>(r)]) squared += v * v;
  }
  rec.grad_norm = std::sqrt(squared);
}

// True if the stretch of vehicle r keeps its bounds at `x` (positions of its samples).
bool stretch_within_bounds(const RefineProblem& problem, size_t r, const GearStretch& stretch,
                           const std::vector<Vec2>& x) {
  const std::vector<bool>& movable = problem.paths[r].movable;
  for (size_t k = stretch.first; k < stretch.last; ++k) {
    if (!movable[k] && !movable[k + 1]) continue;
    if ((x[k + 1] - x[k]).norm() > problem.chord_bound[r][k]) return false;
  }
  for (size_t k = stretch.first + 1; k < stretch.last; ++k) {
    if (!movable[k - 1] && !movable[k] && !movable[k + 1]) continue;
    if (std::abs(menger_curvature(x[k - 1], x[k], x[k + 1])) > problem.curvature_bound[r][k])
      return false;
    const double change = (x[k + 1] - x[k]).norm() - (x[k] - x[k - 1]).norm();
    if (std::abs(change) > problem.chord_change_bound[r][k]) return false;
  }
  return true;
}

// Moves vehicle r's offsets by `step`, stretch by stretch, each stretch's share halved until
// it keeps its bounds (dropped after max_halvings).
void restricted_step(const RefineProblem& problem, const RefineParams& p, size_t r,
                     const std::vector<double>& step, std::vector<double>& offsets) {
  const OffsetPath& path = problem.paths[r];
  for (const GearStretch& stretch : problem.stretches[r]) {
    const std::vector<double> before = offsets;
    double share = 1.0;
    bool kept = false;
    for (int h = 0; h <= p.max_halvings && !kept; ++h, share *= 0.5) {
      for (size_t k = stretch.first; k <= stretch.last; ++k)
        offsets[k] = before[k] + share * step[k];
      kept = stretch_within_bounds(problem, r, stretch, offset_positions(path, offsets));
    }
    if (!kept) offsets = before;
  }
}

std::vector<Trajectory> trajectories_at(const RefineProblem& problem, const RefineState& state) {
  std::vector<Trajectory> out = problem.start;
  for (size_t r = 0; r < out.size(); ++r) {
    const std::vector<Vec2> x = offset_positions(problem.paths[r], state.offsets[r]);
    std::copy(x.begin(), x.begin() + static_cast<long>(out[r].points.size()),
              out[r].points.begin());
  }
  return out;
}

// The order of refine_plan(): the smallest gap larger, then the sum of both (capped) larger.
bool better(const PlanGaps& a, const PlanGaps& b) {
  constexpr double kTie = 1e-9;
  if (a.smallest() > b.smallest() + kTie) return true;
  if (a.smallest() < b.smallest() - kTie) return false;
  const auto capped = [](double v) { return std::min(v, 1e3); };
  return capped(a.vehicle) + capped(a.obstacle) > capped(b.vehicle) + capped(b.obstacle) + kTie;
}

std::string metres(double v) {
  if (!std::isfinite(v)) return "none";
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

}  // namespace

PlanResult refine_plan(const Scenario& scenario, const PlanResult& start, const RefineParams& p) {
  const auto t_start = Clock::now();
  PlanResult result = start;
  result.history.clear();
  result.profile = PlannerProfile{};
  result.iterations = 0;
  // Phase 1: validate and build the constant problem.
  RefineProblem problem;
  std::string error = check_start(scenario, start);
  if (error.empty()) error = build_refine_problem(scenario, start, p, problem);
  if (error.empty() && (p.max_iterations < 0 || !(p.max_step > 0.0) || !(p.min_step > 0.0)))
    error = "bad CHOMP stage settings (max_iterations, max_step, min_step)";
  if (!error.empty()) {
    result.status = PlannerStatus::invalid_input;
    result.message = "CHOMP stage: " + error;
    result.wall_time_s = seconds_since(t_start);
    return result;
  }
  // Phase 2: iteration 0 is the start plan, accepted by the checker.
  RefineState state;
  for (const OffsetPath& path : problem.paths) state.offsets.emplace_back(path.base.size(), 0.0);
  Scratch scratch;
  evaluate(problem, p, state, scratch, result.profile);
  result.history.push_back(state.record);
  const PlanGaps first_gaps = plan_gaps(scenario, start.trajectories);
  PlanGaps best_gaps = first_gaps;
  int best_iteration = 0;
  int accepted = 0;
  int valid = 0;
  int since_better = 0;
  double radius = p.max_step;
  result.status = PlannerStatus::max_iterations;
  for (int iteration = 1;; ++iteration) {
    // Phase 3: termination (the stop rule, then the limit).
    if (since_better >= p.patience || radius < p.min_step) {
      result.status = PlannerStatus::converged;
      break;
    }
    if (iteration > p.max_iterations) break;
    // Phase 4: covariant direction per vehicle, scaled to the trust region.
    const auto t_solve = Clock::now();
    std::vector<std::vector<double>> direction;
    double largest = 0.0;
    for (size_t r = 0; r < problem.paths.size(); ++r) {
      direction.push_back(covariant_direction(problem.paths[r], state.offset_gradient[r]));
      for (double v : direction.back()) largest = std::max(largest, std::abs(v));
    }
    result.profile.solve_s += seconds_since(t_solve);
    if (!(largest > 0.0) || !std::isfinite(largest)) {
      result.status = PlannerStatus::converged;
      break;
    }
    // Phase 5: the step, held within the bounds per stretch, and its objective.
    RefineState trial = state;
    for (size_t r = 0; r < problem.paths.size(); ++r) {
      for (double& v : direction[r]) v *= -radius / largest;
      restricted_step(problem, p, r, direction[r], trial.offsets[r]);
    }
    evaluate(problem, p, trial, scratch, result.profile);
    trial.record.iteration = iteration;
    result.history.push_back(trial.record);
    result.iterations = iteration;
    // Phase 6: accept a descent (and widen the trust region), else narrow it.
    if (!(trial.record.cost_total < state.record.cost_total)) {
      radius *= 0.5;
      continue;
    }
    state = std::move(trial);
    ++accepted;
    radius = std::min(p.max_step, 1.5 * radius);
    // Phase 7: the checker judges the iterate; the best accepted one is kept.
    ++since_better;
    const std::vector<Trajectory> plan = trajectories_at(problem, state);
    if (!check_plan(scenario, plan).valid()) continue;
    ++valid;
    const PlanGaps gaps = plan_gaps(scenario, plan);
    if (better(gaps, best_gaps)) {
      best_gaps = gaps;
      best_iteration = iteration;
      result.trajectories = plan;
      since_better = 0;
    }
  }
  result.final_grad_norm = state.record.grad_norm;
  result.message = start.message + "; CHOMP stage: " + std::to_string(result.iterations) +
                   " iterations, " + std::to_string(accepted) + " descents, " +
                   std::to_string(valid) + " accepted by the checker, returned iteration " +
                   std::to_string(best_iteration) + "; smallest gap to vehicles " +
                   metres(first_gaps.vehicle) + " -> " + metres(best_gaps.vehicle) +
                   " m, to obstacles " + metres(first_gaps.obstacle) + " -> " +
                   metres(best_gaps.obstacle) + " m";
  result.wall_time_s = seconds_since(t_start);
  return result;
}

PlanResult plan_search_chomp(const Scenario& scenario, const SearchParams& search,
                             const RefineParams& params) {
  const auto t_start = Clock::now();
  const PlanResult start = plan_search(scenario, search);
  if (start.status != PlannerStatus::converged) return start;
  PlanResult result = refine_plan(scenario, start, params);
  result.wall_time_s = seconds_since(t_start);
  return result;
}

}  // namespace fleetbed
