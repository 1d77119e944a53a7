#include "plan/chomp_terms.h"

#include <cmath>

namespace fleetbed {

WorkspaceCost pair_interference_cost(const ChompProblem& problem, int r, const Vec2& position_r,
                                     const Vec2& direction_r, int s, const Vec2& position_s,
                                     const Vec2& direction_s) {
  const Footprint& fr = problem.footprints[static_cast<size_t>(r)];
  const Footprint& fs = problem.footprints[static_cast<size_t>(s)];
  const bool surface = problem.params.distance == DistanceMode::surface;
  const double offset = surface ? fr.radius + fs.radius + problem.params.safety_margin : 0.0;
  WorkspaceCost total;
  for (size_t i = 0; i < fr.offsets.size(); ++i) {
    const Vec2 a = disc_center(fr, i, position_r, direction_r.x(), direction_r.y());
    for (size_t j = 0; j < fs.offsets.size(); ++j) {
      const Vec2 b = disc_center(fs, j, position_s, direction_s.x(), direction_s.y());
      // Thesis eq. 3.16: d_i = q_r - q_s, n_i = d_i / |d_i|.
      const Vec2 diff = a - b;
      const double distance = diff.norm();
      const CostValue c = distance_cost(problem.interference_cost, distance - offset);
      if (c.value == 0.0 && c.slope == 0.0) continue;
      // Coincident points have no direction; push along +x so that they still separate.
      const Vec2 unit = distance > 1e-12 ? Vec2(diff / distance) : Vec2(1.0, 0.0);
      total.value += c.value;
      total.gradient += c.slope * unit;
    }
  }
  return total;
}

namespace {

// The keep-right bias: a gradient contribution whose descent moves the waypoint towards
// its own right-hand side, proportional to how hard the pair pushes (|grad c|).
Vec2 right_side_bias(const WaypointMotion& motion, double strength) {
  const Vec2 unit = motion.velocity.normalized();
  const Vec2 right(unit.y(), -unit.x());
  return -strength * right;
}

}  // namespace

double interference_term(const ChompProblem& problem, const Waypoints& xi,
                         const Waypoints& directions, InterferenceScratch& scratch,
                         Waypoints& gradient) {
  gradient.setZero(2, xi.cols());
  scratch.pair_count = 0;
  if (problem.vehicles < 2) return 0.0;
  const PlannerParams& p = problem.params;
  const double bias = p.interference_side_bias;
  double cost = 0.0;
  scratch.positions.resize(static_cast<size_t>(problem.vehicles));
  for (int k = 1; k <= problem.waypoints; ++k) {
    // Phase 1: the close pairs at this time index, through the grid.
    for (int r = 0; r < problem.vehicles; ++r)
      scratch.positions[static_cast<size_t>(r)] = xi.col(problem.column(r, k));
    scratch.pairs.clear();
    scratch.grid.find_pairs(scratch.positions, problem.pair_cutoff, problem.grid_cell,
                            scratch.pairs);
    scratch.pair_count += static_cast<long long>(scratch.pairs.size());
    // Phase 2: each pair's cost and gradient, in the canonical pair order.
    for (const IndexPair& pair : scratch.pairs) {
      const int r = pair.first;
      const int s = pair.second;
      const int cr = problem.column(r, k);
      const int cs = problem.column(s, k);
      const WorkspaceCost c = pair_interference_cost(problem, r, xi.col(cr), directions.col(cr), s,
                                                     xi.col(cs), directions.col(cs));
      if (c.value == 0.0 && c.gradient.isZero(0.0)) continue;
      const WaypointMotion mr =
          waypoint_motion(problem.point(xi, r, k - 1), xi.col(cr), problem.point(xi, r, k + 1),
                          problem.dt, p.velocity);
      const WaypointMotion ms =
          waypoint_motion(problem.point(xi, s, k - 1), xi.col(cs), problem.point(xi, s, k + 1),
                          problem.dt, p.velocity);
      const double vr = mr.velocity.norm();
      const double vs = ms.velocity.norm();
      const bool moving_r = vr >= p.min_speed && vr > 0.0;
      const bool moving_s = vs >= p.min_speed && vs > 0.0;
      if (p.interference == InterferenceMethod::unit) {
        // Eq. 3.16-3.18: c'(d) n on r, the opposite on s.
        cost += c.value;
        gradient.col(cr) += c.gradient;
        gradient.col(cs) -= c.gradient;
      } else if (p.interference_frame == InterferenceFrame::first_listed) {
        // Eq. 3.19 as the thesis demo applies it: once in r's frame, + to r, - to s.
        if (moving_r) {
          const Vec2 g = arc_length_functional_gradient(mr, c.value, c.gradient);
          cost += c.value * vr * problem.dt;
          gradient.col(cr) += g;
          gradient.col(cs) -= g;
        }
      } else {
        // Eq. 3.19 with each vehicle in its own frame (symmetric).
        if (moving_r) {
          gradient.col(cr) += arc_length_functional_gradient(mr, c.value, c.gradient);
          cost += 0.5 * c.value * vr * problem.dt;
        }
        if (moving_s) {
          gradient.col(cs) += arc_length_functional_gradient(ms, c.value, -c.gradient);
          cost += 0.5 * c.value * vs * problem.dt;
        }
      }
      if (bias > 0.0) {
        const double push = bias * c.gradient.norm();
        const bool arc = p.interference == InterferenceMethod::obstacle;
        if (moving_r) gradient.col(cr) += right_side_bias(mr, push * (arc ? vr : 1.0));
        if (moving_s) gradient.col(cs) += right_side_bias(ms, push * (arc ? vs : 1.0));
      }
    }
  }
  return cost;
}

}  // namespace fleetbed
