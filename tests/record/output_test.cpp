// Readers of a finished run's files (engine/src/record/run_files.cpp): round trips with the
// writers and the errors on malformed input.
#include "fleetbed/record/output.h"
#include "fleetbed/record/run_files.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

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
  EXPECT_NE(parse_plan_csv("vehicle,k,t\n", "p.csv").error.find("p.csv:1: expected header"), std::string::npos);
  EXPECT_NE(parse_plan_csv("vehicle,k,t,x,y,heading,curvature\na,0,0,1,2,0,0\na,2,1,1,2,0,0\n").error.find(
                "plan.csv:3: waypoint 2 of a out of order"),
            std::string::npos);
  EXPECT_NE(parse_plan_csv("vehicle,k,t,x,y,heading,curvature\na,0,0,1,nope,0,0\n").error.find("bad number 'nope'"),
            std::string::npos);
  EXPECT_NE(parse_trace_csv("t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n0,zed,0,0,0,0,0,0,0\n", {"a"})
                .error.find("unknown vehicle 'zed'"),
            std::string::npos);
  EXPECT_NE(parse_trace_csv("t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n0,a,0,0\n", {"a"})
                .error.find("trace.csv:2: expected 9 columns, got 4"),
            std::string::npos);
  EXPECT_FALSE(parse_report_collisions("not json").ok());
}

// Which plans had their end headings planned, from report.json's vehicles.
TEST(RunFiles, ReportEndHeadingsNameThePlansThatHadThem) {
  const auto read = parse_report_end_headings(
      R"({"vehicles": [{"name": "a", "plan_end_headings": true}, {"name": "b", "plan_end_headings": false},
                       {"name": "c"}, {"name": "d", "plan_end_headings": true}]})");
  ASSERT_TRUE(read.ok()) << read.error;
  EXPECT_EQ(read.value, (std::vector<std::string>{"a", "d"}));
  EXPECT_TRUE(parse_report_end_headings(R"({"planner": {}})").value.empty());  // an old report
  EXPECT_FALSE(parse_report_end_headings("[1, 2]").ok());
  EXPECT_NE(parse_report_end_headings(R"({"vehicles": {}})").error.find("vehicles is not an array"), std::string::npos);
  EXPECT_NE(parse_report_end_headings(R"({"vehicles": [{"plan_end_headings": true}]})").error.find("vehicles[0] has no name"),
            std::string::npos);
  EXPECT_NE(parse_report_end_headings(R"({"vehicles": [{"name": "a", "plan_end_headings": 1}]})")
                .error.find("vehicles[0].plan_end_headings is not true or false"),
            std::string::npos);
}

TEST(RunFiles, ReportCollisionsTopLevelOrInASection) {
  const std::string event =
      R"({"t": 1.5, "a": "agv1", "b": "wall", "kind": "vehicle-wall", "x": 2, "y": -3, "relative_speed": 0.5})";
  for (const std::string& text : {"{\"collisions\": [" + event + "]}", "{\"execution\": {\"collisions\": [" + event + "]}}"}) {
    const auto read = parse_report_collisions(text);
    ASSERT_TRUE(read.ok()) << read.error;
    ASSERT_EQ(read.value.size(), 1u);
    EXPECT_EQ(read.value[0].kind, CollisionKind::vehicle_wall);
    EXPECT_EQ(read.value[0].t, 1.5);
    EXPECT_EQ(read.value[0].b, "wall");
    EXPECT_EQ(read.value[0].y, -3.0);
  }
  EXPECT_TRUE(parse_report_collisions("{\"planner\": {}}").value.empty());
  EXPECT_NE(parse_report_collisions(R"({"collisions": [{"t": 1, "kind": "bump"}]})").error.find("unknown kind 'bump'"),
            std::string::npos);
}

}  // namespace
}  // namespace fleetbed
