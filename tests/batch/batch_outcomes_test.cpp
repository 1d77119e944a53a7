// The batch's outcome figures (sim/src/batch_summary.cpp, batch_results.cpp, docs/batch.md):
// success, collision and timeout per run and per vehicle, the plan checker's verdict and the
// planned-versus-executed gap, makespan and flowtime over the successful runs, invalid
// instances outside every rate, and the refusal of a results.csv of the older columns.
#include "fleetbed/scenario/import_clcbs.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "fleetbed/sim/batch.h"
#include "fleetbed/sim/runner.h"

#include "batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

namespace fleetbed::sim {
namespace {

namespace fs = std::filesystem;

using test::read_file;

/// A new empty folder.
std::string fresh_dir(const std::string& name) {
  const std::string dir = test::fresh_batch_dir("batch-outcomes", name);
  fs::create_directories(dir);
  return dir;
}

const std::string kClcbsInstance =
    std::string(FLEETBED_SOURCE_DIR) + "/tests/data/clcbs/map_50by50_obst25_agents10_ex0.yaml";

/// An executed row of `vehicles` vehicles.
RunRow executed_row(long index, int vehicles) {
  RunRow r;
  r.index = index;
  r.status = "completed";
  r.vehicles = vehicles;
  r.plan_valid = true;
  return r;
}

/// Checks a proportion of summary.json against count / runs.
void expect_share(const nlohmann::json& p, long count, long runs) {
  EXPECT_EQ(p["count"].get<long>(), count) << p.dump();
  EXPECT_EQ(p["runs"].get<long>(), runs) << p.dump();
}

TEST(BatchOutcomes, SummaryCountsRunsAndVehiclesAndKeepsInvalidInstancesOutOfEveryRate) {
  std::vector<RunRow> rows;
  // 0: a success, 2 vehicles arriving at 10 s and 14 s.
  RunRow a = executed_row(0, 2);
  a.success = true;
  a.goals_reached = a.vehicles_succeeded = 2;
  a.makespan = 14.0;
  a.flowtime = 24.0;
  rows.push_back(a);
  // 1: valid plan, one vehicle-vehicle collision (both vehicles), then both at the goal.
  RunRow b = executed_row(1, 2);
  b.collisions = b.vehicle_vehicle = 1;
  b.vehicles_collided = 2;
  b.goals_reached = 2;
  b.makespan = 30.0;  // every vehicle arrived but the run failed: not in the quantiles
  b.flowtime = 50.0;
  rows.push_back(b);
  // 2: invalid plan, one of 3 vehicles short of its goal, one off its heading.
  RunRow c = executed_row(2, 3);
  c.plan_valid = false;
  c.plan_violations = 2;
  c.plan_curvature_violations = 1;
  c.goals_reached = 2;
  c.vehicles_succeeded = 1;
  c.vehicles_timed_out = 1;
  c.vehicles_heading_off = 1;
  rows.push_back(c);
  // 3: a success of 1 vehicle at 6 s.
  RunRow d = executed_row(3, 1);
  d.success = true;
  d.goals_reached = d.vehicles_succeeded = 1;
  d.makespan = d.flowtime = 6.0;
  rows.push_back(d);
  // 4: an invalid instance of 10 vehicles: in no rate, counted apart.
  rows.push_back(invalid_instance_row(4, "conflict.yaml", std::nullopt, 10));

  const nlohmann::json s = batch_summary(rows, nlohmann::json::object(), 5);
  EXPECT_EQ(s["runs"].get<long>(), 5);
  EXPECT_EQ(s["executed_runs"].get<long>(), 4);
  EXPECT_EQ(s["invalid_instances"].get<long>(), 1);
  expect_share(s["success"], 2, 4);
  expect_share(s["collision"], 1, 4);
  expect_share(s["timeout"], 1, 4);
  expect_share(s["per_vehicle"]["success"], 4, 8);
  expect_share(s["per_vehicle"]["collision"], 2, 8);
  expect_share(s["per_vehicle"]["timeout"], 1, 8);
  expect_share(s["per_vehicle"]["heading_off"], 1, 8);
  expect_share(s["plan_valid"], 3, 4);
  expect_share(s["plan_turning_radius_violation"], 1, 4);
  expect_share(s["plan_valid_collided"], 1, 3);  // the gap: valid plans that still collided
  // Successful runs only: makespans 14 and 6, flowtimes 24 and 6 (type 7: p50 the mean).
  EXPECT_DOUBLE_EQ(s["makespan_s"]["p50"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(s["makespan_s"]["max"].get<double>(), 14.0);
  EXPECT_DOUBLE_EQ(s["flowtime_s"]["p90"].get<double>(), 6.0 + 0.9 * 18.0);
  EXPECT_EQ(s["planner_failures"].get<long>(), 0);
  // Wilson intervals as everywhere: 2 of 4.
  const Proportion two_of_four = wilson_interval(2, 4);
  EXPECT_DOUBLE_EQ(s["success"]["wilson95"][0].get<double>(), two_of_four.lower);
  EXPECT_DOUBLE_EQ(s["success"]["wilson95"][1].get<double>(), two_of_four.upper);
}

TEST(BatchOutcomes, NoSuccessfulRunGivesNullTimes) {
  const nlohmann::json s = batch_summary({executed_row(0, 2)}, nlohmann::json::object(), 1);
  EXPECT_TRUE(s["makespan_s"].is_null());
  EXPECT_TRUE(s["flowtime_s"].is_null());
  expect_share(s["plan_valid_collided"], 0, 1);
}

TEST(BatchOutcomes, AResultsFileOfTheOlderColumnsIsRefusedClearly) {
  const std::string dir = fresh_dir("old-header");
  std::ofstream(dir + "/results.csv", std::ios::binary)
      << "index,scenario,seed,vehicles,success,status,collisions,vehicle_vehicle,"
         "vehicle_obstacle,vehicle_wall,goals_reached,min_vehicle_separation,"
         "min_obstacle_clearance,plan_violations,steer_saturation_s,planner_status,"
         "planner_iterations,plan_wall_s,sim_wall_s,checksum\n";
  try {
    read_results_csv(dir + "/results.csv");
    FAIL() << "an old results.csv was read";
  } catch (const BatchInputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv:1: written by an older fleetbed"),
              std::string::npos)
        << e.what();
  }
  // Resuming into that folder is refused the same way.
  BatchSpec spec;
  spec.count = 1;
  spec.make_run = [](long) { return RunInput{}; };
  BatchOptions options = test::options_for(dir);
  options.resume = true;
  EXPECT_THROW(run_batch(spec, options), BatchInputError);
}

/// Two runs: the CL-CBS instance of tests/data (valid) and the same instance with agent1's
/// goal put on agent0's (a conflict the loader does not check, footprint_conflicts() does).
BatchSpec clcbs_spec() {
  ClcbsImportResult imported = import_clcbs_file(kClcbsInstance);
  EXPECT_TRUE(imported.ok());
  EXPECT_TRUE(imported.import->valid());
  const Scenario valid = imported.import->scenario;
  Scenario conflicting = valid;
  conflicting.vehicles[1].goal = conflicting.vehicles[0].goal;
  EXPECT_FALSE(validate_scenario(conflicting));  // the loader's checks pass it
  EXPECT_FALSE(footprint_conflicts(conflicting).empty());
  BatchSpec spec;
  spec.count = 2;
  spec.planner = PlannerChoice::straight;  // fast: the instance's figures are not the point
  spec.manifest = {{"test", "clcbs-invalid-instance"}};
  spec.make_run = [valid, conflicting](long index) {
    RunInput input;
    input.scenario_id = index == 0 ? "valid" : "conflicting";
    input.scenario = index == 0 ? valid : conflicting;
    return input;
  };
  return spec;
}

TEST(BatchOutcomes, AnInstanceWithConflictingGoalsIsAnInvalidInstanceOutsideTheRates) {
  const BatchOptions options = test::options_for(fresh_dir("clcbs"), 2);
  const BatchOutcome outcome = run_batch(clcbs_spec(), options);
  ASSERT_EQ(outcome.rows.size(), 2u);
  EXPECT_EQ(outcome.rows[0].status, "completed");
  EXPECT_TRUE(outcome.rows[0].plan_valid.has_value());
  EXPECT_EQ(outcome.rows[1].status, "invalid_instance");
  EXPECT_EQ(outcome.rows[1].vehicles, 10);
  EXPECT_FALSE(outcome.rows[1].plan_valid);
  EXPECT_EQ(outcome.rows[1].planner_status, "");
  const nlohmann::json& s = outcome.summary;
  EXPECT_EQ(s["invalid_instances"].get<long>(), 1);
  EXPECT_EQ(s["executed_runs"].get<long>(), 1);
  EXPECT_EQ(s["success"]["runs"].get<long>(), 1);
  EXPECT_EQ(s["collision"]["runs"].get<long>(), 1);
  EXPECT_EQ(s["per_vehicle"]["success"]["runs"].get<long>(), 10);
  // The row reads back from results.csv as written.
  const ResultsFile file = read_results_csv(options.out_dir + "/results.csv");
  ASSERT_EQ(file.rows.size(), 2u);
  EXPECT_EQ(without_wall_times(file.rows[1]), without_wall_times(outcome.rows[1]));
}

TEST(BatchOutcomes, RunScenarioPlansWithTheGivenPlannerOrElseTheScenariosOwn) {
  // BatchSpec::planner goes to run_scenario() as it is: nullopt means planner.algorithm.
  ClcbsImportResult imported = import_clcbs_file(kClcbsInstance);
  ASSERT_TRUE(imported.ok());
  Scenario scenario = imported.import->scenario;
  const std::optional<PlannerChoice> none;
  const std::optional<PlannerChoice> straight = PlannerChoice::straight;
  scenario.planner.algorithm = PlannerChoice::straight;
  const RunResult own = run_scenario(scenario, none);
  EXPECT_EQ(own.planner, PlannerChoice::straight);
  EXPECT_EQ(own.status, RunStatus::completed) << own.message;
  // A scenario whose own choice has no planner to call: refused unless one is given.
  scenario.planner.algorithm = PlannerChoice::external;
  const RunResult refused = run_scenario(scenario, none);
  EXPECT_EQ(refused.planner, PlannerChoice::external);
  EXPECT_EQ(refused.status, RunStatus::invalid_input);
  const RunResult given = run_scenario(scenario, straight);
  EXPECT_EQ(given.planner, PlannerChoice::straight);
  EXPECT_EQ(given.status, RunStatus::completed) << given.message;
  EXPECT_EQ(given.plan.trajectories.size(), scenario.vehicles.size());
}

TEST(BatchOutcomes, TheCommandRunsImportedInstancesWhoseStartsSitOnAnObstacle) {
  // The loader refuses a start on an obstacle; `fleetbed batch` loads scenario files with
  // placement unchecked and reports the instance as invalid instead of refusing the batch.
  const std::string dir = fresh_dir("command");
  std::string instance = read_file(kClcbsInstance);
  const std::string start = "start: [9, 10, 1.57]";
  ASSERT_NE(instance.find(start), std::string::npos);
  instance.replace(instance.find(start), start.size(), "start: [26.9, 10.3, 1.57]");  // obstacle 14
  std::ofstream(dir + "/bad.yaml", std::ios::binary) << instance;
  const std::string fleetbed = test::fleetbed_program();
  const std::string quiet = " >" + dir + "/log.txt 2>&1";
  ASSERT_EQ(std::system((fleetbed + " import clcbs " + dir + "/bad.yaml -o " + dir +
                         "/bad_scenario.yaml" + quiet)
                            .c_str()),
            0);
  EXPECT_TRUE(load_scenario_file(dir + "/bad_scenario.yaml").error);  // the loader says no
  ASSERT_EQ(std::system((fleetbed + " import clcbs " + kClcbsInstance + " -o " + dir +
                         "/good_scenario.yaml" + quiet)
                            .c_str()),
            0);
  const int rc =
      std::system((fleetbed + " batch " + dir + "/good_scenario.yaml " + dir +
                   "/bad_scenario.yaml --planner straight --quiet --out " + dir + "/out" + quiet)
                      .c_str());
  ASSERT_EQ(rc, 0) << read_file(dir + "/log.txt");
  const ResultsFile file = read_results_csv(dir + "/out/results.csv");
  ASSERT_EQ(file.rows.size(), 2u);
  EXPECT_EQ(file.rows[0].status, "completed");
  EXPECT_EQ(file.rows[1].status, "invalid_instance");
  EXPECT_NE(read_file(dir + "/log.txt").find("1 invalid instances outside the rates"),
            std::string::npos);
}

}  // namespace
}  // namespace fleetbed::sim
