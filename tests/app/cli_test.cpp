// End-to-end tests of the `fleetbed` program: exit statuses, files written, and nothing
// written on bad input.
#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kScenarios = std::string(FLEETBED_SOURCE_DIR) + "/scenarios";

/// Runs the program with `args`, capturing stderr into `err`.
int run(const std::string& args, std::string* err = nullptr) {
  return fleetbed::test::run_fleetbed(args, err, fleetbed::test::Printed::stderr_only);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("fleetbed_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Cli, PlanWritesItsFiles) {
  const fs::path out = fresh_dir("plan");
  ASSERT_EQ(run("plan " + kScenarios + "/thesis-case-1.yaml --out " + out.string()), 0);
  for (const char* f : {"plan.csv", "convergence.csv", "report.json", "scenario.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string plan = read(out / "plan.csv");
  EXPECT_EQ(plan.rfind("vehicle,k,t,x,y,heading,curvature,direction\n", 0), 0u);
  // Two vehicles, n = 20 free waypoints plus start and goal each, plus the header.
  EXPECT_EQ(std::count(plan.begin(), plan.end(), '\n'), 1 + 2 * 22);
  const std::string report = read(out / "report.json");
  for (const char* key :
       {"\"preset\": \"thesis2015\"", "\"status\"", "\"iterations\"", "\"final_grad_norm\"",
        "\"wall_time_s\"", "\"min_separation\"", "\"min_obstacle_clearance\"",
        "\"plan_curvature_max\"", "\"plan_curvature_waypoints\"", "\"plan_start_curvature_ratio\"",
        "\"plan_end_headings\": false"})  // thesis2015 fixes positions only
    EXPECT_NE(report.find(key), std::string::npos) << key;
  const std::string conv = read(out / "convergence.csv");
  EXPECT_EQ(
      conv.rfind("iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,cost_interference", 0),
      0u);
  fs::remove_all(out);
}

// The preset chooses the planner (default: search, thesis2015: chomp); --planner
// replaces it, and the resolved scenario.yaml records the one that planned.
TEST(Cli, ThePresetChoosesThePlannerAndPlannerReplacesIt) {
  const fs::path out = fresh_dir("algorithm");
  auto planned_with = [&](const std::string& args) {
    std::string printed;
    EXPECT_EQ(fleetbed::test::run_fleetbed("plan " + args + " --out " + out.string(), &printed), 0)
        << args << printed;
    const std::string yaml = read(out / "scenario.yaml");
    const auto at = yaml.find("algorithm: ");
    return at == std::string::npos ? std::string("?")
                                   : yaml.substr(at + 11, yaml.find('\n', at) - at - 11);
  };
  EXPECT_EQ(planned_with(kScenarios + "/port-terminal.yaml"), "search");
  EXPECT_EQ(planned_with(kScenarios + "/port-terminal.yaml --planner chomp"), "chomp");
  EXPECT_EQ(planned_with(kScenarios + "/thesis-case-1.yaml"), "chomp");
  EXPECT_EQ(planned_with(kScenarios + "/port-terminal.yaml --preset thesis2015"), "chomp");
  EXPECT_EQ(planned_with(kScenarios + "/port-terminal.yaml --planner search-chomp"),
            "search-chomp");
  // The search plans cars only: point robots under the default preset are told which
  // planner plans them.
  std::string err;
  EXPECT_EQ(run("plan " + kScenarios + "/thesis-case-1.yaml --preset default --out " +
                    (out / "point").string(),
                &err),
            2);
  EXPECT_NE(err.find("--planner chomp"), std::string::npos) << err;
  fs::remove_all(out);
}

TEST(Cli, ResolvedScenarioRepeatsThePlan) {
  const fs::path a = fresh_dir("repeat_a");
  const fs::path b = fresh_dir("repeat_b");
  ASSERT_EQ(
      run("plan " + kScenarios + "/thesis-case-2.yaml --set planner.eta=120 --out " + a.string()),
      0);
  ASSERT_EQ(run("plan " + (a / "scenario.yaml").string() + " --out " + b.string()), 0);
  EXPECT_EQ(read(a / "plan.csv"), read(b / "plan.csv"));
  EXPECT_EQ(read(a / "convergence.csv"), read(b / "convergence.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Cli, BadScenarioExitsTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "vehicles:\n  - name: a\n    start: [0, 0, 0]\n    goal: [3, 0]\n";
  const fs::path out = dir / "out";
  std::string err;
  EXPECT_EQ(run("plan " + bad.string() + " --out " + out.string(), &err), 2);
  EXPECT_NE(err.find("bad.yaml:4:"), std::string::npos) << err;
  EXPECT_NE(err.find("vehicles[0].goal"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST(Cli, BadOverrideExitsTwoAndWritesNothing) {
  const fs::path out = fresh_dir("badset");
  std::string err;
  EXPECT_EQ(
      run("plan " + kScenarios + "/thesis-case-1.yaml --set planner.eta=-3 --out " + out.string(),
          &err),
      2);
  EXPECT_NE(err.find("planner.eta"), std::string::npos) << err;
  EXPECT_EQ(
      run("plan " + kScenarios + "/thesis-case-1.yaml --preset nonsense --out " + out.string(),
          &err),
      2);
  EXPECT_NE(err.find("--preset"), std::string::npos) << err;
  EXPECT_EQ(run("plan " + kScenarios + "/thesis-case-1.yaml --bogus-flag", &err), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, MissingScenarioFileExitsTwo) {
  std::string err;
  EXPECT_EQ(run("plan /nonexistent/scenario.yaml", &err), 2);
  EXPECT_NE(err.find("/nonexistent/scenario.yaml"), std::string::npos) << err;
}

}  // namespace

namespace {

TEST(Cli, RunWithABadFrameSizeExitsTwoAndWritesNothing) {
  const fs::path out = fresh_dir("badsize");
  std::string err;
  EXPECT_EQ(run("run " + kScenarios + "/thesis-case-1.yaml --vehicle-model agv --size 13x7 --out " +
                    out.string(),
                &err),
            2);
  EXPECT_NE(err.find("--size"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, RunWithFiguresWritesThem) {
  const fs::path out = fresh_dir("figures");
  ASSERT_EQ(
      run("run " + kScenarios +
          "/thesis-case-1.yaml --vehicle-model agv --figures --size 320x240 --out " + out.string()),
      0);
  for (const char* f : {"report.json", "trace.csv", "plan.png", "convergence.png", "curvature.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
}

}  // namespace

namespace {

// --render-failures K: the first K failed runs of a batch are run again and rendered.
TEST(Cli, BatchRendersItsFirstFailedRuns) {
  const fs::path out = fresh_dir("render_failures");
  // Straight lines on an antipodal swap collide in every run, so both runs fail.
  ASSERT_EQ(run("batch --generator antipodal:vehicles=2 --count 2 --seed 7 --jobs 1 --planner "
                "straight --quiet "
                "--render-failures 1 --set render.width=160 --set render.height=120 --set "
                "render.fps=4 --out " +
                out.string()),
            0);
  const fs::path first = out / "failures" / "run-00000";
  for (const char* f : {"scenario.yaml", "plan.csv", "trace.csv", "report.json"})
    EXPECT_TRUE(fs::exists(first / f)) << f;
  // A video, or its PNG frames where ffmpeg is missing.
  EXPECT_TRUE(fs::exists(first / "video.mp4") || fs::exists(first / "frames" / "frame_00000.png"));
  EXPECT_FALSE(fs::exists(out / "failures" / "run-00001"));  // only the first K = 1
  fs::remove_all(out);
}

}  // namespace
