// The search-then-CHOMP planner: a car through an off-centre gap gains clearance, two cars
// passing each other gain separation, and every plan keeps the lock, the speed and the
// acceleration bound, its ends, cusps and timing; the same input gives the same plan.
#include "fleetbed/plan/search_chomp.h"

#include "fleetbed/plan/plan_check.h"
#include "fleetbed/scenario/generators.h"

#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fleetbed {
namespace {

VehicleSpec car(const std::string& name, Pose start, Pose goal) {
  return test::agv(name, start, goal);
}

// A car along y = 0 through a gap between two discs of radius 0.5 at x = 7: the gap spans
// y = -1.7 ... 0.7, so the straight path keeps 0.35 m to the upper disc and 1.35 m to the
// lower one; centred in the gap it would keep 0.85 m to both.
Scenario off_centre_gap() {
  Scenario s;
  s.world.bounds = Bounds{{-4, -8}, {18, 8}};
  s.world.obstacles = {Obstacle::circle({7, 1.2}, 0.5), Obstacle::circle({7, -2.2}, 0.5)};
  s.vehicles = {car("a", {0, 0, 0}, {14, 0, 0})};
  return s;
}

// Two cars passing each other on lines 0.9 m apart: 0.2 m between their sides.
Scenario passing_cars() {
  Scenario s;
  s.world.bounds = Bounds{{-4, -6}, {20, 7}};
  s.vehicles = {car("east", {0, 0, 0}, {16, 0, 0}), car("west", {16, 0.9, kPi}, {0, 0.9, kPi})};
  return s;
}

// Largest rear-axle curvature inside the stretches (the checker's conversion of the body
// centre's Menger curvature), in units of kappa_max; cusps and rests skipped.
double worst_axle_curvature(const Trajectory& t, const VehicleModel& m) {
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < t.points.size(); ++k) {
    const Vec2 &a = t.points[k - 1], &b = t.points[k], &c = t.points[k + 1];
    if ((b - a).norm() < 1e-9 || (c - b).norm() < 1e-9 || t.gear(k - 1) != t.gear(k)) continue;
    const double centre = std::abs(menger_curvature(a, b, c));
    const double lead = 0.5 * centre * m.wheelbase;
    worst = std::max(worst, centre / std::sqrt(1.0 - lead * lead) / m.max_curvature());
  }
  return worst;
}

// Largest |a| by the checker's convention (signed chord speeds, at rest before and after).
double worst_accel(const Trajectory& t) {
  std::vector<double> v{0.0};
  for (std::size_t k = 0; k + 1 < t.points.size(); ++k)
    v.push_back(gear_sign(t.gear(k)) * (t.points[k + 1] - t.points[k]).norm() / t.dt);
  v.push_back(0.0);
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k)
    worst = std::max(worst, std::abs(v[k + 1] - v[k]) / t.dt);
  return worst;
}

// What every refined plan must keep of its search plan and of the car.
void expect_feasible_refinement(const Scenario& s, const PlanResult& search,
                                const PlanResult& refined) {
  ASSERT_EQ(refined.trajectories.size(), search.trajectories.size());
  EXPECT_TRUE(check_plan(s, refined.trajectories).valid());
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const Trajectory &a = search.trajectories[i], &b = refined.trajectories[i];
    const VehicleModel& m = s.vehicles[i].model;
    ASSERT_EQ(b.points.size(), a.points.size());
    EXPECT_EQ(b.dt, a.dt);
    EXPECT_EQ(b.gears, a.gears);
    EXPECT_EQ(b.points.front(), a.points.front());
    EXPECT_EQ(b.points.back(), a.points.back());
    for (std::size_t k = 1; k + 1 < a.points.size(); ++k)
      if (is_cusp(a, k)) {
        EXPECT_EQ(b.points[k], a.points[k]) << "cusp " << k;
      }
    // The stage's own bounds: 2 R_min, 0.95 of the speed limit, 0.9 max_accel (or the
    // search plan's value where that is beyond them; it never is, so these are the bounds).
    EXPECT_LE(worst_axle_curvature(b, m), std::max(1.0 / 2.0, worst_axle_curvature(a, m)) + 1e-9)
        << s.vehicles[i].name;
    EXPECT_LE(worst_accel(b), 0.9 * m.max_accel + 1e-6) << s.vehicles[i].name;
    for (std::size_t k = 0; k + 1 < b.points.size(); ++k) {
      const double limit = b.gear(k) == Gear::reverse ? m.max_reverse_speed : m.max_speed;
      EXPECT_LE((b.points[k + 1] - b.points[k]).norm() / b.dt, 0.95 * limit + 1e-9);
    }
  }
}

TEST(SearchChomp, ACarThroughAnOffCentreGapGainsClearanceAndStaysValid) {
  const Scenario s = off_centre_gap();
  const PlanResult search = plan_search(s);
  ASSERT_EQ(search.status, PlannerStatus::converged) << search.message;
  const PlanResult refined = plan_search_chomp(s);
  ASSERT_TRUE(refined.status == PlannerStatus::converged ||
              refined.status == PlannerStatus::max_iterations)
      << refined.message;
  expect_feasible_refinement(s, search, refined);
  const PlanGaps before = plan_gaps(s, search.trajectories);
  const PlanGaps after = plan_gaps(s, refined.trajectories);
  // The search plan keeps its 0.1 m or a little more; half of the 0.5 m that centring in the
  // gap would add is required.
  EXPECT_GE(after.obstacle, before.obstacle + 0.25) << refined.message;
  EXPECT_GT(refined.iterations, 0);
  EXPECT_EQ(refined.history.size(), static_cast<std::size_t>(refined.iterations) + 1);
}

TEST(SearchChomp, TwoCarsPassingEachOtherGetMoreSeparation) {
  const Scenario s = passing_cars();
  const PlanResult search = plan_search(s);
  ASSERT_EQ(search.status, PlannerStatus::converged) << search.message;
  const PlanResult refined = plan_search_chomp(s);
  expect_feasible_refinement(s, search, refined);
  const PlanGaps before = plan_gaps(s, search.trajectories);
  const PlanGaps after = plan_gaps(s, refined.trajectories);
  EXPECT_GE(after.vehicle, before.vehicle + 0.2) << refined.message;
}

TEST(SearchChomp, AReversingPlanKeepsItsCuspAndItsBounds) {
  // The search planner's wall case: the car backs 4 m away from a wall 0.5 m ahead of it,
  // with a disc beside its way back.
  Scenario s;
  s.world.bounds = Bounds{{-10, -10}, {20, 10}};
  s.world.obstacles = {Obstacle::box({2.1, 0}, {2.0, 19.0}, 0.0), Obstacle::circle({-2, 1.2}, 0.4)};
  s.vehicles = {car("a", {0, 0, 0}, {-4, 0, 0})};
  const PlanResult search = plan_search(s);
  ASSERT_EQ(search.status, PlannerStatus::converged) << search.message;
  const PlanResult refined = plan_search_chomp(s);
  expect_feasible_refinement(s, search, refined);
  EXPECT_GE(plan_gaps(s, refined.trajectories).smallest(),
            plan_gaps(s, search.trajectories).smallest());
}

TEST(SearchChomp, GeneratedYardsStayWithinTheLockAndTheAccelerationBound) {
  for (const char* kind : {"random", "antipodal"}) {
    GeneratorRequest request;
    request.kind = kind;
    request.seed = 1000000;
    const GeneratorResult generated = generate_scenario(request);
    ASSERT_TRUE(generated.ok()) << generated.error;
    const Scenario& s = *generated.scenario;
    const PlanResult search = plan_search(s);
    if (search.status != PlannerStatus::converged) continue;  // the search's failure, not ours
    const PlanResult refined = plan_search_chomp(s);
    SCOPED_TRACE(kind);
    expect_feasible_refinement(s, search, refined);
    EXPECT_GE(plan_gaps(s, refined.trajectories).smallest(),
              plan_gaps(s, search.trajectories).smallest());
  }
}

TEST(SearchChomp, TheSameInputGivesTheSamePlan) {
  const Scenario s = passing_cars();
  const PlanResult a = plan_search_chomp(s);
  const PlanResult b = plan_search_chomp(s);
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t i = 0; i < a.trajectories.size(); ++i)
    EXPECT_EQ(a.trajectories[i].points, b.trajectories[i].points);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.message, b.message);
}

TEST(SearchChomp, AStartPlanTheCheckerRejectsIsRefused) {
  const Scenario s = off_centre_gap();
  PlanResult search = plan_search(s);
  ASSERT_EQ(search.status, PlannerStatus::converged) << search.message;
  search.trajectories[0].points.back() += Vec2(0.5, 0.0);  // misses the goal
  const PlanResult refined = refine_plan(s, search);
  EXPECT_EQ(refined.status, PlannerStatus::invalid_input);
  EXPECT_NE(refined.message.find("rejects the start plan"), std::string::npos) << refined.message;
}

TEST(SearchChomp, AFailedSearchIsReturnedAsItIs) {
  Scenario s = off_centre_gap();
  s.vehicles[0].goal = {7, 1.2, 0};  // on the upper disc
  const PlanResult refined = plan_search_chomp(s);
  EXPECT_EQ(refined.status, PlannerStatus::failed);
  EXPECT_NE(refined.message.find("a"), std::string::npos);
}

}  // namespace
}  // namespace fleetbed
