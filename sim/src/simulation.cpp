// One execution step by step (DESIGN.md, Execution; docs/execution.md, "A step").
#include "fleetbed/sim/simulation.h"

#include "car.h"
#include "contact_recorder.h"
#include "fleetbed/track/tracker.h"
#include "measurement.h"
#include "world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace fleetbed::sim {

namespace {

using Clock = std::chrono::steady_clock;

/// Splits a step's time into phases: each lap() adds the time since the previous lap (or
/// the start) to a phase's sum (s). One clock read per phase boundary.
class PhaseClock {
 public:
  PhaseClock() : last_(Clock::now()) {}
  void lap(double& seconds) {
    const Clock::time_point now = Clock::now();
    seconds += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  Clock::time_point last_;
};

bool finite_body(const b2Body& body) {
  const b2Vec2 p = body.GetPosition();
  const b2Vec2 v = body.GetLinearVelocity();
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(body.GetAngle()) &&
         std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(body.GetAngularVelocity());
}

std::string obstacle_name(int index) { return "obstacle[" + std::to_string(index) + "]"; }

void check_plan(const Scenario& scenario, const PlanResult& plan) {
  if (const auto problem = execution_problem(scenario)) throw std::invalid_argument(*problem);
  if (plan.trajectories.size() != scenario.vehicles.size())
    throw std::invalid_argument("the plan has " + std::to_string(plan.trajectories.size()) +
                                " trajectories for " + std::to_string(scenario.vehicles.size()) +
                                " vehicles");
  for (const Trajectory& tr : plan.trajectories) {
    if (tr.points.empty() || !(tr.dt > 0.0) || !std::isfinite(tr.dt))
      throw std::invalid_argument("trajectory of " + tr.vehicle +
                                  " is empty or has no positive time step");
    for (const Vec2& p : tr.points)
      if (!p.allFinite())
        throw std::invalid_argument("trajectory of " + tr.vehicle + " has a non-finite waypoint");
    if (!tr.gears.empty() && tr.gears.size() + 1 != tr.points.size())
      throw std::invalid_argument("trajectory of " + tr.vehicle + " has " +
                                  std::to_string(tr.gears.size()) + " gears for " +
                                  std::to_string(tr.points.size() - 1) + " segments");
  }
}

}  // namespace

namespace {

/// The physics steps of a run of `duration` s at `dt` s a step, at most
/// limits::kMaxSimSteps. The loader and the external-plan reader keep runs within that
/// limit with a clear message; a plan that reaches the simulation without passing either is
/// cut there instead of overflowing the count (NaN gives no step).
long step_count(double duration, double dt) {
  const double steps = std::ceil(duration / dt - 1e-9);
  if (!(steps > 0.0)) return 0;
  return static_cast<long>(std::min(steps, limits::kMaxSimSteps));
}

}  // namespace

double run_duration(const Scenario& scenario, const PlanResult& plan) {
  if (scenario.sim.duration > 0.0) return scenario.sim.duration;
  double longest = 0.0;
  for (const Trajectory& tr : plan.trajectories) longest = std::max(longest, tr.duration());
  return longest + 20.0;
}

/// What a run reads and never changes (STYLE.md 4): the scenario, each car's tracked plan
/// and turning radius, the step and its count.
struct Simulation::Model {
  Model(const Scenario& s, const PlanResult& plan)
      : scenario(s), dt(s.sim.dt), steps_limit(step_count(run_duration(s, plan), s.sim.dt)) {
    for (size_t i = 0; i < s.vehicles.size(); ++i) {
      paths.push_back(make_tracked_path(plan.trajectories[i], s.vehicles[i].start.heading,
                                        s.vehicles[i].goal.heading, s.vehicles[i].model.wheelbase));
      min_turning_radius.push_back(s.vehicles[i].model.min_turning_radius());
    }
  }
  const VehicleModel& car(size_t i) const { return scenario.vehicles[i].model; }

  const Scenario& scenario;
  std::vector<TrackedPath> paths;
  std::vector<double> min_turning_radius;  // m, R_min of each car
  double dt;                               // s, sim.dt
  long steps_limit;                        // steps the run takes at most
};

/// What a run changes from step to step: the world, each car's actuator and tracker
/// memory, this step's readings and decisions, and the measurements so far.
struct Simulation::State {
  State(const Scenario& s, const PlanResult& p) : separation(s), clearance(s) { result.plan = p; }

  std::unique_ptr<b2World> world;
  ContactRecorder contacts;
  std::vector<b2Body*> bodies;
  std::vector<double> steer;  // rad, each car's steering angle
  std::vector<TrackerMemory> memories;
  std::vector<VehicleState> sensed;      // this step's readings
  std::vector<TrackerOutput> decisions;  // this step's tracker decisions
  // The poses measured last, whose centre the path length is measured from (the start
  // poses before the first step); after measure(), this step's.
  std::vector<Pose> poses;
  std::vector<TrackingAccumulator> tracking;
  SeparationMeter separation;
  ClearanceMeter clearance;
  RunResult result;
  long step_index = 0;
  long next_sample = 0;  // index of the next trace sample time
  double last_sample_t = -1.0;
  bool failed = false;
  bool resting = false;
  Clock::time_point started;

  double now(const Model& m) const { return static_cast<double>(step_index) * m.dt; }
  bool sample_due(const Model& m, double t) const {
    return t >= static_cast<double>(next_sample) * m.scenario.sim.trace_dt - 1e-9;
  }
  // The phases of a step (Simulation::step()), each over every car.
  void sense();
  void track(const Model& m, double t);
  void record(double t);
  void measure(const Model& m, double t);
  void actuate(const Model& m);
  void record_collisions(const Model& m, double t);
  void check_finite(const Model& m, double t);
};

/// Every car's pose, speed and heading vector from its body, and its steering angle.
void Simulation::State::sense() {
  for (size_t i = 0; i < bodies.size(); ++i) sensed[i] = read_car_state(*bodies[i], steer[i]);
}

/// Every car's pure-pursuit decision at t from what was sensed (the memories not yet
/// committed). A non-finite command becomes a stop, counted.
void Simulation::State::track(const Model& m, double t) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    TrackerOutput& out = decisions[i];
    out = pure_pursuit(m.paths[i], m.car(i), m.scenario.tracker, sensed[i], t, memories[i]);
    if (!std::isfinite(out.steer_cmd) || !std::isfinite(out.speed_cmd)) {
      ++result.warnings.non_finite_command;
      out.steer_cmd = steer[i];
      out.speed_cmd = 0.0;
    }
  }
}

/// One trace sample per car at t: the state sensed and the commands just decided.
void Simulation::State::record(double t) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    const VehicleState& state = sensed[i];
    const TrackerOutput& out = decisions[i];
    TraceSample& sample = result.trace.emplace_back();
    sample.t = t;
    sample.vehicle = static_cast<int>(i);
    sample.x = state.pose.x;
    sample.y = state.pose.y;
    sample.heading = state.pose.heading;
    sample.speed = state.speed;
    sample.steer = steer[i];
    sample.steer_cmd = out.steer_cmd;
    sample.speed_cmd = out.speed_cmd;
  }
  last_sample_t = t;
}

/// The measurements of a step at t: each car's tracking errors and path length (the
/// decisions committed to the memories), whether all rest at their goals, then the
/// separations and obstacle clearances of the poses just sensed.
void Simulation::State::measure(const Model& m, double t) {
  bool all_resting = true;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const VehicleState& state = sensed[i];
    const TrackerOutput& out = decisions[i];
    memories[i] = out.memory;
    tracking[i].add(out, t, m.dt, m.min_turning_radius[i]);
    tracking[i].path_length += (state.pose.position() - poses[i].position()).norm();
    poses[i] = state.pose;
    all_resting = all_resting && out.arrived && std::abs(state.speed) < kRestingSpeed;
  }
  resting = all_resting;
  separation.add(poses);
  clearance.add(poses);
}

/// Every car's steering actuator toward its command, then the bicycle's velocity.
void Simulation::State::actuate(const Model& m) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    const VehicleModel& car = m.car(i);
    const TrackerOutput& out = decisions[i];
    steer[i] = steer_toward(steer[i], out.steer_cmd, car, m.dt);
    apply_bicycle_velocity(*bodies[i], car, steering_tangent(steer[i], out, car), out.speed_cmd,
                           m.dt);
  }
}

/// The contacts begun in the last world step (at time t) as collision events.
void Simulation::State::record_collisions(const Model& m, double t) {
  for (const BegunContact& c : contacts.take()) {
    BodyTag a = c.a;
    BodyTag b = c.b;
    if (a.kind != BodyKind::vehicle || (b.kind == BodyKind::vehicle && b.index < a.index))
      std::swap(a, b);
    if (a.kind != BodyKind::vehicle) continue;  // static against static cannot touch
    CollisionEvent e;
    e.t = t;
    e.a = m.scenario.vehicles[static_cast<size_t>(a.index)].name;
    switch (b.kind) {
      case BodyKind::vehicle:
        e.kind = CollisionKind::vehicle_vehicle;
        e.b = m.scenario.vehicles[static_cast<size_t>(b.index)].name;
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

/// A non-finite body state at t stops the run with a status; each one is counted.
void Simulation::State::check_finite(const Model& m, double t) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (finite_body(*bodies[i])) continue;
    ++result.warnings.non_finite_state;
    if (!failed) {
      failed = true;
      result.status = RunStatus::numerical_failure;
      result.message = "vehicle " + m.scenario.vehicles[i].name +
                       ": non-finite body state at t = " + std::to_string(t) + " s";
    }
  }
}

Simulation::Simulation(const Scenario& scenario, const PlanResult& plan) {
  check_plan(scenario, plan);
  const Clock::time_point t0 = Clock::now();
  model_ = std::make_unique<Model>(scenario, plan);
  state_ = std::make_unique<State>(scenario, plan);
  const Model& m = *model_;
  State& s = *state_;
  s.started = t0;
  s.world = make_world(scenario);
  s.world->SetContactListener(&s.contacts);
  const size_t n = scenario.vehicles.size();
  for (size_t i = 0; i < n; ++i) {
    s.bodies.push_back(add_car_body(*s.world, scenario.vehicles[i], static_cast<int>(i)));
    s.poses.push_back(scenario.vehicles[i].start);
  }
  s.steer.assign(n, 0.0);
  s.memories.resize(n);
  s.sensed.resize(n);
  s.decisions.resize(n);
  s.tracking.resize(n);
  // Room for the whole trace up front (up to 64 MB): growing it copies every sample.
  const double samples = std::ceil(m.steps_limit * m.dt / scenario.sim.trace_dt) + 2.0;
  const double capacity = std::min(samples * static_cast<double>(n), 64e6 / sizeof(TraceSample));
  reserve_trace(s.result.trace, static_cast<size_t>(capacity));
  s.result.status = RunStatus::completed;
  s.result.profile.setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

Simulation::~Simulation() = default;

bool Simulation::finished() const {
  const State& s = *state_;
  return s.failed || s.step_index >= model_->steps_limit ||
         (s.resting && model_->scenario.sim.stop_when_arrived);
}

double Simulation::time() const { return state_->now(*model_); }

long Simulation::max_steps() const { return model_->steps_limit; }

void Simulation::step() {
  if (finished()) return;
  const Model& m = *model_;
  State& s = *state_;
  RunProfile& profile = s.result.profile;
  const double t = s.now(m);
  PhaseClock clock;
  // sense: every car's pose, speed and steering angle at t
  s.sense();
  clock.lap(profile.sense_s);
  // track: every car's pure-pursuit command from its state at t
  s.track(m, t);
  clock.lap(profile.track_s);
  // record: a trace sample of every car every sim.trace_dt (a step without one has no
  // record phase to time: one clock read fewer)
  if (s.sample_due(m, t)) {
    s.record(t);
    s.next_sample = static_cast<long>(std::floor(t / m.scenario.sim.trace_dt + 1e-9)) + 1;
    clock.lap(profile.record_s);
  }
  // measure: tracking errors, path lengths, separations and clearances at t
  s.measure(m, t);
  clock.lap(profile.measure_s);
  // actuate: steering within lock and rate, then the bicycle's velocity
  s.actuate(m);
  clock.lap(profile.actuate_s);
  // step Box2D: contacts begin at the positions of time t
  s.world->Step(static_cast<float>(m.dt), m.scenario.sim.velocity_iterations,
                m.scenario.sim.position_iterations);
  clock.lap(profile.step_s);
  // contacts: the buffer filled in BeginContact becomes collision events (timed only when
  // a contact began)
  if (!s.contacts.empty()) {
    s.record_collisions(m, t);
    clock.lap(profile.contacts_s);
  }
  ++s.step_index;
  ++profile.steps;
  // finiteness (timed with measure): a non-finite body stops the run with a status
  s.check_finite(m, s.now(m));
  clock.lap(profile.measure_s);
}

RunResult Simulation::finish() {
  const Model& m = *model_;
  State& s = *state_;
  const double t = s.now(m);
  if (!s.failed) {
    // The state at the end: arrivals, the last stretch of path, the last trace sample.
    s.sense();
    s.track(m, t);
    for (size_t i = 0; i < s.bodies.size(); ++i) {
      if (s.decisions[i].arrived && s.tracking[i].time_to_goal < 0.0)
        s.tracking[i].time_to_goal = t;
      s.tracking[i].path_length += (s.sensed[i].pose.position() - s.poses[i].position()).norm();
    }
    if (s.last_sample_t < t - 1e-12) s.record(t);
  }
  RunResult& r = s.result;
  r.simulated_time = t;
  const size_t n = s.bodies.size();
  for (size_t i = 0; i < n; ++i) {
    const TrackingAccumulator& a = s.tracking[i];
    VehicleMetrics vm;
    vm.name = m.scenario.vehicles[i].name;
    vm.reached_goal = a.time_to_goal >= 0.0;
    vm.time_to_goal = a.time_to_goal;
    vm.path_length = a.path_length;
    vm.cross_track_rms =
        a.cross_track_samples > 0
            ? std::sqrt(a.cross_track_sq_sum / static_cast<double>(a.cross_track_samples))
            : 0.0;
    vm.cross_track_max = a.cross_track_max;
    vm.schedule_error_max = a.schedule_error_max;
    plan_curvature_violations(r.plan.trajectories[i], m.car(i), vm.plan_violations,
                              vm.plan_curvature_ratio_max);
    vm.steer_saturation_s = a.steer_saturation_s;
    vm.demanded_curvature_max = a.demanded_ratio_max;
    vm.outcome = vehicle_outcome(
        m.scenario.vehicles[i], m.scenario.tracker, s.sensed[i].pose, s.sensed[i].speed,
        vm.reached_goal, collisions_of(r.collisions, vm.name), r.status == RunStatus::completed);
    r.vehicles.push_back(vm);
  }
  if (n >= 2 && std::isfinite(s.separation.minimum()))
    r.min_vehicle_separation = s.separation.minimum();
  if (std::isfinite(s.clearance.minimum())) r.min_obstacle_clearance = s.clearance.minimum();
  // A run succeeds when every vehicle does (which needs the run completed).
  r.success = r.status == RunStatus::completed;
  for (const VehicleMetrics& vm : r.vehicles) r.success = r.success && vm.outcome.succeeded();
  r.plan_check = check_plan(m.scenario, r.plan.trajectories);
  r.profile.total_s = std::chrono::duration<double>(Clock::now() - s.started).count();
  return std::move(r);
}

}  // namespace fleetbed::sim
