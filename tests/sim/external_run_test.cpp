// Running external plans (sim/runner.h: run_plan_file, run_external_plan): a plan read from a
// file is executed and measured exactly as the same trajectories handed to execute_plan(),
// and a file that cannot be read is a status, not an execution.
#include "sim_test_support.h"

#include "fleetbed/record/output.h"
#include "fleetbed/sim/runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fleetbed {
namespace {

namespace fs = std::filesystem;

/// One agv drives 6 m along +x at 1 m/s (the agv's max_speed is 1.5 m/s).
Scenario straight_drive() {
  Scenario s;
  s.name = "straight";
  s.vehicles.push_back(test::agv("a", {0, 0, 0}, {6, 0, 0}));
  s.sim.duration = 20.0;
  return s;
}

TEST(ExternalRun, MeasuredExactlyAsTheSamePlanGivenDirectly) {
  const Scenario scenario = straight_drive();
  const fs::path file =
      fs::temp_directory_path() / ("fleetbed_external_run_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(file);
    out << "vehicle,k,t,x,y,heading,curvature\n";
    for (int k = 0; k <= 6; ++k) out << "a," << k << ',' << k << ',' << k << ",0,0,0\n";
  }
  const sim::RunResult external = sim::run_plan_file(scenario, file.string());
  fs::remove(file);
  ASSERT_EQ(external.status, sim::RunStatus::completed) << external.message;
  EXPECT_EQ(external.planner, sim::PlannerChoice::external);
  EXPECT_EQ(external.plan.status, PlannerStatus::external);
  EXPECT_EQ(external.plan.source, file.string());
  EXPECT_TRUE(external.success);

  Trajectory tr;
  tr.vehicle = "a";
  tr.dt = 1.0;
  for (int k = 0; k <= 6; ++k) tr.points.emplace_back(k, 0.0);
  const sim::RunResult direct = sim::execute_plan(scenario, test::plan_of({tr}));
  ASSERT_EQ(direct.trace.size(), external.trace.size());
  for (std::size_t i = 0; i < direct.trace.size(); ++i) {
    EXPECT_EQ(direct.trace[i].x, external.trace[i].x);
    EXPECT_EQ(direct.trace[i].y, external.trace[i].y);
  }
  EXPECT_EQ(direct.vehicles[0].time_to_goal, external.vehicles[0].time_to_goal);
  EXPECT_EQ(direct.vehicles[0].cross_track_max, external.vehicles[0].cross_track_max);
}

TEST(ExternalRun, UnreadablePlanIsAPlanFailureAndRunScenarioHasNoExternalPlanner) {
  const Scenario scenario = straight_drive();
  const sim::RunResult missing = sim::run_plan_file(scenario, "/nonexistent/plan.csv");
  EXPECT_EQ(missing.status, sim::RunStatus::plan_failed);
  EXPECT_EQ(missing.message, "/nonexistent/plan.csv: no such plan file");
  EXPECT_EQ(missing.plan.status, PlannerStatus::invalid_input);
  EXPECT_EQ(missing.planner, sim::PlannerChoice::external);
  EXPECT_TRUE(missing.trace.empty());

  const sim::RunResult none = sim::run_scenario(scenario, sim::PlannerChoice::external);
  EXPECT_EQ(none.status, sim::RunStatus::invalid_input);
  EXPECT_NE(none.message.find("run_plan_file"), std::string::npos);
}

}  // namespace
}  // namespace fleetbed
