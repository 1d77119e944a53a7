#pragma once
// A small known scene shared by the record and renders tests: a walled 20 m x 20 m world, a circle
// in the middle, a box at the top, two vehicles with straight-line plans and a synthetic
// trace that follows them, and one collision.

#include "fleetbed/core/trajectory.h"
#include "fleetbed/plan/plan_result.h"
#include "fleetbed/record/run_folder.h"
#include "fleetbed/record/trace.h"
#include "fleetbed/scenario/scenario.h"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fleetbed::test {

struct TestRun {
  Scenario scenario;
  std::vector<Trajectory> plan;
  std::vector<IterationRecord> history;
  Trace trace;
  std::vector<CollisionEvent> collisions;
};

inline TestRun make_test_run(int trace_steps = 40, double trace_dt = 0.1) {
  TestRun run;
  Scenario& s = run.scenario;
  s.name = "render-test";
  s.world.bounds = Bounds{Vec2(-10, -10), Vec2(10, 10)};
  s.world.obstacles.push_back(Obstacle::circle(Vec2(0, 0), 2.0));
  s.world.obstacles.push_back(Obstacle::box(Vec2(0, 8), Vec2(4, 1.5), 0.0));
  VehicleSpec a;
  a.name = "alpha";
  a.start = {-7, -6, 0};
  a.goal = {7, -6, 0};
  VehicleSpec b;
  b.name = "bravo";
  b.start = {-7, 4, 0};
  b.goal = {7, 4, 0};
  s.vehicles = {a, b};
  const double duration = trace_steps * trace_dt;
  for (const VehicleSpec& v : s.vehicles) {
    Trajectory tr;
    tr.vehicle = v.name;
    tr.dt = duration / 20.0;
    for (int k = 0; k <= 20; ++k) {
      const double f = k / 20.0;
      // A bump in the middle of bravo's plan makes sharp corners: turning-radius violations.
      const double bump = (v.name == "bravo" && k == 10) ? 0.7 : 0.0;
      tr.points.emplace_back(v.start.x + f * (v.goal.x - v.start.x), v.start.y + bump);
    }
    run.plan.push_back(tr);
  }
  for (int i = 0; i <= trace_steps; ++i) {
    const double t = i * trace_dt;
    for (int r = 0; r < 2; ++r) {
      TraceSample smp;
      smp.t = t;
      smp.vehicle = r;
      const Vec2 p = position_at_time(run.plan[static_cast<size_t>(r)], t);
      smp.x = p.x();
      smp.y = s.vehicles[static_cast<size_t>(r)].start.y;
      smp.heading = 0.05 * std::sin(t);
      smp.speed = 14.0 / duration;
      smp.steer = 0.3 * std::sin(2.0 * t);
      run.trace.push_back(smp);
    }
  }
  for (int k = 0; k < 30; ++k) {
    IterationRecord rec;
    rec.iteration = k;
    rec.grad_norm = 50.0 * std::exp(-0.25 * k);
    rec.cost_total = rec.grad_norm;
    run.history.push_back(rec);
  }
  CollisionEvent e;
  e.t = 0.5 * duration;
  e.kind = CollisionKind::vehicle_wall;
  e.a = "alpha";
  e.b = "wall";
  e.x = 0.0;
  e.y = -9.9;
  e.relative_speed = 0.7;
  run.collisions.push_back(e);
  return run;
}

/// The test run as a run folder's record: a completed execution that saw the collision.
inline RunRecord make_test_record(const TestRun& run) {
  RunRecord record;
  record.scenario = run.scenario;
  record.plan.status = PlannerStatus::max_iterations;
  record.plan.iterations = static_cast<int>(run.history.size());
  record.plan.final_grad_norm = run.history.back().grad_norm;
  record.plan.wall_time_s = 0.25;
  record.plan.trajectories = run.plan;
  record.plan.history = run.history;
  record.trace = run.trace;
  ExecutionReport e;
  e.status = "completed";
  e.simulated_time = run.trace.empty() ? 0.0 : run.trace.back().t;
  e.collisions = run.collisions;
  e.min_vehicle_separation = 9.5;
  e.min_obstacle_clearance = 0.125;
  e.non_finite_command = 2;
  for (const VehicleSpec& v : run.scenario.vehicles) {
    VehicleExecution m;
    m.name = v.name;
    m.reached_goal = v.name == "alpha";
    if (m.reached_goal) m.time_to_goal = 3.5;
    m.path_length = 14.0;
    m.cross_track_rms = 0.01;
    m.plan_violations = v.name == "bravo" ? 2 : 0;
    e.vehicles.push_back(m);
  }
  e.timing.plan_s = 0.25;
  e.timing.total_s = 0.75;
  e.timing.steps = 400;
  record.execution = e;
  return record;
}

/// A fresh empty folder under the system temp folder, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("fleetbed_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    if (std::getenv("FLEETBED_KEEP_TEST_OUTPUT") == nullptr) std::filesystem::remove_all(path);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace fleetbed::test
