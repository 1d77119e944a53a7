#include "plan/search_vehicle.h"

#include "plan/lowest_gap.h"
#include "plan/search_ramp.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fleetbed::search {

namespace {

// Static collisions are tested at every this many driven samples (and at a motion's last):
// between two tested samples no footprint point moves more than this times sample_motion,
// which the obstacle clearance covers with the checker's own spacing to spare.
constexpr int kStaticStride = 2;

struct Node {
  Pose pose;
  Gear gear = Gear::forward;
  bool moving = false;  // at the gear's cruise speed; false: at rest
  long k = 0;           // sample index of the pose
  double g = 0.0;
  double f = 0.0;
  int parent = -1;
  Motion motion;
  double slip = 0.0;  // of the arc it arrived on: pose is the path's (search::body_pose)
  double body() const { return wrap_angle(pose.heading - slip); }
};

std::uint64_t state_key(const VehicleProblem& p, const Node& n) {
  const auto ix =
      static_cast<std::uint64_t>(std::floor((n.pose.x - p.origin.x()) / p.cell) + 32768);
  const auto iy =
      static_cast<std::uint64_t>(std::floor((n.pose.y - p.origin.y()) / p.cell) + 32768);
  const int bins = p.params->heading_bins;
  const auto ih = static_cast<std::uint64_t>(
      static_cast<int>(std::floor((wrap_angle(n.pose.heading) + kPi) / (2.0 * kPi) * bins)) % bins);
  const auto gear = static_cast<std::uint64_t>(n.gear == Gear::forward ? 0 : 1);
  const auto moving = static_cast<std::uint64_t>(n.moving ? 1 : 0);
  const auto time_bin = static_cast<std::uint64_t>(n.k / std::max(1, p.wait_samples));
  return (((((ix & 0xffff) << 16 | (iy & 0xffff)) << 10 | (ih & 0x3ff)) << 1 | gear) << 1 | moving)
             << 20 |
         (time_bin & 0xfffff);
}

class VehicleSearch {
 public:
  // A search at heuristic weight `weight` within `budget` expansions.
  VehicleSearch(const VehicleWorld& vehicle, const Reserved& reserved, double weight, int budget)
      : weight_(weight),
        budget_(budget),
        p_(*vehicle.problem),
        world_(*vehicle.world),
        tight_(vehicle.tight_ends),
        grid_(*vehicle.grid),
        reserved_(reserved),
        curves_(p_.radius, p_.can_reverse()) {}

  VehicleOutcome run() {
    VehicleOutcome& out = out_;
    out.blocked.assign(reserved_.size(), 0);
    out.parked.assign(reserved_.size(), 0);
    const Pose start = p_.spec->start;
    if (!end_free(start))
      return fail("its start touches an obstacle or wall (nearer than Box2D's contact distance)");
    if (!world_.dynamic_free({start}, 0, reserved_))
      return fail("its start is within vehicle_clearance of another vehicle");
    if (!end_free(p_.spec->goal))
      return fail("its goal touches an obstacle or wall (nearer than Box2D's contact distance)");
    Node root;
    root.pose = start;
    root.f = heuristic(start);
    nodes_.push_back(root);
    open_.push({root.f, 0});
    best_g_[state_key(p_, root)] = 0.0;
    const SearchParams& sp = *p_.params;
    while (!open_.empty()) {
      const int id = open_.top().second;
      open_.pop();
      const Node node = nodes_[static_cast<std::size_t>(id)];
      if (node.g > best_g_[state_key(p_, node)]) continue;  // a better copy was expanded
      if (out.expansions % std::max(1, sp.shot_interval) == 0)
        if (auto shot = try_shot(id)) {
          out.samples = std::move(shot);
          return std::move(out);
        }
      // A path that is not clear with its whole ramp is kept while the search looks for one
      // that is, ramp_expansions at most.
      if (fallback_ && (out.expansions >= budget_ || out.expansions >= ramp_deadline_)) {
        out.samples = std::move(fallback_);
        return std::move(out);
      }
      if (out.expansions >= budget_) {
        out.reason = "no path within " + std::to_string(budget_) + " expansions";
        out.exhausted = true;
        return std::move(out);
      }
      ++out.expansions;
      expand(id);
    }
    if (fallback_) {
      out.samples = std::move(fallback_);
      return std::move(out);
    }
    out.reason = "no path: every reachable state was searched";
    return std::move(out);
  }

 private:
  VehicleOutcome fail(const std::string& why) {
    VehicleOutcome out;
    out.reason = why;
    out.blocked.assign(reserved_.size(), 0);
    out.parked.assign(reserved_.size(), 0);
    return out;
  }

  // Charges reservation `r` with a rejected motion that ends at sample k_last; parked
  // when the motion reaches past the end of its plan, where it stands at its goal.
  void charge_blocker(std::size_t r, long k_last) const {
    ++out_.blocked[r];
    const Reservation& b = *reserved_[r];
    if (b.holds_at_end && k_last >= static_cast<long>(b.poses.size())) ++out_.parked[r];
  }

  // Bodies are tested where the checker puts them (waypoint_headings()).
  double wheelbase() const { return p_.spec->model.heading_wheelbase(); }

  double heuristic(const Pose& pose) const {
    return std::max(curves_.distance(pose, p_.spec->goal), grid_.lower_bound(pose.position()));
  }

  // True if the footprint at `pose` keeps obstacle_clearance, or (a tight vehicle, a start
  // or goal) stays clear of Box2D's contact distance by kEndMargin.
  bool end_free(const Pose& pose) const {
    return world_.static_free(pose) || (tight_ && world_.static_excess(pose) > kEndMargin);
  }

  // True if the car's excess over the contact distance stays above kEndMargin from `a` to
  // `b` (excesses ea and eb there), the poses between interpolated as the checker does
  // (position linear, heading turned the short way) and bisected by its rule (lowest_gap.h).
  bool clear_between(const Pose& a, double ea, const Pose& b, double eb, double reach) const {
    const double turn = std::remainder(b.heading - a.heading, 2.0 * kPi);
    const double motion = (b.position() - a.position()).norm() + std::abs(turn) * reach;
    const auto above_margin = [&](double f) {
      const Vec2 x = (1.0 - f) * a.position() + f * b.position();
      return world_.static_excess({x.x(), x.y(), a.heading + f * turn}) - kEndMargin;
    };
    return gap::lowest_gap(above_margin, 0.0, ea - kEndMargin, 1.0, eb - kEndMargin, motion) > 0.0;
  }

  // True if `pose` lies within the vehicle's length of its start or goal.
  bool near_ends(const Pose& pose) const {
    const double zone = p_.spec->model.length;
    return (pose.position() - p_.spec->start.position()).norm() <= zone ||
           (pose.position() - p_.spec->goal.position()).norm() <= zone;
  }

  // True if the static test passes at every kStaticStride-th driven sample from `first` on
  // and the last. A tight vehicle tests every sample: one that keeps obstacle_clearance
  // passes, and near its ends one that does not passes when the car's excess over the
  // contact distance stays above kEndMargin from the sample before (`before` for the first)
  // to it and from it to the next (clear_between(): where an arc meets a straight a body
  // corner moves up to 0.3 m in one sample, far more than sample_motion).
  bool static_free(const Samples& s, std::size_t first, const Pose& before) const {
    if (!tight_) {
      for (std::size_t i = first; i < s.poses.size(); ++i)
        if (((i - first + 1) % kStaticStride == 0 || i + 1 == s.poses.size()) &&
            !world_.static_free(s.poses[i]))
          return false;
      return true;
    }
    const double reach = p_.spec->model.bounding_radius();
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    const Pose* prev = &before;
    bool prev_tight = !world_.static_free(before);  // it keeps less than obstacle_clearance
    double prev_excess = unknown;
    for (std::size_t i = first; i < s.poses.size(); ++i) {
      const Pose& pose = s.poses[i];
      const bool free = world_.static_free(pose);
      if (free && !prev_tight) {
        prev = &pose;
        prev_excess = unknown;
        continue;
      }
      if (!free && !near_ends(pose)) return false;
      const double excess = world_.static_excess(pose);
      if (!(excess > kEndMargin)) return false;
      if (std::isnan(prev_excess)) prev_excess = world_.static_excess(*prev);
      if (!clear_between(*prev, prev_excess, pose, excess, reach)) return false;
      prev = &pose;
      prev_tight = !free;
      prev_excess = excess;
    }
    return true;
  }

  // The motions out of `node`: at cruise, cruising on or braking to rest in its gear; at
  // rest, accelerating to cruise or creeping (from rest to rest) in either gear (a change of
  // gear stands cusp_dwell first), or waiting.
  std::vector<Motion> motions(const Node& node) const {
    const double kappas[] = {1.0 / p_.radius, 0.0, -1.0 / p_.radius};
    std::vector<Motion> out;
    if (node.moving) {
      const GearMotion& g = p_.in(node.gear);
      for (double kappa : kappas) {
        out.push_back({kappa, node.gear, 0, g.cruise_moves, g.speed, g.speed, false});
        out.push_back({kappa, node.gear, 0, g.ramp_moves, g.speed, 0.0, false});
      }
      return out;
    }
    for (Gear gear : {Gear::forward, Gear::reverse}) {
      if (gear == Gear::reverse && !p_.can_reverse()) continue;
      const GearMotion& g = p_.in(gear);
      const int dwell = node.parent >= 0 && gear != node.gear ? p_.dwell_samples : 0;
      for (double kappa : kappas) {
        out.push_back({kappa, gear, dwell, g.ramp_moves, 0.0, g.speed, false});
        out.push_back({kappa, gear, dwell, g.creep_moves, 0.0, g.creep_peak, true});
      }
    }
    out.push_back({0.0, node.gear, p_.wait_samples, 0, 0.0, 0.0, false});
    return out;
  }

  void expand(int id) {
    const Node node = nodes_[static_cast<std::size_t>(id)];
    const SearchParams& sp = *p_.params;
    const double speed = p_.forward.speed;
    for (const Motion& m : motions(node)) {
      Samples s;
      search::append_placed(node.pose, local_samples(m, node.gear), s);
      search::stand(s, 0, m.moves > 0 ? std::size_t(m.dwell) : s.poses.size(), node.body());
      const Pose before{node.pose.x, node.pose.y, node.body()};
      if (m.moves > 0 && !static_free(s, static_cast<std::size_t>(m.dwell), before)) continue;
      std::size_t blocker = 0;
      if (!world_.dynamic_free(s.poses, node.k + 1, reserved_, &blocker)) {
        charge_blocker(blocker, node.k + static_cast<long>(s.poses.size()));
        continue;
      }
      Node next;
      next.slip = m.moves > 0 ? bicycle_slip(m.kappa, wheelbase()) : node.slip;
      next.pose = m.moves > 0 ? search::path_pose(s.poses.back(), next.slip) : node.pose;
      next.gear = m.moves > 0 ? m.gear : node.gear;
      next.moving = search::ends_moving(m);
      next.k = node.k + static_cast<long>(s.poses.size());
      // Length (reverse dearer), and every second lost against cruising it at the distance
      // it would have driven: standing, a cusp's dwell, a ramp's lower speed.
      const int driving = search::motion_samples(m);
      const double driven = search::motion_distance(m, driving, p_.dt);
      const double lost =
          m.moves > 0 ? std::max(0.0, driving * p_.dt - driven / p_.in(m.gear).speed) : 0.0;
      next.g = node.g + driven * (m.gear == Gear::reverse ? sp.reverse_cost_factor : 1.0) +
               speed * (p_.dt * m.dwell + lost) + (m.dwell > 0 && m.moves > 0 ? sp.cusp_cost : 0.0);
      const std::uint64_t key = state_key(p_, next);
      const auto found = best_g_.find(key);
      if (found != best_g_.end() && found->second <= next.g) continue;
      best_g_[key] = next.g;
      next.f = next.g + weight_ * heuristic(next.pose);
      next.parent = id;
      next.motion = m;
      nodes_.push_back(next);
      open_.push({next.f, static_cast<int>(nodes_.size()) - 1});
    }
  }

  // The samples of `m` after `previous` driven from the origin, sampled on first use.
  const Samples& local_samples(const Motion& m, Gear previous) const {
    for (const auto& [key, samples] : local_) {
      const Motion& k = key.first;
      if (k.kappa == m.kappa && k.gear == m.gear && k.dwell == m.dwell && k.moves == m.moves &&
          k.v0 == m.v0 && k.v1 == m.v1 && k.creep == m.creep && key.second == previous)
        return samples;
    }
    Samples s;
    search::append_motion(Pose{0.0, 0.0, 0.0}, previous, m, p_.dt, s, wheelbase());
    local_.push_back({{m, previous}, std::move(s)});
    return local_.back().second;
  }

  // The samples from the root to node `id`.
  Samples path_to(int id) const {
    std::vector<int> chain;
    for (int i = id; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    Samples s;
    s.poses.push_back(nodes_.front().pose);
    s.gears.push_back(Gear::forward);
    for (std::size_t c = 1; c < chain.size(); ++c) {
      const Node& parent = nodes_[static_cast<std::size_t>(chain[c - 1])];
      const Motion& m = nodes_[std::size_t(chain[c])].motion;
      const std::size_t first = s.poses.size();
      search::append_placed(parent.pose, local_samples(m, parent.gear), s);
      search::stand(s, first, m.moves > 0 ? std::size_t(m.dwell) : s.poses.size(), parent.body());
    }
    return s;
  }

  // The shortest car curve from node `id` to the goal, driven at a trapezoidal speed per
  // stretch between cusps and sampled, when it is free and the goal stays free from the
  // arrival on.
  std::optional<Samples> try_shot(int id) const {
    const Node& node = nodes_[static_cast<std::size_t>(id)];
    const Pose& goal = p_.spec->goal;
    search::ShotProfile profile;
    profile.forward_speed = p_.forward.speed;
    profile.reverse_speed = p_.reverse.speed;
    profile.accel = p_.accel;
    profile.v0 = node.moving ? p_.in(node.gear).speed : 0.0;
    profile.dwell = p_.dwell_samples;
    profile.dwell_first = node.parent >= 0;
    profile.min_stretch = p_.params->sample_motion;
    profile.wheelbase = wheelbase();
    profile.start_slip = node.slip;
    for (const std::vector<search::CurvePiece>& pieces : shot_curves(node.pose)) {
      std::optional<Samples> s = search::sample_curve(node.pose, node.gear, pieces, profile, p_.dt);
      if (!s || !search::end_exactly_at(*s, node.pose, goal, 1e-6)) continue;
      if (!static_free(*s, 0, Pose{node.pose.x, node.pose.y, node.body()})) continue;
      const long arrival = node.k + static_cast<long>(s->poses.size());
      std::size_t blocker = 0;
      if (!world_.dynamic_free(s->poses, node.k + 1, reserved_, &blocker)) {
        charge_blocker(blocker, arrival);
        continue;
      }
      if (!world_.hold_free(goal, arrival, reserved_, &blocker)) {
        charge_blocker(blocker, std::numeric_limits<long>::max());
        continue;
      }
      Samples path = joined(id, *s);
      // The path with its curvature ramped, tested again (its bodies turn where a car's
      // turn): over the whole ramp, else half and a quarter of it, else as it was. One that
      // is not clear with the whole ramp is kept as the fallback while the search goes on for
      // ramp_expansions (run()).
      if (!(p_.ramp > 0.0)) return path;
      const RampBounds bounds{wheelbase(), 1.0 / centre_turning_radius(p_.spec->model),
                              p_.params->accel_fraction * p_.spec->model.max_accel, p_.dt};
      std::optional<Samples> best;
      for (const double share : {1.0, 0.5, 0.25}) {
        std::optional<Samples> ramped =
            ramp_curvature(path, share * p_.ramp, p_.spec->start.heading, goal.heading, bounds);
        if (!ramped) continue;  // bent or sped up past the bounds: a shorter ramp may not
        if (static_free(*ramped, 1, ramped->poses.front()) &&
            world_.dynamic_free(ramped->poses, 0, reserved_)) {
          if (share == 1.0) return ramped;
          best = std::move(ramped);
          break;
        }
      }
      if (!fallback_) {
        fallback_ = best ? std::move(best) : std::move(path);
        ramp_deadline_ = out_.expansions + p_.params->ramp_expansions;
      }
      continue;
    }
    return std::nullopt;
  }

  // The curves a shot from `from` tries, cheapest first: the shortest car curve to a pose
  // goal_straight short of the goal, then that straight into it, forward and (when it may)
  // in reverse, so that the tracker's lookahead lies on a straight as the car stops.
  std::vector<std::vector<search::CurvePiece>> shot_curves(const Pose& from) const {
    const Pose& goal = p_.spec->goal;
    const double straight = p_.goal_straight;
    if (!(straight > 0.0) || (from.position() - goal.position()).norm() < 1e-9)
      return {curves_.shortest(from, goal)};
    std::vector<std::pair<double, std::vector<search::CurvePiece>>> options;
    for (Gear g : {Gear::forward, Gear::reverse}) {
      if (g == Gear::reverse && !p_.can_reverse()) continue;
      const double sign = gear_sign(g);
      const Pose before = search::drive(goal, 0.0, -sign * straight);
      std::vector<search::CurvePiece> pieces = curves_.shortest(from, before);
      pieces.push_back({0.0, sign * straight});
      double cost = 0.0;
      for (const search::CurvePiece& piece : pieces)
        cost +=
            std::abs(piece.length) * (piece.length < 0.0 ? p_.params->reverse_cost_factor : 1.0);
      options.emplace_back(cost, std::move(pieces));
    }
    std::stable_sort(options.begin(), options.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::vector<search::CurvePiece>> out;
    for (auto& option : options) out.push_back(std::move(option.second));
    return out;
  }

  // The path to node `id`, then the shot's samples `s`.
  Samples joined(int id, const Samples& s) const {
    Samples path = path_to(id);
    path.poses.insert(path.poses.end(), s.poses.begin(), s.poses.end());
    path.gears.insert(path.gears.end(), s.gears.begin(), s.gears.end());
    return path;
  }

  double weight_ = 1.0;
  int budget_ = 0;
  // The first path found that is not clear with the whole ramp, at its longest clear ramp
  // (or none), and the expansion count at which the search returns it.
  mutable std::optional<Samples> fallback_;
  mutable int ramp_deadline_ = 0;
  mutable VehicleOutcome out_;  // filled as the search runs
  const VehicleProblem& p_;
  const CollisionWorld& world_;
  bool tight_ = false;
  const GridDistance& grid_;
  const Reserved& reserved_;
  CarCurves curves_;
  // Each motion's samples driven from the origin, after a gear (of its dwell), once each.
  mutable std::vector<std::pair<std::pair<Motion, Gear>, Samples>> local_;
  std::vector<Node> nodes_;
  using Entry = std::pair<double, int>;  // f, then node id: a deterministic order
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
  std::unordered_map<std::uint64_t, double> best_g_;
};

}  // namespace

VehicleOutcome search_vehicle(const VehicleWorld& vehicle, const Reserved& others, double weight,
                              int budget) {
  return VehicleSearch(vehicle, others, weight, budget).run();
}

}  // namespace fleetbed::search
