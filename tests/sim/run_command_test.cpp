// `fleetbed run` end to end: the files it writes, determinism of report.json and
// trace.csv, exit statuses for bad input.
#include "commands.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fleetbed::app {
namespace {

namespace fs = std::filesystem;

int run_command(std::vector<std::string> args) {
  CLI::App app;
  CommandFn selected;
  add_run_command(app, selected);
  args.insert(args.begin(), "run");
  std::vector<const char*> argv{"fleetbed"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), const_cast<char**>(argv.data()));
  } catch (const CLI::ParseError&) {
    return kExitBadInput;
  }
  return selected ? selected() : kExitBadInput;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(FLEETBED_BINARY_DIR) / "test-out" / name;
  fs::remove_all(dir);
  return dir;
}

// The report without what a clock measures.
std::string without_wall_times(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("timing");
  if (j.contains("planner")) j["planner"].erase("wall_time_s");
  return j.dump();
}

TEST(RunCommand, WritesEveryFileAndIsDeterministic) {
  const fs::path a = fresh_dir("run-a"), b = fresh_dir("run-b");
  const std::string scenario = std::string(FLEETBED_SOURCE_DIR) + "/scenarios/thesis-case-4.yaml";
  ASSERT_EQ(run_command({scenario, "--vehicle-model", "agv", "--out", a.string()}), kExitOk);
  ASSERT_EQ(run_command({scenario, "--vehicle-model", "agv", "--out", b.string()}), kExitOk);
  for (const char* f : {"scenario.yaml", "plan.csv", "convergence.csv", "trace.csv", "report.json"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
  EXPECT_EQ(read(a / "trace.csv"), read(b / "trace.csv"));
  EXPECT_EQ(without_wall_times(read(a / "report.json")),
            without_wall_times(read(b / "report.json")));

  const nlohmann::json report = nlohmann::json::parse(read(a / "report.json"));
  for (const char* key : {"success", "collision_count", "collisions", "min_vehicle_separation",
                          "min_obstacle_clearance", "planner", "vehicles"})
    EXPECT_TRUE(report.contains(key)) << key;
  for (const auto& v : report["vehicles"])
    for (const char* key : {"reached_goal", "time_to_goal", "path_length", "cross_track_rms",
                            "cross_track_max", "schedule_error_max", "plan_curvature_waypoints",
                            "steer_saturation_s", "demanded_curvature_max"})
      EXPECT_TRUE(v.contains(key)) << key;
  EXPECT_EQ(
      read(a / "trace.csv").rfind("t,vehicle,x,y,heading,speed,steer,steer_cmd,speed_cmd\n", 0),
      0u);
}

TEST(RunCommand, TheResolvedScenarioRepeatsTheRun) {
  const fs::path a = fresh_dir("run-first"), b = fresh_dir("run-again");
  ASSERT_EQ(run_command({"--planner", "straight", "--duration", "15", "--out", a.string()}),
            kExitOk);
  ASSERT_EQ(
      run_command({(a / "scenario.yaml").string(), "--planner", "straight", "--out", b.string()}),
      kExitOk);
  EXPECT_EQ(read(a / "trace.csv"), read(b / "trace.csv"));
  EXPECT_EQ(read(a / "scenario.yaml"), read(b / "scenario.yaml"));
}

TEST(RunCommand, PointModelsAreRefusedWithNothingWritten) {
  const fs::path dir = fresh_dir("run-point");
  const std::string scenario = std::string(FLEETBED_SOURCE_DIR) + "/scenarios/thesis-case-1.yaml";
  EXPECT_EQ(run_command({scenario, "--out", dir.string()}), kExitBadInput);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(RunCommand, BadOptionsAreBadInput) {
  const fs::path dir = fresh_dir("run-bad");
  EXPECT_EQ(run_command({"--planner", "bogus", "--out", dir.string()}), kExitBadInput);
  EXPECT_EQ(run_command({"--vehicle-model", "bogus", "--out", dir.string()}), kExitBadInput);
  EXPECT_EQ(run_command({"--set", "sim.dt=-1", "--out", dir.string()}), kExitBadInput);
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace fleetbed::app
