// Reading external plans (record/external_plan.h): CL-CBS solutions and fleetbed's plan.csv,
// the gear of each segment, the step-time rule and its override, vehicles matched by name,
// and every error with its place.
#include "fleetbed/record/external_plan.h"

#include "fleetbed/plan/plan_check.h"

#include "fleetbed/scenario/import_clcbs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace fleetbed {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Two CL-CBS cars; agent1 is twice as fast as agent0.
Scenario two_cars() {
  Scenario s;
  s.name = "two-cars";
  for (const char* name : {"agent0", "agent1"}) {
    VehicleSpec v;
    v.name = name;
    v.model = clcbs_vehicle_model();
    s.vehicles.push_back(v);
  }
  s.vehicles[0].model.max_speed = 1.0;
  s.vehicles[1].model.max_speed = 2.0;
  return s;
}

// agent0 drives 2 m forward along yaw 0, waits a step, then 1 m back; agent1 (listed
// first) takes CL-CBS's straight reverse step at yaw 0.644: the car faces
// (cos yaw, -sin yaw) = (0.8, -0.6) and moves by (-1.6, +1.2), 2 m backwards.
constexpr const char* kSolution = R"(statistics:
  cost: 1
schedule:
  agent1:
    - {x: 20, y: 10, yaw: 0.644, t: 0}
    - {x: 18.4, y: 11.2, yaw: 0.644, t: 1}
  agent0:
    - {x: 10, y: 5, yaw: 0, t: 0}
    - {x: 12, y: 5, yaw: 0, t: 1}
    - {x: 12, y: 5, yaw: 0, t: 2}
    - {x: 11, y: 5, yaw: 0, t: 3}
)";

ExternalPlanRead read(const std::string& text, const std::string& file = "sol.yaml",
                      ExternalPlanOptions options = {}) {
  return read_external_plan_text(two_cars(), text, file, options);
}

TEST(ExternalPlan, ClcbsSolutionInScenarioOrderWithBodyCentresGearsAndStepTime) {
  const ExternalPlanRead r = read(kSolution);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.format, ExternalPlanFormat::clcbs_solution);
  const PlanResult& plan = *r.plan;
  EXPECT_EQ(plan.status, PlannerStatus::external);
  EXPECT_EQ(plan.source, "sol.yaml");
  ASSERT_EQ(plan.trajectories.size(), 2u);
  const Trajectory& a0 = plan.trajectories[0];
  const Trajectory& a1 = plan.trajectories[1];
  EXPECT_EQ(a0.vehicle, "agent0");
  EXPECT_EQ(a1.vehicle, "agent1");
  // The body centre is 0.5 m ahead of the rear axle (half the 1 m wheelbase).
  ASSERT_EQ(a0.points.size(), 4u);
  EXPECT_NEAR(a0.points[0].x(), 10.5, 1e-12);
  EXPECT_NEAR(a0.points[0].y(), 5.0, 1e-12);
  EXPECT_NEAR(a0.points[3].x(), 11.5, 1e-12);
  // Clockwise yaw 0.644 is heading -0.644: the centre lies 0.5 (0.8, -0.6) ahead.
  EXPECT_NEAR(a1.points[0].x(), 20.0 + 0.5 * std::cos(0.644), 1e-12);
  EXPECT_NEAR(a1.points[0].y(), 10.0 - 0.5 * std::sin(0.644), 1e-12);
  ASSERT_TRUE(a1.end_headings.has_value());
  EXPECT_NEAR(a1.end_headings->start, -0.644, 1e-12);
  // Forward, a wait (keeps the gear: no cusp), then reverse.
  EXPECT_EQ(a0.gears, (std::vector<Gear>{Gear::forward, Gear::forward, Gear::reverse}));
  EXPECT_EQ(a1.gears, (std::vector<Gear>{Gear::reverse}));
  // dt: agent0 needs 2 m / (1 m/s) = 2 s for its longest step, agent1 2 m / (2 m/s) = 1 s.
  EXPECT_DOUBLE_EQ(a0.dt, 2.0);
  EXPECT_DOUBLE_EQ(a1.dt, 2.0);
  EXPECT_PRED2(contains, plan.message, "smallest step time");
}

// The file's precision: CL-CBS writes six significant digits, so 62.9464 is known to
// 5e-5 m and 4.63171 rad to 5e-6 rad; the resolution adds both coordinates' rounding and
// the centre's share of the yaw's (0.5 m from the axle).
TEST(ExternalPlan, CoordinateResolutionFromTheFilesDigits) {
  Scenario s = two_cars();
  const char* six = R"(schedule:
  agent0:
    - {x: 62.9464, y: 5, yaw: 4.63171, t: 0}
  agent1:
    - {x: 20, y: 10.5, yaw: 0, t: 0}
)";
  const ExternalPlanRead r = read_external_plan_text(s, six, "sol.yaml");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.coordinate_resolution, std::sqrt(2.0) * 5e-5 + 0.5 * 5e-6, 1e-15);
  EXPECT_EQ(with_plan_resolution(s, r).check.coordinate_resolution, r.coordinate_resolution);
  s.check.coordinate_resolution = 1.0;  // a larger key stays
  EXPECT_EQ(with_plan_resolution(s, r).check.coordinate_resolution, 1.0);
  EXPECT_EQ(read(kSolution).coordinate_resolution > 0.0, true);  // "0.644": 3 digits
}

// Retimed, a CL-CBS plan keeps its poses at the stretch ends and its gears, starts and ends
// every stretch at rest, and asks the checker for no acceleration above max_accel.
TEST(ExternalPlan, RetimedPlanStartsAndStopsWithinMaxAccel) {
  ExternalPlanOptions options;
  options.retime = RetimeOptions{};
  const ExternalPlanRead r = read(kSolution, "sol.yaml", options);
  ASSERT_TRUE(r.ok()) << r.error;
  const Trajectory& a0 = r.plan->trajectories[0];
  EXPECT_EQ(a0.dt, 0.1);
  EXPECT_NEAR(a0.points.front().x(), 10.5, 1e-12);
  EXPECT_NEAR(a0.points.back().x(), 11.5, 1e-12);
  ASSERT_TRUE(a0.has_reverse());
  // 2 m forward at 0.9 m/s^2 up to agent0's 1 m/s: a trapezoid of 2 / 1 + 1 / 0.9 s, in
  // whole 0.1 s; a wait of one step time (2 s); 1 m back, a triangle of 2 sqrt(1 / 0.9) s.
  const double forward = std::ceil((2.0 + 1.0 / 0.9) / 0.1 - 1e-9) * 0.1;
  const double back = std::ceil(2.0 * std::sqrt(1.0 / 0.9) / 0.1 - 1e-9) * 0.1;
  EXPECT_NEAR(a0.duration(), forward + 2.0 + back, 1e-9);
  Scenario s = two_cars();
  s.vehicles[0].start = {10.5, 5, 0};
  s.vehicles[0].goal = {11.5, 5, 0};
  s.vehicles[1].start = {20.0 + 0.5 * std::cos(0.644), 10.0 - 0.5 * std::sin(0.644), -0.644};
  s.vehicles[1].goal = {18.4 + 0.5 * std::cos(0.644), 11.2 - 0.5 * std::sin(0.644), -0.644};
  for (const PlanViolation& v : check_plan(s, r.plan->trajectories).violations)
    EXPECT_NE(v.kind, PlanViolationKind::acceleration) << v.vehicles[0] << " at " << v.time;
  // Without retiming, at 0.5 s a step, it starts at 4 m/s in one step: 8 m/s^2.
  ExternalPlanOptions stepped;
  stepped.step_time = 0.5;
  bool starts_at_speed = false;
  for (const PlanViolation& v :
       check_plan(s, read(kSolution, "sol.yaml", stepped).plan->trajectories).violations)
    starts_at_speed |= v.kind == PlanViolationKind::acceleration && v.time == 0.0;
  EXPECT_TRUE(starts_at_speed);
}

TEST(ExternalPlan, StepTimeOverrideAndTheRuleAlone) {
  ExternalPlanOptions options;
  options.step_time = 0.25;
  const ExternalPlanRead r = read(kSolution, "sol.yaml", options);
  ASSERT_TRUE(r.ok()) << r.error;
  for (const Trajectory& tr : r.plan->trajectories) EXPECT_EQ(tr.dt, 0.25);
  EXPECT_PRED2(contains, r.plan->message, "--step-time");

  Scenario s = two_cars();
  Trajectory still, moving;
  still.points = {Vec2(0, 0), Vec2(0, 0)};
  moving.points = {Vec2(0, 0), Vec2(3, 4), Vec2(3, 5)};  // a 5 m step at 2 m/s
  EXPECT_DOUBLE_EQ(clcbs_step_time(s, {still, moving}), 2.5);
  EXPECT_DOUBLE_EQ(clcbs_step_time(s, {still, still}), 1.0);  // nothing moves
}

TEST(ExternalPlan, GearsFromMotionAgainstTheHeading) {
  using G = std::vector<Gear>;
  // Heading pi/2 (facing +y): moving -y is reverse; waits take the gear before them, or the
  // first moving segment's at the start.
  const std::vector<Pose> poses = {
      {0, 0, M_PI / 2}, {0, 0, M_PI / 2}, {0, -1, M_PI / 2}, {0, -1, M_PI / 2}, {0, 1, M_PI / 2}};
  EXPECT_EQ(gears_from_motion(poses),
            (G{Gear::reverse, Gear::reverse, Gear::reverse, Gear::forward}));
  EXPECT_EQ(gears_from_motion({{0, 0, 0}, {0, 0, 0}}), (G{Gear::forward}));
  EXPECT_TRUE(gears_from_motion({{0, 0, 0}}).empty());
  // A quarter arc driven forward: the chord is 45 deg off both headings, ahead of their mean.
  EXPECT_EQ(gears_from_motion({{0, 0, 0}, {3, 3, M_PI / 2}}), (G{Gear::forward}));
  EXPECT_EQ(gears_from_motion({{3, 3, M_PI / 2}, {0, 0, 0}}), (G{Gear::reverse}));
}

TEST(ExternalPlan, OneStateScheduleWaitsAtItsPose) {
  const ExternalPlanRead r = read(
      "schedule:\n  agent0:\n    - {x: 1, y: 2, yaw: 0, t: 0}\n"
      "  agent1:\n    - {x: 5, y: 2, yaw: 0, t: 0}\n");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.plan->trajectories[0].points.size(), 2u);
  EXPECT_TRUE(r.plan->trajectories[0].gears.empty());  // all forward
}

TEST(ExternalPlan, ClcbsErrorsNameFileLineColumnAndKey) {
  const auto error = [](const std::string& text, ExternalPlanOptions options = {}) {
    const ExternalPlanRead r = read(text, "sol.yaml", options);
    EXPECT_FALSE(r.ok());
    return r.error;
  };
  EXPECT_PRED2(contains, error(""), "sol.yaml:0:0: (file): empty file: no schedule");
  EXPECT_PRED2(contains, error("schedule: [1\n"), "sol.yaml:2:1: (file): end of sequence");
  EXPECT_PRED2(contains, error("- 1\n"), "sol.yaml:1:1: (file): a CL-CBS solution is a map");
  EXPECT_PRED2(contains, error("statistics: {}\n"), "sol.yaml:1:1: schedule: missing");
  EXPECT_PRED2(contains, error("schedule: 3\n"), "sol.yaml:1:11: schedule: expected a map");
  const std::string agent1 = "  agent1:\n    - {x: 5, y: 2, yaw: 0, t: 0}\n";
  EXPECT_PRED2(contains,
               error("schedule:\n  agent0:\n    - {x: 1, y: 2, yaw: 0, t: 0}\n" + agent1 +
                     "  agent7:\n    - {x: 1, y: 2, yaw: 0, t: 0}\n"),
               "sol.yaml:6:3: schedule.agent7: vehicle 'agent7' is not in the scenario "
               "two-cars");
  EXPECT_PRED2(contains, error("schedule:\n" + agent1),
               "sol.yaml:2:3: schedule: no plan for vehicle 'agent0' of the scenario");
  EXPECT_PRED2(contains, error("schedule:\n  agent0: []\n" + agent1),
               "sol.yaml:2:11: schedule.agent0: expected a non-empty list");
  EXPECT_PRED2(contains,
               error("schedule:\n  agent0:\n    - {x: 1, y: 2, yaw: 0, t: 0}\n"
                     "    - {x: 1, y: 2, yaw: 0, t: 2}\n" +
                     agent1),
               "sol.yaml:4:31: schedule.agent0[1].t: expected step index 1");
  EXPECT_PRED2(contains, error("schedule:\n  agent0:\n    - {x: 1, y: 2, t: 0}\n" + agent1),
               "sol.yaml:3:7: schedule.agent0[0].yaw: missing");
  EXPECT_PRED2(contains,
               error("schedule:\n  agent0:\n    - {x: 1, y: two, yaw: 0, t: 0}\n" + agent1),
               "sol.yaml:3:17: schedule.agent0[0].y: expected a number");
  EXPECT_PRED2(contains,
               error("schedule:\n  agent0:\n    - {x: .nan, y: 2, yaw: 0, t: 0}\n" + agent1),
               "schedule.agent0[0].x: must be finite");
  EXPECT_PRED2(contains, error("schedule:\n  agent0:\n    - 7\n" + agent1),
               "sol.yaml:3:7: schedule.agent0[0]: expected a map");
  // With require_every_vehicle off (fleetbed check), a missing vehicle gets an empty plan.
  ExternalPlanOptions lenient;
  lenient.require_every_vehicle = false;
  const ExternalPlanRead r = read("schedule:\n" + agent1, "sol.yaml", lenient);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(r.plan->trajectories[0].points.empty());
  EXPECT_EQ(r.plan->trajectories[0].vehicle, "agent0");
}

constexpr const char* kHeader = "vehicle,k,t,x,y,heading,curvature\n";

TEST(ExternalPlan, PlanCsvKeepsItsTimesPerVehicle) {
  const std::string text = std::string(kHeader) +
                           "agent1,0,0,0,0,0,0\nagent1,1,0.5,1,0,0,0\n"
                           "agent0,0,0,5,0,0,0\nagent0,1,0.30000000000000004,6,0,0,0\n"
                           "agent0,2,0.6,7,0,0,0\n";
  const ExternalPlanRead r = read(text, "plan.csv");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.format, ExternalPlanFormat::plan_csv);
  EXPECT_EQ(r.plan->status, PlannerStatus::external);
  EXPECT_EQ(r.plan->trajectories[0].vehicle, "agent0");
  EXPECT_EQ(r.plan->trajectories[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(r.plan->trajectories[0].dt, 0.30000000000000004);
  EXPECT_DOUBLE_EQ(r.plan->trajectories[1].dt, 0.5);
}

TEST(ExternalPlan, PlanCsvErrors) {
  const auto error = [](const std::string& text, ExternalPlanOptions options = {}) {
    const ExternalPlanRead r = read(text, "p.csv", options);
    EXPECT_FALSE(r.ok());
    return r.error;
  };
  const std::string agent1 = "agent1,0,0,0,0,0,0\nagent1,1,1,1,0,0,0\n";
  EXPECT_PRED2(contains,
               error(std::string(kHeader) +
                     "agent0,0,0,5,0,0,0\nagent0,1,1,6,0,0,0\n"
                     "agent0,2,2.5,7,0,0,0\n" +
                     agent1),
               "p.csv:4:3: t: waypoint 2 of agent0 is at t = 2.5, expected k * dt = 2");
  EXPECT_PRED2(contains,
               error(std::string(kHeader) + "agent0,0,1,5,0,0,0\nagent0,1,2,6,0,0,0\n" + agent1),
               "p.csv:2:3: t: waypoint 0 of agent0 is at t = 1");
  EXPECT_PRED2(contains,
               error(std::string(kHeader) + agent1 + "agent0,0,0,5,0,0,0\nagent0,1,1,6,0,0,0\n" +
                     "zed,0,0,5,0,0,0\n"),
               "p.csv:6:1: vehicle: vehicle 'zed' is not in the scenario two-cars");
  EXPECT_PRED2(contains, error(std::string(kHeader) + agent1),
               "p.csv:1:1: vehicle: no plan for vehicle 'agent0' of the scenario");
  EXPECT_PRED2(contains, error(std::string(kHeader) + "agent0,0,0,x,0,0,0\n"),
               "p.csv:2: bad number 'x' in column x");
  // strtod reads "nan" and "inf" as numbers: each is refused at its cell, never executed
  // (a NaN time would also pass the k * dt check, every comparison with it being false).
  EXPECT_PRED2(contains,
               error(std::string(kHeader) + "agent0,0,0,5,0,0,0\nagent0,1,1,nan,0,0,0\n" + agent1),
               "p.csv:3:4: x: waypoint 1 of agent0 has x = nan; it must be a finite number");
  EXPECT_PRED2(contains,
               error(std::string(kHeader) + "agent0,0,0,5,0,0,0\nagent0,1,1,6,-inf,0,0\n" + agent1),
               "p.csv:3:5: y: waypoint 1 of agent0 has y = -inf");
  EXPECT_PRED2(contains,
               error(std::string(kHeader) +
                     "agent0,0,0,5,0,0,0\nagent0,1,1,6,0,0,0\nagent0,2,nan,7,0,0,0\n" + agent1),
               "p.csv:4:3: t: waypoint 2 of agent0 has t = nan");
  ExternalPlanOptions timed;
  timed.step_time = 1.0;
  EXPECT_PRED2(contains, error(std::string(kHeader) + agent1, timed),
               "a step time applies to CL-CBS solutions");
}

TEST(ExternalPlan, FormatByNameAndMissingFile) {
  EXPECT_EQ(external_plan_format("out/plan.csv"), ExternalPlanFormat::plan_csv);
  EXPECT_EQ(external_plan_format("sol.yaml"), ExternalPlanFormat::clcbs_solution);
  EXPECT_EQ(external_plan_format("solution"), ExternalPlanFormat::clcbs_solution);
  const ExternalPlanRead r = read_external_plan_file(two_cars(), "/nonexistent/sol.yaml");
  EXPECT_EQ(r.error, "/nonexistent/sol.yaml: no such plan file");
}

}  // namespace
}  // namespace fleetbed
