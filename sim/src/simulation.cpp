// One execution step by step (DESIGN.md, Execution; docs/execution.md, "A step").
#include "fleetbed/sim/simulation.h"

#include "contact_recorder.h"
#include "fleetbed/core/large_buffer.h"
#include "fleetbed/sim/car.h"
#include "fleetbed/sim/world.h"
#include "fleetbed/track/tracker.h"
#include "measurement.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory_resource>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <x86intrin.h>
#endif

namespace fleetbed::sim {

namespace {

using Clock = std::chrono::steady_clock;

/// A cheap monotone tick counter for the step profile: the time-stamp counter where there
/// is one (x86-64; constant and non-stop on current CPUs), read in about 15 ns on a virtual
/// machine against about 40 ns for steady_clock, which matters at 7 reads a step; the
/// steady clock's own ticks elsewhere. Ticks become seconds with a rate measured against
/// steady_clock over the whole run (TickRate).
std::uint64_t ticks() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
#endif
}

/// Seconds per tick, from two readings of both clocks: one when the simulation is built,
/// one when it finishes.
class TickRate {
 public:
  TickRate() : ticks_(ticks()), time_(Clock::now()) {}
  double seconds_per_tick() const {
    const std::uint64_t dt = ticks() - ticks_;
    const double ds = std::chrono::duration<double>(Clock::now() - time_).count();
    return dt > 0 ? ds / static_cast<double>(dt) : 0.0;
  }

 private:
  std::uint64_t ticks_;
  Clock::time_point time_;
};

/// Splits a step's time into phases: each lap() adds the ticks since the previous lap (or
/// the start) to a phase's sum. One read per phase boundary instead of two per phase.
class PhaseClock {
 public:
  PhaseClock() : last_(ticks()) {}
  void lap(std::uint64_t& sink) {
    const std::uint64_t now = ticks();
    sink += now - last_;
    last_ = now;
  }

 private:
  std::uint64_t last_;
};

/// Ticks spent in each phase of step(), turned into RunProfile seconds at the end.
struct PhaseTicks {
  std::uint64_t vehicles = 0, measure = 0, step = 0, contacts = 0;
};

constexpr double kRestingSpeed = 0.01;  // m/s: slower than this a vehicle at its goal rests

bool finite_body(const b2Body& body) {
  // One test instead of six: no float is above 3.4e38, so a sum of finite ones is finite in
  // double, and an infinity or a NaN among them makes the sum infinite or NaN.
  const b2Vec2 p = body.GetPosition();
  const b2Vec2 v = body.GetLinearVelocity();
  const double sum = static_cast<double>(p.x) + static_cast<double>(p.y) + static_cast<double>(body.GetAngle()) +
                     static_cast<double>(v.x) + static_cast<double>(v.y) + static_cast<double>(body.GetAngularVelocity());
  return std::isfinite(sum);
}

/// Whether two models drive the same: every field equal (a model has no operator==).
bool same_model(const VehicleModel& a, const VehicleModel& b) {
  static_assert(sizeof(VehicleModel) == sizeof(std::string) + 9 * sizeof(double),
                "VehicleModel gained a field: compare it here");
  return a.name == b.name && a.point == b.point && a.length == b.length && a.width == b.width &&
         a.wheelbase == b.wheelbase && a.max_steer == b.max_steer && a.max_speed == b.max_speed &&
         a.max_accel == b.max_accel && a.max_steer_rate == b.max_steer_rate && a.mass == b.mass;
}

/// Frees a block from allocate_large_buffer() (of `bytes`).
struct FreeLargeBuffer {
  std::size_t bytes = 0;
  void operator()(void* p) const { free_large_buffer(p, bytes); }
};

std::string obstacle_name(int index) { return "obstacle[" + std::to_string(index) + "]"; }

}  // namespace

double run_duration(const Scenario& scenario, const PlanResult& plan) {
  if (scenario.sim.duration > 0.0) return scenario.sim.duration;
  double longest = 0.0;
  for (const Trajectory& tr : plan.trajectories) longest = std::max(longest, tr.duration());
  return longest + 20.0;
}

struct Simulation::State {
  State(const Scenario& s, const PlanResult& p) : scenario(s), separation(s), clearance(s) { result.plan = p; }

  const Scenario& scenario;
  std::unique_ptr<b2World> world;
  ContactRecorder contacts;
  std::vector<b2Body*> bodies;
  // Every car's path segment table in one block backed by huge pages where Linux grants
  // them: a step reads one segment of each car, and with a table per allocation a thousand
  // cars touch a thousand 4 kB pages. Declared before `paths`, so it outlives them.
  std::unique_ptr<void, FreeLargeBuffer> segment_block;
  std::unique_ptr<std::pmr::monotonic_buffer_resource> segment_arena;
  std::vector<TrackedPath> paths;
  std::vector<TrackerMemory> memories;
  std::vector<double> steer;               // rad, each car's steering angle
  // The fleet's distinct vehicle models and each car's among them: a fleet has few models,
  // so the ones read at every step stay in the first-level cache (a copy per car was two
  // cache lines per car and step at a thousand cars).
  struct Model {
    VehicleModel model;
    double max_curvature = 0.0;       // 1/m, kappa_max (a tangent: once, not every step)
    double min_turning_radius = 0.0;  // m, R_min
  };
  std::vector<Model> distinct_models;
  std::vector<const Model*> models;
  // Sensed this step, for the separation meters; until then the last step's, whose centre
  // the path length is measured from (the start pose before the first step).
  std::vector<Pose> poses;
  std::vector<TrackingAccumulator> tracking;
  SeparationMeter separation;
  ClearanceMeter clearance;
  RunResult result;
  double dt = 0.01;
  long step_index = 0;
  long steps_limit = 0;
  long next_sample = 0;                    // index of the next trace sample time
  double last_sample_t = -1.0;
  bool failed = false;
  bool resting = false;
  Clock::time_point started;
  TickRate tick_rate;
  PhaseTicks phase;

  double now() const { return static_cast<double>(step_index) * dt; }

  /// Car i's sensed state and its pure-pursuit decision at time t (the memory not yet
  /// committed). A non-finite command becomes a stop, counted.
  TrackerOutput decide(size_t i, double t, VehicleState& state) {
    const b2Body& body = *bodies[i];
    state = read_car_state(body, steer[i]);
    const b2Rot& q = body.GetTransform().q;  // (cos, sin) of the heading, kept by Box2D
    TrackerOutput out = pure_pursuit(paths[i], models[i]->model, scenario.tracker, state, Vec2(q.c, q.s), t,
                                     memories[i], models[i]->max_curvature);
    if (!std::isfinite(out.steer_cmd) || !std::isfinite(out.speed_cmd)) {
      ++result.warnings.non_finite_command;
      out.steer_cmd = steer[i];
      out.speed_cmd = 0.0;
    }
    return out;
  }

  void add_sample(size_t i, double t, const VehicleState& state, const TrackerOutput& out) {
    TraceSample& s = result.trace.emplace_back();
    s.t = t;
    s.vehicle = static_cast<int>(i);
    s.x = state.pose.x;
    s.y = state.pose.y;
    s.heading = state.pose.heading;
    s.speed = state.speed;
    s.steer = steer[i];
    s.steer_cmd = out.steer_cmd;
    s.speed_cmd = out.speed_cmd;
  }

  bool sample_due(double t) const {
    return t >= static_cast<double>(next_sample) * scenario.sim.trace_dt - 1e-9;
  }

  /// The per-car phases in one pass over the cars, each car's in the order of a step: sense,
  /// track, trace (when `sample`), tracking measurements, actuate. A car's phases touch only
  /// its own body and records, so one pass gives what a pass per phase gives, bit for bit,
  /// and reads each car's data once instead of five times.
  void drive_cars(double t, bool sample) {
    const size_t n = bodies.size();
    constexpr size_t kAhead = 4;  // cars: fetch a later car's path segment while this one is tracked
    bool all_resting = true;
    for (size_t i = 0; i < n; ++i) {
      if (i + kAhead < n) {
        // At a thousand cars the segments under a car (the one it is on and the next, where
        // the lookahead point usually lies) are a cache miss each unless asked for early.
        const TrackedPath& later = paths[i + kAhead];
        const size_t k = memories[i + kAhead].segment;
        if (k + 1 < later.segments.size()) {
          __builtin_prefetch(&later.segments[k]);
          __builtin_prefetch(&later.segments[k + 1]);
        }
      }
      VehicleState state;
      const TrackerOutput out = decide(i, t, state);
      memories[i] = out.memory;
      if (sample) add_sample(i, t, state, out);
      // measure: this car's tracking errors
      const Vec2 centre = state.pose.position();
      tracking[i].add(out, t, dt, models[i]->min_turning_radius);
      tracking[i].path_length += (centre - poses[i].position()).norm();
      poses[i] = state.pose;
      all_resting = all_resting && out.arrived && std::abs(state.speed) < kRestingSpeed;
      // actuate: steering within lock and rate, then the bicycle's velocity
      const VehicleModel& model = models[i]->model;
      steer[i] = steer_toward(steer[i], out.steer_cmd, model, dt);
      // At the demanded angle atan(L kappa) (not held back by rate or lock), tan is L kappa:
      // one tan less per car and step, most of the time.
      const double tan_steer =
          steer[i] == out.steer_demanded ? model.wheelbase * out.curvature_demanded : std::tan(steer[i]);
      apply_bicycle_velocity(*bodies[i], model, tan_steer, out.speed_cmd, dt);
    }
    resting = all_resting;
  }

  void record_collisions(double t) {
    for (const BegunContact& c : contacts.take()) {
      BodyTag a = c.a;
      BodyTag b = c.b;
      if (a.kind != BodyKind::vehicle || (b.kind == BodyKind::vehicle && b.index < a.index)) std::swap(a, b);
      if (a.kind != BodyKind::vehicle) continue;  // static against static cannot touch
      CollisionEvent e;
      e.t = t;
      e.a = scenario.vehicles[static_cast<size_t>(a.index)].name;
      switch (b.kind) {
        case BodyKind::vehicle:
          e.kind = CollisionKind::vehicle_vehicle;
          e.b = scenario.vehicles[static_cast<size_t>(b.index)].name;
          break;
        case BodyKind::obstacle:
          e.kind = CollisionKind::vehicle_obstacle;
          e.b = obstacle_name(b.index);
          break;
        default:
          e.kind = CollisionKind::vehicle_wall;
          e.b = "wall";
          break;
      }
      e.x = c.point.x;
      e.y = c.point.y;
      e.relative_speed = c.relative_speed;
      result.collisions.push_back(e);
    }
  }

  void check_finite(double t) {
    for (size_t i = 0; i < bodies.size(); ++i) {
      if (finite_body(*bodies[i])) continue;
      ++result.warnings.non_finite_state;
      if (!failed) {
        failed = true;
        result.status = RunStatus::numerical_failure;
        result.message = "vehicle " + scenario.vehicles[i].name + ": non-finite body state at t = " + std::to_string(t) + " s";
      }
    }
  }
};

Simulation::Simulation(const Scenario& scenario, const PlanResult& plan) {
  if (const auto problem = execution_problem(scenario)) throw std::invalid_argument(*problem);
  if (plan.trajectories.size() != scenario.vehicles.size())
    throw std::invalid_argument("the plan has " + std::to_string(plan.trajectories.size()) + " trajectories for " +
                                std::to_string(scenario.vehicles.size()) + " vehicles");
  for (const Trajectory& tr : plan.trajectories) {
    if (tr.points.empty() || !(tr.dt > 0.0) || !std::isfinite(tr.dt))
      throw std::invalid_argument("trajectory of " + tr.vehicle + " is empty or has no positive time step");
    for (const Vec2& p : tr.points)
      if (!p.allFinite()) throw std::invalid_argument("trajectory of " + tr.vehicle + " has a non-finite waypoint");
  }
  const auto t0 = Clock::now();
  state_ = std::make_unique<State>(scenario, plan);
  State& s = *state_;
  s.started = t0;
  s.dt = scenario.sim.dt;
  s.steps_limit = static_cast<long>(std::ceil(run_duration(scenario, plan) / s.dt - 1e-9));
  s.world = make_world(scenario);
  s.world->SetContactListener(&s.contacts);
  const size_t n = scenario.vehicles.size();
  {
    size_t bytes = 0;
    for (const Trajectory& tr : plan.trajectories) bytes += (tr.points.size() + 1) * sizeof(PathSegment);
    s.segment_block = std::unique_ptr<void, FreeLargeBuffer>(allocate_large_buffer(bytes), FreeLargeBuffer{bytes});
    // More than the block holds (it cannot, by the sum above) would come from the heap.
    s.segment_arena = std::make_unique<std::pmr::monotonic_buffer_resource>(s.segment_block.get(), bytes);
  }
  std::pmr::memory_resource* segment_memory = s.segment_arena.get();
  s.paths.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const VehicleSpec& v = scenario.vehicles[i];
    s.bodies.push_back(add_car_body(*s.world, v, static_cast<int>(i)));
    s.paths.push_back(make_tracked_path(plan.trajectories[i], v.goal.heading, segment_memory));
    s.poses.push_back(v.start);
  }
  s.distinct_models.reserve(n);  // never reallocated below: `models` points into it
  for (const VehicleSpec& v : scenario.vehicles) {
    auto same = std::find_if(s.distinct_models.begin(), s.distinct_models.end(),
                             [&](const State::Model& m) { return same_model(m.model, v.model); });
    if (same == s.distinct_models.end())
      same = s.distinct_models.insert(same, {v.model, v.model.max_curvature(), v.model.min_turning_radius()});
    s.models.push_back(&*same);
  }
  s.memories.resize(n);
  s.steer.assign(n, 0.0);
  s.tracking.resize(n);
  // Room for the whole trace up front (up to 64 MB): growing it copies every sample.
  const double samples = std::ceil(s.steps_limit * s.dt / scenario.sim.trace_dt) + 2.0;
  const double capacity = std::min(samples * static_cast<double>(n), 64e6 / sizeof(TraceSample));
  s.result.trace.reserve(static_cast<size_t>(capacity));  // in huge pages (Trace's allocator)
  s.result.status = RunStatus::completed;
  s.result.profile.setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

Simulation::~Simulation() = default;

bool Simulation::finished() const {
  const State& s = *state_;
  return s.failed || s.step_index >= s.steps_limit || (s.resting && s.scenario.sim.stop_when_arrived);
}

double Simulation::time() const { return state_->now(); }

long Simulation::max_steps() const { return state_->steps_limit; }

void Simulation::step() {
  if (finished()) return;
  State& s = *state_;
  PhaseTicks& prof = s.phase;
  const double t = s.now();
  PhaseClock clock;
  // the cars: sense, track, trace (every sim.trace_dt), tracking measurements, actuate
  const bool sample = s.sample_due(t);
  s.drive_cars(t, sample);
  if (sample) {
    s.last_sample_t = t;
    s.next_sample = static_cast<long>(std::floor(t / s.scenario.sim.trace_dt + 1e-9)) + 1;
  }
  clock.lap(prof.vehicles);
  // measure: separations at t, from the poses just sensed
  s.separation.add(s.poses);
  s.clearance.add(s.poses);
  clock.lap(prof.measure);
  // world step: contacts begin at the positions of time t
  s.world->Step(static_cast<float>(s.dt), s.scenario.sim.velocity_iterations, s.scenario.sim.position_iterations);
  clock.lap(prof.step);
  // contacts: the buffer filled in BeginContact becomes collision events
  s.record_collisions(t);
  clock.lap(prof.contacts);
  ++s.step_index;
  ++s.result.profile.steps;
  // finiteness: a non-finite body stops the run with a status
  s.check_finite(s.now());
  clock.lap(prof.measure);
}

RunResult Simulation::finish() {
  State& s = *state_;
  const double t = s.now();
  if (!s.failed) {
    // The state at the end: arrivals, the last stretch of path, the last trace sample.
    const bool sample = s.last_sample_t < t - 1e-12;
    for (size_t i = 0; i < s.bodies.size(); ++i) {
      VehicleState state;
      const TrackerOutput out = s.decide(i, t, state);
      if (out.arrived && s.tracking[i].time_to_goal < 0.0) s.tracking[i].time_to_goal = t;
      s.tracking[i].path_length += (state.pose.position() - s.poses[i].position()).norm();
      if (sample) s.add_sample(i, t, state, out);
    }
    if (sample) s.last_sample_t = t;
  }
  RunResult& r = s.result;
  r.simulated_time = t;
  const size_t n = s.bodies.size();
  for (size_t i = 0; i < n; ++i) {
    const TrackingAccumulator& a = s.tracking[i];
    VehicleMetrics m;
    m.name = s.scenario.vehicles[i].name;
    m.reached_goal = a.time_to_goal >= 0.0;
    m.time_to_goal = a.time_to_goal;
    m.path_length = a.path_length;
    m.cross_track_rms = a.cross_track_samples > 0 ? std::sqrt(a.cross_track_sq_sum / static_cast<double>(a.cross_track_samples)) : 0.0;
    m.cross_track_max = a.cross_track_max;
    m.schedule_error_max = a.schedule_error_max;
    plan_curvature_violations(r.plan.trajectories[i], s.scenario.vehicles[i].model, m.plan_violations, m.plan_curvature_ratio_max);
    m.steer_saturation_s = a.steer_saturation_s;
    m.demanded_curvature_max = a.demanded_ratio_max;
    r.vehicles.push_back(m);
  }
  if (n >= 2 && std::isfinite(s.separation.minimum())) r.min_vehicle_separation = s.separation.minimum();
  if (std::isfinite(s.clearance.minimum())) r.min_obstacle_clearance = s.clearance.minimum();
  bool all_arrived = true;
  for (const VehicleMetrics& m : r.vehicles) all_arrived = all_arrived && m.reached_goal;
  r.success = r.status == RunStatus::completed && all_arrived && r.collisions.empty();
  const double per_tick = s.tick_rate.seconds_per_tick();
  const PhaseTicks& ph = s.phase;
  r.profile.vehicles_s = per_tick * static_cast<double>(ph.vehicles);
  r.profile.measure_s = per_tick * static_cast<double>(ph.measure);
  r.profile.step_s = per_tick * static_cast<double>(ph.step);
  r.profile.contacts_s = per_tick * static_cast<double>(ph.contacts);
  r.profile.total_s = std::chrono::duration<double>(Clock::now() - s.started).count();
  return std::move(r);
}

}  // namespace fleetbed::sim
