// External plans end to end (docs/interop.md): `fleetbed run SCENARIO --plan FILE` on a real
// CL-CBS solution (tests/data/clcbs/solutions, made by CL-CBS itself), `--step-time`, the
// errors, `fleetbed check` of the same solution, and `fleetbed batch --plans DIR`.
#include "fleetbed/core/vehicle_model.h"

#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(FLEETBED_SOURCE_DIR) / "tests/data/clcbs";
const std::string kInstance = "map_50by50_obst25_agents5_ex1";
const fs::path kSolution = kData / "solutions" / (kInstance + ".yaml");

int run(const std::string& args, std::string* out = nullptr) {
  return fleetbed::test::run_fleetbed(args, out);
}

std::string slurp(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

/// Rows of a CSV file as maps from column name to cell (no quoted cells in these files).
std::vector<std::map<std::string, std::string>> csv_rows(const fs::path& path) {
  std::istringstream in(slurp(path));
  std::string line;
  std::vector<std::string> names;
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream s(text);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  std::getline(in, line);
  names = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) row[names[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

class ExternalPlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fleetbed_external_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "scenarios");
    // The scenario of the instance the solution solves, named like it (batch --plans).
    scenario_ = dir_ / "scenarios" / (kInstance + ".yaml");
    ASSERT_EQ(run("import clcbs " + (kData / (kInstance + ".yaml")).string() + " -o " +
                  scenario_.string()),
              0);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path scenario_;
};

TEST_F(ExternalPlanCommand, RunsARealClcbsSolutionAndMeasuresItLikeAnyRun) {
  const fs::path out = dir_ / "out";
  std::string log;
  ASSERT_EQ(
      run("run " + scenario_.string() + " --plan " + kSolution.string() + " -o " + out.string(),
          &log),
      0)
      << log;
  EXPECT_NE(log.find("external plan"), std::string::npos) << log;
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["planner_choice"], "external");
  EXPECT_EQ(report["planner"]["name"], "external");
  EXPECT_EQ(report["planner"]["status"], "external");
  EXPECT_EQ(report["planner"]["source"], kSolution.string());
  EXPECT_EQ(report["status"], "completed");
  ASSERT_TRUE(report.contains("plan_check"));
  EXPECT_TRUE(report["plan_check"]["valid"].is_boolean());
  ASSERT_EQ(report["vehicles"].size(), 5u);

  // plan.csv is the executed plan: 5 vehicles, waypoint 0 at each start, the step time the
  // smallest at which no body-centre step is faster than the CL-CBS car's max_speed.
  const auto plan = csv_rows(out / "plan.csv");
  std::map<std::string, std::vector<std::pair<double, double>>> points;
  for (const auto& row : plan)
    points[row.at("vehicle")].emplace_back(std::stod(row.at("x")), std::stod(row.at("y")));
  ASSERT_EQ(points.size(), 5u);
  double longest = 0.0;
  for (const auto& [name, p] : points)
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
      longest =
          std::max(longest, std::hypot(p[k + 1].first - p[k].first, p[k + 1].second - p[k].second));
  const double max_speed = fleetbed::named_vehicle_model("clcbs")->max_speed;
  EXPECT_NEAR(report["planner"]["dt"].get<double>(), longest / max_speed, 1e-12);
  EXPECT_GT(longest, 2.0);  // CL-CBS steps are 2.118 m arcs of its rear axle

  // The trace starts where the plan starts.
  const auto trace = csv_rows(out / "trace.csv");
  int first_samples = 0;
  for (const auto& row : trace) {
    if (std::stod(row.at("t")) != 0.0) continue;
    ++first_samples;
    const auto& start = points.at(row.at("vehicle")).front();
    EXPECT_NEAR(std::stod(row.at("x")), start.first, 1e-4) << row.at("vehicle");
    EXPECT_NEAR(std::stod(row.at("y")), start.second, 1e-4) << row.at("vehicle");
  }
  EXPECT_EQ(first_samples, 5);
}

TEST_F(ExternalPlanCommand, StepTimeOverride) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run("run " + scenario_.string() + " --plan " + kSolution.string() +
                " --step-time 1.5 -o " + out.string()),
            0);
  const nlohmann::json report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report["planner"]["dt"].get<double>(), 1.5);
  EXPECT_EQ(std::stod(csv_rows(out / "plan.csv").at(1).at("t")), 1.5);
}

TEST_F(ExternalPlanCommand, BadPlansExitTwoAndWriteNothing) {
  const fs::path out = dir_ / "out";
  std::ofstream(dir_ / "broken.yaml") << "schedule:\n  agent0: [{x: 1, y: 2, yaw: 0, t: 0}\n";
  std::ofstream(dir_ / "stranger.yaml")
      << "schedule:\n  truck:\n    - {x: 1, y: 2, yaw: 0, t: 0}\n";
  std::ofstream(dir_ / "empty.yaml");
  const std::string base = "run " + scenario_.string() + " -o " + out.string() + " --plan ";
  std::string log;
  EXPECT_EQ(run(base + (dir_ / "broken.yaml").string(), &log), 2);
  EXPECT_NE(log.find("broken.yaml:3:1: (file): end of sequence flow not found"), std::string::npos)
      << log;
  EXPECT_EQ(run(base + (dir_ / "stranger.yaml").string(), &log), 2);
  EXPECT_NE(log.find("stranger.yaml:2:3: schedule.truck: vehicle 'truck' is not in the scenario"),
            std::string::npos)
      << log;
  EXPECT_EQ(run(base + (dir_ / "empty.yaml").string(), &log), 2);
  EXPECT_NE(log.find("CL-CBS writes an empty output file"), std::string::npos) << log;
  EXPECT_EQ(run(base + (dir_ / "none.yaml").string(), &log), 2);
  EXPECT_NE(log.find("none.yaml: no such plan file"), std::string::npos) << log;
  EXPECT_EQ(run(base + kSolution.string() + " --planner straight", &log), 2);
  EXPECT_EQ(run("run " + scenario_.string() + " --step-time 1 -o " + out.string(), &log), 2);
  EXPECT_NE(log.find("--step-time requires --plan"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

// One rule for --step-time in run, check and batch (app/plan_file_flags.h): a number above 0
// up to 3600 s, and only with the plan file or folder it applies to.
TEST_F(ExternalPlanCommand, StepTimeIsCheckedAlikeByRunCheckAndBatch) {
  const fs::path out = dir_ / "out";
  const std::string plan = " --plan " + kSolution.string();
  const std::string plans = " --plans " + (kData / "solutions").string();
  const std::string commands[] = {"run " + scenario_.string() + plan + " -o " + out.string(),
                                  "check " + scenario_.string() + plan,
                                  "batch " + scenario_.string() + plans + " -o " + out.string()};
  for (const std::string& command : commands) {
    for (const std::string value : {"0", "nan", "3600.5", "abc"}) {
      std::string log;
      EXPECT_EQ(run(command + " --step-time " + value, &log), 2) << command;
      EXPECT_EQ(log, "--step-time: must be a number above 0 up to 3600, got '" + value +
                         "'\nRun with --help for more information.\n")
          << command;
    }
  }
  std::string log;
  EXPECT_EQ(run("batch " + scenario_.string() + " --step-time 1 -o " + out.string(), &log), 2);
  EXPECT_EQ(log, "--step-time requires --plans\nRun with --help for more information.\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExternalPlanCommand, CheckReadsTheClcbsSolution) {
  std::string out;
  const int status =
      run("check " + scenario_.string() + " --plan " + kSolution.string() + " --json", &out);
  ASSERT_TRUE(status == 0 || status == 4) << out;
  const nlohmann::json verdict = nlohmann::json::parse(out);
  EXPECT_EQ(verdict["valid"].get<bool>(), status == 0);
  // A vehicle's missing plan is the checker's verdict, not a reading error.
  std::ofstream(dir_ / "one.yaml") << "schedule:\n  agent0:\n    - {x: 4, y: 6, yaw: 0, t: 0}\n";
  EXPECT_EQ(run("check " + scenario_.string() + " --plan " + (dir_ / "one.yaml").string()), 4);
}

TEST_F(ExternalPlanCommand, BatchRunsAFolderOfSolutions) {
  const fs::path plans = dir_ / "plans";
  fs::create_directories(plans);
  fs::copy_file(kSolution, plans / (kInstance + ".yaml"));
  const std::string ten = "map_50by50_obst25_agents10_ex0";  // a second real solution
  fs::copy_file(kData / "solutions" / (ten + ".yaml"), plans / (ten + ".yaml"));
  ASSERT_EQ(run("import clcbs " + (kData / (ten + ".yaml")).string() + " -o " +
                (dir_ / "scenarios" / (ten + ".yaml")).string()),
            0);
  fs::copy_file(scenario_, dir_ / "scenarios" / "lonely.yaml");    // no plan
  fs::copy_file(scenario_, dir_ / "scenarios" / "unsolved.yaml");  // CL-CBS found none
  std::ofstream(plans / "unsolved.yaml");                          // its empty output
  const std::string scenarios = (dir_ / "scenarios").string();
  const std::string files = scenarios + "/" + kInstance + ".yaml " + scenarios + "/lonely.yaml " +
                            scenarios + "/unsolved.yaml " + scenarios + "/" + ten + ".yaml";
  const fs::path out = dir_ / "batch";
  std::string log;
  ASSERT_EQ(
      run("batch " + files + " --plans " + plans.string() + " -q -j 1 -o " + out.string(), &log), 0)
      << log;
  EXPECT_NE(log.find("plans missing:    1"), std::string::npos) << log;
  const auto rows = csv_rows(out / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].at("status"), "completed");
  EXPECT_EQ(rows[0].at("planner_status"), "external");
  EXPECT_EQ(rows[1].at("status"), "plan_missing");
  EXPECT_EQ(rows[1].at("planner_status"), "");
  EXPECT_EQ(rows[2].at("status"), "plan_failed");
  EXPECT_EQ(rows[2].at("planner_status"), "invalid_input");
  EXPECT_EQ(rows[3].at("status"), "completed");
  EXPECT_EQ(rows[3].at("vehicles"), "10");
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["executed_runs"], 2);
  EXPECT_EQ(summary["planner_failures"], 1);  // the empty solution, not the missing one
  EXPECT_EQ(summary["run_status"]["plan_missing"], 1);
  const nlohmann::json manifest = nlohmann::json::parse(slurp(out / "batch.json"));
  EXPECT_EQ(manifest["planner"], "external");
  EXPECT_EQ(manifest["plans"]["folder"], plans.string());

  // Two plans for one scenario, or a malformed one: exit 2 before anything is written.
  const fs::path out2 = dir_ / "batch2";
  std::ofstream(plans / "lonely.yaml") << "schedule: [\n";
  EXPECT_EQ(run("batch " + files + " --plans " + plans.string() + " -q -o " + out2.string(), &log),
            2);
  EXPECT_NE(log.find("lonely.yaml:2:1: (file):"), std::string::npos) << log;
  std::ofstream(plans / (kInstance + ".csv")) << "vehicle,k,t,x,y,heading,curvature\n";
  EXPECT_EQ(run("batch " + files + " --plans " + plans.string() + " -q -o " + out2.string(), &log),
            2);
  EXPECT_NE(log.find("two plans"), std::string::npos) << log;
  EXPECT_EQ(
      run("batch " + files + " --plans " + (dir_ / "nowhere").string() + " -q -o " + out2.string(),
          &log),
      2);
  EXPECT_NE(log.find("no such folder"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out2));
}

}  // namespace
