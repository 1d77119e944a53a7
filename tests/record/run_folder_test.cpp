// A run folder (engine/src/record/run_folder.cpp, report_json.cpp): write_run_folder() then
// read_run_folder() gives the record back; report.json's reader and its errors; a folder
// whose writing failed stays marked incomplete; stale temporaries of a killed run go.
#include "fleetbed/record/run_folder.h"
#include "fleetbed/record/files.h"
#include "fleetbed/record/output.h"
#include "fleetbed/scenario/scenario_loader.h"
#include "record/test_scene.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>

namespace fleetbed {
namespace {

namespace fs = std::filesystem;

// Every value of two records, compared field by field where the types have no ==.
void expect_same_record(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(scenario_to_yaml(a.scenario), scenario_to_yaml(b.scenario));
  EXPECT_EQ(a.plan.status, b.plan.status);
  EXPECT_EQ(a.plan.message, b.plan.message);
  EXPECT_EQ(a.plan.iterations, b.plan.iterations);
  EXPECT_EQ(a.plan.final_grad_norm, b.plan.final_grad_norm);
  EXPECT_EQ(a.plan.wall_time_s, b.plan.wall_time_s);
  ASSERT_EQ(a.plan.trajectories.size(), b.plan.trajectories.size());
  for (size_t r = 0; r < a.plan.trajectories.size(); ++r) {
    const Trajectory &ta = a.plan.trajectories[r], &tb = b.plan.trajectories[r];
    EXPECT_EQ(ta.vehicle, tb.vehicle);
    EXPECT_EQ(ta.dt, tb.dt);
    EXPECT_EQ(ta.points, tb.points);
    ASSERT_EQ(ta.end_headings.has_value(), tb.end_headings.has_value()) << ta.vehicle;
    if (ta.end_headings) {
      EXPECT_EQ(ta.end_headings->start, tb.end_headings->start);
      EXPECT_EQ(ta.end_headings->goal, tb.end_headings->goal);
    }
  }
  EXPECT_EQ(convergence_csv(a.plan), convergence_csv(b.plan));  // every column, bit for bit
  std::vector<std::string> names;
  for (const VehicleSpec& v : a.scenario.vehicles) names.push_back(v.name);
  EXPECT_EQ(trace_csv(a.trace, names), trace_csv(b.trace, names));
  ASSERT_EQ(a.execution.has_value(), b.execution.has_value());
  if (!a.execution) return;
  // report.json holds the whole execution report: equal texts are equal values.
  EXPECT_EQ(report_json(a), report_json(b));
  const ExecutionReport &ea = *a.execution, &eb = *b.execution;
  EXPECT_EQ(ea.status, eb.status);
  EXPECT_EQ(ea.min_obstacle_clearance, eb.min_obstacle_clearance);
  EXPECT_EQ(ea.timing.steps, eb.timing.steps);
  ASSERT_EQ(ea.collisions.size(), eb.collisions.size());
  ASSERT_EQ(ea.vehicles.size(), eb.vehicles.size());
  for (size_t i = 0; i < ea.vehicles.size(); ++i)
    EXPECT_EQ(ea.vehicles[i].time_to_goal, eb.vehicles[i].time_to_goal);
}

TEST(RunFolder, RunRoundTripsWithEndHeadingsAndExecution) {
  test::TestRun run = test::make_test_run();
  run.scenario.vehicles[0].start.heading = 0.25;
  run.plan[0].end_headings = EndHeadings{0.25, 0.0};  // alpha's plan was made with its headings
  const RunRecord record = test::make_test_record(run);
  test::TempDir dir("run_folder_round_trip");
  write_run_folder(dir.path.string(), record);
  for (const char* f : {"scenario.yaml", "plan.csv", "convergence.csv", "trace.csv", "report.json"})
    EXPECT_TRUE(fs::exists(dir.path / f)) << f;
  EXPECT_FALSE(fs::exists(dir.path / kIncompleteMarker));
  const RunFolderRead back = read_run_folder(dir.path.string());
  ASSERT_TRUE(back.ok()) << back.error;
  ASSERT_TRUE(back.record.plan.trajectories[0].end_headings.has_value());
  EXPECT_FALSE(back.record.plan.trajectories[1].end_headings.has_value());
  EXPECT_EQ(back.record.execution->vehicles[1].time_to_goal, std::nullopt);  // bravo never arrived
  expect_same_record(record, back.record);
  // Written again, the folder holds the same bytes.
  const std::string report = read_text_file(dir.file("report.json"));
  write_run_folder(dir.path.string(), back.record);
  EXPECT_EQ(read_text_file(dir.file("report.json")), report);
}

TEST(RunFolder, PlanAloneHasNoTraceAndRemovesAnOldOne) {
  const test::TestRun run = test::make_test_run();
  RunRecord record = test::make_test_record(run);
  test::TempDir dir("run_folder_plan");
  write_run_folder(dir.path.string(), record);
  ASSERT_TRUE(fs::exists(dir.path / "trace.csv"));
  record.execution.reset();
  record.trace.clear();
  write_run_folder(dir.path.string(), record);  // `fleetbed plan` into the same folder
  EXPECT_FALSE(fs::exists(dir.path / "trace.csv"));
  const RunFolderRead back = read_run_folder(dir.path.string());
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_FALSE(back.record.execution.has_value());
  expect_same_record(record, back.record);
}

TEST(RunFolder, NonFiniteGradientIsNullAndReadsBackAsNaN) {
  RunRecord record = test::make_test_record(test::make_test_run());
  record.plan.status = PlannerStatus::diverged;
  record.plan.final_grad_norm = std::numeric_limits<double>::infinity();
  record.execution->min_vehicle_separation.reset();
  const std::string text = report_json(record);
  EXPECT_NE(text.find("\"final_grad_norm\": null"), std::string::npos);
  EXPECT_NE(text.find("\"min_vehicle_separation\": null"), std::string::npos);
  RunRecord back = record;
  ASSERT_EQ(parse_report_json(text, back), "");
  EXPECT_EQ(back.plan.status, PlannerStatus::diverged);
  EXPECT_TRUE(std::isnan(back.plan.final_grad_norm));
  EXPECT_FALSE(back.execution->min_vehicle_separation.has_value());
}

TEST(RunFolder, ReportErrorsNameTheKey) {
  RunRecord record = test::make_test_record(test::make_test_run());
  EXPECT_NE(parse_report_json("[1, 2]", record).find("report.json: not a JSON object"),
            std::string::npos);
  EXPECT_NE(parse_report_json(R"({"vehicles": {}})", record).find("vehicles is not an array"),
            std::string::npos);
  EXPECT_NE(parse_report_json(R"({"vehicles": [{"plan_end_headings": true}]})", record)
                .find("vehicles[0] has no name"),
            std::string::npos);
  EXPECT_NE(parse_report_json(R"({"vehicles": [{"name": "a", "plan_end_headings": 1}]})", record)
                .find("vehicles[0].plan_end_headings is not true or false"),
            std::string::npos);
  EXPECT_NE(parse_report_json(R"({"planner": {"iterations": "many"}})", record)
                .find("planner.iterations"),
            std::string::npos);
  EXPECT_NE(parse_report_json(
                R"({"status": "completed", "collisions": [{"t": 1, "kind": "bump"}]})", record)
                .find("collisions[0].kind"),
            std::string::npos);
  EXPECT_NE(parse_report_json(R"({"status": "completed", "timing": {"steps": 1.5}})", record)
                .find("timing.steps"),
            std::string::npos);
  // An old report with fewer keys reads; without "status" there is no execution.
  EXPECT_EQ(parse_report_json(R"({"planner": {}})", record), "");
  EXPECT_FALSE(record.execution.has_value());
}

TEST(RunFolder, MissingScenarioOrBadFileIsAnErrorNamingIt) {
  test::TempDir dir("run_folder_bad");
  EXPECT_NE(read_run_folder(dir.path.string()).error.find("scenario.yaml not found"),
            std::string::npos);
  write_run_folder(dir.path.string(), test::make_test_record(test::make_test_run()));
  write_file_atomic(dir.file("plan.csv"), "vehicle,k,t\n");
  EXPECT_NE(read_run_folder(dir.path.string()).error.find("plan.csv:1: expected header"),
            std::string::npos);
}

// A full disk in the middle of a run (here: a file size limit, so that the big trace.csv
// cannot be written): the folder keeps the marker and does not read as a run.
TEST(RunFolder, FailedWriteLeavesTheFolderMarkedIncomplete) {
  const RunRecord record = test::make_test_record(test::make_test_run(2000, 0.01));
  test::TempDir dir("run_folder_full");
  const pid_t child = ::fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
    const rlimit limit{32 * 1024, 32 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_run_folder(dir.path.string(), record);
    } catch (const std::exception&) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  ASSERT_GT(child, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 1) << "the trace should not fit under the limit";
  EXPECT_TRUE(fs::exists(dir.path / "plan.csv"));
  EXPECT_FALSE(fs::exists(dir.path / "trace.csv"));
  EXPECT_TRUE(fs::exists(dir.path / kIncompleteMarker));
  const RunFolderRead back = read_run_folder(dir.path.string());
  EXPECT_NE(back.error.find("incomplete"), std::string::npos) << back.error;
  // A later complete run into the folder makes it whole again.
  write_run_folder(dir.path.string(), record);
  EXPECT_TRUE(read_run_folder(dir.path.string()).ok());
}

// `run --video` killed with SIGKILL leaves video.mp4.tmp.PID.N behind; the next run into the
// folder removes it, and nothing else of the user's.
TEST(RunFolder, NextRunRemovesStaleTemporariesOfItsFilesOnly) {
  test::TempDir dir("run_folder_stale");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const std::string dead = std::to_string(child);
  write_file_atomic(dir.file("video.mp4.tmp." + dead + ".0"), "half a video");
  write_file_atomic(dir.file("report.json.tmp." + dead + ".4"), "{");
  write_file_atomic(dir.file("mine.txt.tmp." + dead + ".0"), "the user's");
  write_run_folder(dir.path.string(), test::make_test_record(test::make_test_run()));
  EXPECT_FALSE(fs::exists(dir.path / ("video.mp4.tmp." + dead + ".0")));
  EXPECT_FALSE(fs::exists(dir.path / ("report.json.tmp." + dead + ".4")));
  EXPECT_TRUE(fs::exists(dir.path / ("mine.txt.tmp." + dead + ".0")));
}

}  // namespace
}  // namespace fleetbed
