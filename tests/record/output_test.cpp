// The CSV files of a run folder (engine/src/record/output.cpp): round trips of each writer
// with its reader, the errors on malformed input, and the number formatting.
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

// format_double() is "%.17g" in the C locale (now by std::to_chars, which is specified as
// that printf): the same text as snprintf over random bit patterns of every magnitude, the
// edge values, infinities and NaNs of both signs; append_double() appends the same.
TEST(FormatDouble, IsPrintfsSeventeenSignificantDigits) {
  auto printf17 = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e21,
                                1e-7,
                                123456789012345678.0,
                                5e-324,
                                2.2250738585072014e-308,
                                1.7976931348623157e308,
                                1e16,
                                9007199254740993.0,
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(),
                                -std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(3);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    values.push_back(v);
  }
  std::uniform_real_distribution<double> metres(-500.0, 500.0);
  for (int i = 0; i < 100000; ++i) values.push_back(metres(rng));
  std::string appended, expected;
  for (double v : values) {
    ASSERT_EQ(format_double(v), printf17(v)) << printf17(v);
    append_double(appended, v);
    appended += ';';
    expected += printf17(v) + ';';
  }
  EXPECT_EQ(appended, expected);
}

}  // namespace
}  // namespace fleetbed
