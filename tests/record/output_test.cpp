// The CSV files of a run folder (engine/src/record/output.cpp): round trips of each writer
// with its reader and the errors on malformed input (the number formatting is
// tests/core/number_text_test.cpp).
#include "fleetbed/record/output.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

namespace fleetbed {
namespace {

TEST(RunFiles, PlanRoundTripsBitIdentically) {
  const test::TestRun run = test::make_test_run();
  PlanResult plan;
  plan.trajectories = run.plan;
  const auto back = parse_plan_csv(plan_csv(run.scenario, plan));
  ASSERT_TRUE(back.ok()) << back.error;
  ASSERT_EQ(back.value.size(), run.plan.size());
  for (size_t r = 0; r < run.plan.size(); ++r) {
    EXPECT_EQ(back.value[r].vehicle, run.plan[r].vehicle);
    EXPECT_EQ(back.value[r].dt, run.plan[r].dt);
    EXPECT_EQ(back.value[r].points, run.plan[r].points);
  }
}

TEST(RunFiles, PlanGearsRoundTripThroughTheDirectionColumn) {
  test::TestRun run = test::make_test_run();
  ASSERT_GE(run.plan.size(), 1u);
  Trajectory& tr = run.plan[0];
  ASSERT_GE(tr.points.size(), 4u);
  // Forward, then reverse from waypoint 2 on (a cusp at 2).
  tr.gears.assign(tr.points.size() - 1, Gear::forward);
  for (size_t k = 2; k < tr.gears.size(); ++k) tr.gears[k] = Gear::reverse;
  PlanResult plan;
  plan.trajectories = run.plan;
  const std::string text = plan_csv(run.scenario, plan);
  EXPECT_EQ(text.substr(0, text.find('\n')), "vehicle,k,t,x,y,heading,curvature,direction");
  const auto back = parse_plan_csv(text);
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.value[0].gears, tr.gears);
  EXPECT_EQ(back.value[0].points, tr.points);
  // A plan driven forward throughout comes back in the empty form.
  for (size_t r = 1; r < back.value.size(); ++r) EXPECT_TRUE(back.value[r].gears.empty());
  // Row k carries segment k's gear, the last row the last segment's: 1, 1, -1, ..., -1.
  std::vector<std::string> directions;
  size_t at = text.find('\n') + 1;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    const std::string row = text.substr(at, end - at);
    if (row.rfind(tr.vehicle + ",", 0) == 0) directions.push_back(row.substr(row.rfind(',') + 1));
    at = end + 1;
  }
  ASSERT_EQ(directions.size(), tr.points.size());
  for (size_t k = 0; k < directions.size(); ++k)
    EXPECT_EQ(directions[k], k < 2 ? "1" : "-1") << "row " << k;
}

TEST(RunFiles, PlanDirectionIsOptionalAndCheckedOnRead) {
  // Without the column every segment is forward (files of earlier versions, hand-made plans).
  const auto old = parse_plan_csv(
      "vehicle,k,t,x,y,heading,curvature\na,0,0,0,0,0,0\n"
      "a,1,1,1,0,0,0\na,2,2,2,0,0,0\n");
  ASSERT_TRUE(old.ok()) << old.error;
  EXPECT_TRUE(old.value[0].gears.empty());
  const auto reverse = parse_plan_csv(
      "vehicle,k,t,x,y,heading,curvature,direction\n"
      "a,0,0,0,0,0,0,-1\na,1,1,-1,0,0,0,1\na,2,2,0,0,0,0,1\n");
  ASSERT_TRUE(reverse.ok()) << reverse.error;
  EXPECT_EQ(reverse.value[0].gears, (std::vector<Gear>{Gear::reverse, Gear::forward}));
  for (const char* bad : {"0", "2", "forward", "", "-1.0"}) {
    const auto r = parse_plan_csv(std::string("vehicle,k,t,x,y,heading,curvature,direction\n"
                                              "a,0,0,0,0,0,0,1\na,1,1,1,0,0,0,") +
                                      bad + "\n",
                                  "p.csv");
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error.find("p.csv:3: bad direction"), std::string::npos) << r.error;
    EXPECT_TRUE(r.value.empty());
  }
}

TEST(RunFiles, TraceAndConvergenceRoundTrip) {
  const test::TestRun run = test::make_test_run();
  const auto trace = parse_trace_csv(trace_csv(run.trace, {"alpha", "bravo"}), {"alpha", "bravo"});
  ASSERT_TRUE(trace.ok()) << trace.error;
  ASSERT_EQ(trace.value.size(), run.trace.size());
  for (size_t i = 0; i < run.trace.size(); ++i) {
    EXPECT_EQ(trace.value[i].vehicle, run.trace[i].vehicle);
    EXPECT_EQ(trace.value[i].t, run.trace[i].t);
    EXPECT_EQ(trace.value[i].x, run.trace[i].x);
    EXPECT_EQ(trace.value[i].steer, run.trace[i].steer);
  }
  PlanResult plan;
  plan.history = run.history;
  const auto history = parse_convergence_csv(convergence_csv(plan));
  ASSERT_TRUE(history.ok()) << history.error;
  ASSERT_EQ(history.value.size(), run.history.size());
  EXPECT_EQ(history.value[7].grad_norm, run.history[7].grad_norm);
  EXPECT_EQ(history.value[7].iteration, 7);
}

TEST(RunFiles, ErrorsNameFileAndLine) {
  EXPECT_NE(parse_plan_csv("vehicle,k,t\n", "p.csv").error.find("p.csv:1: expected header"),
            std::string::npos);
  EXPECT_NE(parse_plan_csv("vehicle,k,t,x,y,heading,curvature\na,0,0,1,2,0,0\na,2,1,1,2,0,0\n")
                .error.find("plan.csv:3: waypoint 2 of a out of order"),
            std::string::npos);
  EXPECT_NE(parse_plan_csv("vehicle,k,t,x,y,heading,curvature\na,0,0,1,nope,0,0\n")
                .error.find("bad number 'nope'"),
            std::string::npos);
  EXPECT_NE(
      parse_trace_csv(
          "t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n0,zed,0,0,0,0,0,0,0\n", {"a"})
          .error.find("unknown vehicle 'zed'"),
      std::string::npos);
  EXPECT_NE(
      parse_trace_csv("t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n0,a,0,0\n", {"a"})
          .error.find("trace.csv:2: expected 9 columns, got 4"),
      std::string::npos);
}

}  // namespace
}  // namespace fleetbed
