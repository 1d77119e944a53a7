// The search planner's priorities: the priority loop against a scripted vehicle search
// (who blocks whom is given, so the orders it must try follow by hand), and plan_search() on
// a corridor where the first order fails, a budget that must run out, and starts and goals
// close to obstacles.
#include "fleetbed/plan/search_planner.h"

#include "fleetbed/plan/plan_check.h"
#include "plan/search_priorities.h"

#include "planner_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace fleetbed {
namespace {

using search::FleetOutcome;
using search::Reserved;
using search::VehicleOutcome;

Scenario fleet_of(std::size_t count) {
  Scenario s;
  s.world.bounds = Bounds{{-10, -10}, {40, 10}};
  for (std::size_t i = 0; i < count; ++i) {
    const double x = 4.0 * static_cast<double>(i);
    s.vehicles.push_back(test::agv("v" + std::to_string(i), {x, 0, 0}, {x, 5, 0}));
  }
  return s;
}

// A scripted search: vehicle v fails (charging b) while any b of blockers[v] is planned
// before it, and succeeds otherwise after `cost` expansions. Which vehicles are planned is
// read off the reservations: a planned vehicle holds its last pose for ever.
struct Script {
  std::size_t count = 0;
  std::map<std::size_t, std::set<std::size_t>> blockers;
  std::map<std::size_t, int> needs;  // a vehicle that needs this budget fails with less
  int cost = 10;
  std::vector<std::size_t> searched;  // vehicles in the order they were searched
  std::vector<int> budgets;           // the budget of each search

  search::VehicleSearchFn fn(const Scenario& s) {
    return [this, &s](std::size_t v, const Reserved& others, int budget) {
      searched.push_back(v);
      budgets.push_back(budget);
      VehicleOutcome out;
      out.blocked.assign(others.size(), 0);
      out.parked.assign(others.size(), 0);
      out.expansions = std::min(cost, budget);
      for (std::size_t e = 0, j = 0; j < count; ++j) {
        if (j == v) continue;
        if (others[e]->holds_at_end && blockers[v].count(j)) out.blocked[e] = 5;
        ++e;
      }
      const bool blocked =
          std::any_of(out.blocked.begin(), out.blocked.end(), [](long c) { return c > 0; });
      if (blocked || budget < needs[v] || budget < cost) {  // the whole budget searched
        out.exhausted = true;
        out.expansions = budget;
        out.reason = "scripted";
        return out;
      }
      search::Samples plan;
      plan.poses = {s.vehicles[v].start};
      plan.gears = {Gear::forward};
      out.samples = plan;
      return out;
    };
  }
};

std::vector<std::size_t> identity(std::size_t n) {
  std::vector<std::size_t> o(n);
  for (std::size_t i = 0; i < n; ++i) o[i] = i;
  return o;
}

TEST(SearchPriorities, AFailedVehicleGoesJustBeforeItsBlockerAndThePlansAheadAreKept) {
  const Scenario s = fleet_of(4);
  Script script;
  script.count = 4;
  script.blockers[3] = {1};  // 3 fails while 1 is planned before it
  const FleetOutcome out =
      search::plan_in_priority(s, SearchParams{}, identity(4), 10, script.fn(s));
  ASSERT_TRUE(out.failures.empty());
  ASSERT_EQ(out.orders.size(), 2u);
  EXPECT_EQ(out.orders[0].failures.at(0).vehicle, 3u);
  EXPECT_EQ(out.orders[0].blocked[1], 5);
  EXPECT_TRUE(out.orders[0].blocker_planned[1]);
  EXPECT_EQ(out.orders[1].order, (std::vector<std::size_t>{0, 3, 1, 2}));
  EXPECT_EQ(out.orders[1].reused, 1u);  // vehicle 0's plan is kept
  // 0 1 2 3(fails), then 3 1 2: vehicle 0 is searched once.
  EXPECT_EQ(script.searched, (std::vector<std::size_t>{0, 1, 2, 3, 3, 1, 2}));
  EXPECT_EQ(out.expansions, 20060);  // 3's failed search used its whole budget
  for (std::size_t i = 0; i < 4; ++i) EXPECT_TRUE(out.planned[i].has_value());
}

TEST(SearchPriorities, WhatEarlierFailuresTaughtStillHoldsAfterLaterOnes) {
  // 1 must precede 0, and 3 must precede 1: moving 3 to the front alone would do, but the
  // loop learns it in steps, 1 before 0, then 3 before 1, never losing the first.
  const Scenario s = fleet_of(4);
  Script script;
  script.count = 4;
  script.blockers[1] = {0};
  script.blockers[3] = {1, 0};
  const FleetOutcome out =
      search::plan_in_priority(s, SearchParams{}, identity(4), 10, script.fn(s));
  ASSERT_TRUE(out.failures.empty());
  ASSERT_EQ(out.orders.size(), 3u);
  EXPECT_EQ(out.orders[1].order, (std::vector<std::size_t>{1, 0, 2, 3}));
  EXPECT_EQ(out.orders[2].order, (std::vector<std::size_t>{3, 1, 0, 2}));
}

TEST(SearchPriorities, ACycleOfBlockersEndsTheSearchWithItsFailure) {
  // 0 fails after 1 and 1 after 0: after 1 goes before 0, 0 may not go before 1 again.
  const Scenario s = fleet_of(2);
  Script script;
  script.count = 2;
  script.blockers[0] = {1};
  script.blockers[1] = {0};
  SearchParams sp;
  sp.max_order_attempts = 10;
  const FleetOutcome out = search::plan_in_priority(s, sp, identity(2), 10, script.fn(s));
  ASSERT_EQ(out.failures.size(), 1u);
  EXPECT_EQ(out.failures[0].vehicle, 0u);
  EXPECT_EQ(out.orders.size(), 2u);
  for (const auto& p : out.planned) EXPECT_FALSE(p.has_value());
}

TEST(SearchPriorities, TheTotalBudgetBoundsEveryOrderTogether) {
  const Scenario s = fleet_of(3);
  Script script;
  script.count = 3;
  script.cost = 100;
  script.blockers[2] = {0, 1};
  script.blockers[0] = {2};
  SearchParams sp;
  sp.max_expansions = 150;
  sp.max_total_expansions = 420;
  const FleetOutcome out = search::plan_in_priority(s, sp, identity(3), 10, script.fn(s));
  EXPECT_TRUE(out.total_exhausted);
  ASSERT_EQ(out.failures.size(), 1u);
  EXPECT_EQ(out.failures[0].vehicle, 2u);
  EXPECT_EQ(out.expansions, sp.max_total_expansions);
  // 0, 1 (100 each), 2 fails (its 150): 350; then 2 first gets the 70 left, too few.
  EXPECT_EQ(script.searched, (std::vector<std::size_t>{0, 1, 2, 2}));
  EXPECT_EQ(script.budgets, (std::vector<int>{150, 150, 150, 70}));
}

TEST(SearchPriorities, AVehicleNoOrderCanHelpSearchesOnceMoreWithTheBoostedBudget) {
  const Scenario s = fleet_of(3);
  Script script;
  script.count = 3;
  script.needs[2] = 5000;  // nobody blocks it; it needs a larger budget
  SearchParams sp;
  sp.max_expansions = 1000;
  sp.boost_expansions = 6000;
  const FleetOutcome out = search::plan_in_priority(s, sp, identity(3), 10, script.fn(s));
  ASSERT_TRUE(out.failures.empty());
  ASSERT_EQ(out.orders.size(), 2u);
  EXPECT_EQ(out.orders[1].order, identity(3));
  EXPECT_EQ(out.orders[1].reused, 2u);
  EXPECT_EQ(script.budgets.back(), 6000);
  // Without the boost the vehicle fails, and no second order is tried.
  sp.boost_expansions = 0;
  Script plain = script;
  plain.searched.clear();
  plain.budgets.clear();
  const FleetOutcome without = search::plan_in_priority(s, sp, identity(3), 10, plain.fn(s));
  ASSERT_EQ(without.failures.size(), 1u);
  EXPECT_EQ(without.orders.size(), 1u);
}

// A wall across a yard with one corridor 1.6 m wide (one agv with its clearances, not two):
// "parker" is planned first (the longer trip) and parks inside the corridor, which "passer"
// must drive through. Planned in that fixed order, passer fails; planned before parker,
// both arrive.
Scenario corridor_parking() {
  Scenario s;
  s.world.bounds = Bounds{{0, 0}, {30, 10}};
  s.world.obstacles.push_back(Obstacle::box({15, 2.1}, {4, 4.2}, 0.0));
  s.world.obstacles.push_back(Obstacle::box({15, 7.9}, {4, 4.2}, 0.0));
  s.vehicles = {test::agv("parker", {29, 1, kPi / 2}, {15, 5, kPi}),
                test::agv("passer", {8, 5, 0}, {22, 8.5, kPi / 2})};
  // Slower, so that it is still in the corridor when parker arrives there.
  s.vehicles[1].model.max_speed = 0.7;
  return s;
}

TEST(SearchPriorities, AVehicleParkedInACorridorAnotherMustPassIsPlannedAfterIt) {
  const Scenario s = corridor_parking();
  SearchParams fixed;
  fixed.max_order_attempts = 1;
  const PlanResult once = plan_search(s, fixed);
  EXPECT_EQ(once.status, PlannerStatus::failed);
  EXPECT_NE(once.message.find("passer ("), std::string::npos) << once.message;

  FleetOutcome trace;
  const PlanResult plan = search::plan_search_traced(s, SearchParams{}, &trace);
  ASSERT_EQ(plan.status, PlannerStatus::converged) << plan.message;
  ASSERT_GE(trace.orders.size(), 2u);
  EXPECT_EQ(trace.orders[0].order, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(trace.orders[0].failures.at(0).vehicle, 1u);
  EXPECT_GT(trace.orders[0].parked[0], 0);  // parker, at its goal, stood in the way
  EXPECT_EQ(trace.orders.back().order, (std::vector<std::size_t>{1, 0}));
  EXPECT_TRUE(check_plan(s, plan.trajectories).valid());
}

TEST(SearchPriorities, TheSameInputGivesTheSamePlanBits) {
  const Scenario s = corridor_parking();
  const PlanResult one = plan_search(s), two = plan_search(s);
  ASSERT_EQ(one.status, PlannerStatus::converged) << one.message;
  EXPECT_EQ(one.iterations, two.iterations);
  ASSERT_EQ(one.trajectories.size(), two.trajectories.size());
  for (std::size_t i = 0; i < one.trajectories.size(); ++i) {
    EXPECT_EQ(one.trajectories[i].points, two.trajectories[i].points);  // bit for bit
    EXPECT_EQ(one.trajectories[i].gears, two.trajectories[i].gears);
  }
}

TEST(SearchPriorities, TheTotalBudgetEndsAHopelessSearchWithAClearMessage) {
  // Parker's goal lies in a pen: no order and no budget reaches it.
  Scenario s = corridor_parking();
  s.vehicles[0].goal = {3, 8, 0};
  for (const auto& [centre, size] : std::vector<std::pair<Vec2, Vec2>>{{{3, 9.8}, {4, 0.2}},
                                                                       {{3, 6.2}, {4, 0.2}},
                                                                       {{1.1, 8}, {0.2, 3.4}},
                                                                       {{4.9, 8}, {0.2, 3.4}}})
    s.world.obstacles.push_back(Obstacle::box(centre, size, 0.0));
  SearchParams sp;
  sp.max_total_expansions = 3000;
  const PlanResult plan = plan_search(s, sp);
  EXPECT_EQ(plan.status, PlannerStatus::failed);
  EXPECT_NE(plan.message.find("within max_total_expansions (3000)"), std::string::npos)
      << plan.message;
  EXPECT_NE(plan.message.find("parker ("), std::string::npos) << plan.message;
  EXPECT_LE(plan.iterations, sp.max_total_expansions);
  sp.max_total_expansions = 0;
  EXPECT_EQ(plan_search(s, sp).status, PlannerStatus::invalid_input);
}

// A car whose start lies `gap` m beside a wall, closer than obstacle_clearance (0.1 m).
Scenario beside_a_wall(double gap) {
  Scenario s;
  s.world.bounds = Bounds{{-10, -10}, {20, 10}};
  const VehicleSpec car = test::agv("tight", {0, 0, 0}, {8, 0, 0});
  // The car's left side is at y = width / 2; the wall's face `gap` above it.
  const double face = 0.5 * car.model.width + gap;
  s.world.obstacles.push_back(Obstacle::box({0, face + 0.5}, {1, 1}, 0.0));  // a post
  s.vehicles = {car};
  return s;
}

// Box2D counts a car and a box touching within 2 cm (two polygon skins): at 6 cm and at 3 cm
// from the post the car gets a plan that the checker accepts, at 1 cm none can exist.
TEST(SearchPriorities, AStartCloserToAWallThanTheClearanceStillGetsACheckedPlan) {
  for (const double gap : {0.06, 0.03}) {
    const Scenario s = beside_a_wall(gap);
    const PlanResult plan = plan_search(s);
    ASSERT_EQ(plan.status, PlannerStatus::converged) << gap << ": " << plan.message;
    EXPECT_TRUE(check_plan(s, plan.trajectories).valid()) << gap;
  }
  const PlanResult touching = plan_search(beside_a_wall(0.01));
  EXPECT_EQ(touching.status, PlannerStatus::failed);
  EXPECT_NE(touching.message.find("tight (its start touches"), std::string::npos)
      << touching.message;
}

}  // namespace
}  // namespace fleetbed
