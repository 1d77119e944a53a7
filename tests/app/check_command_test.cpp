// `fleetbed check SCENARIO --plan FILE`: exit 0 for a valid plan, 4 for an invalid one (with
// --json, every violation), 2 for bad input.
#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string* out = nullptr) {
  return fleetbed::test::run_fleetbed(args, out);
}

// Two AGVs 12 m apart drive head-on along one line at 1.5 m/s.
constexpr const char* kScenario = R"(name: head-on
vehicles:
  - {name: a, start: [-6, 0, 0], goal: [6, 0, 0], model: agv}
  - {name: b, start: [6, 0, 180], goal: [-6, 0, 180], model: agv}
)";

/// Both drive their straight line at once: they meet in the middle.
std::string head_on_plan_csv() {
  std::ostringstream s;
  s << "vehicle,k,t,x,y,heading,curvature\n";
  for (int k = 0; k <= 8; ++k) s << "a," << k << ',' << k << ',' << -6 + 1.5 * k << ",0,0,0\n";
  for (int k = 0; k <= 8; ++k) s << "b," << k << ',' << k << ',' << 6 - 1.5 * k << ",0,3.14159,0\n";
  return s.str();
}

TEST(CheckCommand, ValidInvalidAndBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("fleetbed_check_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << kScenario;
  std::ofstream(dir / "a_only.csv") << "vehicle,k,t,x,y,heading,curvature\n"
                                       "a,0,0,-6,0,0,0\na,1,8,6,0,0,0\n";
  std::ofstream(dir / "head_on.csv") << head_on_plan_csv();
  std::ofstream(dir / "unknown.csv") << "vehicle,k,t,x,y,heading,curvature\nz,0,0,0,0,0,0\n";
  std::string out;
  // A plan of a alone: b's missing plan is a violation, a's own plan is fine.
  EXPECT_EQ(run("check " + (dir / "s.yaml").string() + " --plan " + (dir / "a_only.csv").string() +
                    " --json",
                &out),
            4)
      << out;
  nlohmann::json verdict = nlohmann::json::parse(out);
  EXPECT_EQ(verdict["violation_counts"]["start_pose"], 1);
  for (const auto& v : verdict["violations"]) {
    if (v["kind"] == "start_pose") {
      EXPECT_EQ(v["vehicles"][0], "b");
    }
  }
  // a drives its 12 m at 1.5 m/s from rest in one 8 s segment: 0.19 m/s^2 at both ends.
  EXPECT_EQ(verdict["violation_counts"]["acceleration"], 0);

  EXPECT_EQ(run("check " + (dir / "s.yaml").string() + " --plan " + (dir / "head_on.csv").string() +
                    " --json",
                &out),
            4);
  verdict = nlohmann::json::parse(out);
  EXPECT_FALSE(verdict["valid"].get<bool>());
  EXPECT_EQ(verdict["violation_counts"]["vehicle_overlap"], 1);

  EXPECT_EQ(
      run("check " + (dir / "s.yaml").string() + " --plan " + (dir / "unknown.csv").string(), &out),
      2);
  EXPECT_NE(out.find("'z' is not in the scenario"), std::string::npos) << out;
  EXPECT_EQ(run("check " + (dir / "s.yaml").string() + " --plan " + (dir / "none.csv").string()),
            2);
  fs::remove_all(dir);
}

// The port terminal's plan is valid (its cars start and stop within max_accel); the
// check: keys apply on the command line as in the file.
TEST(CheckCommand, AFleetbedPlanOfTheDefaultScenarioIsValid) {
  const fs::path dir =
      fs::temp_directory_path() / ("fleetbed_check_pt_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(run("plan " + std::string(FLEETBED_SOURCE_DIR) +
                "/scenarios/port-terminal.yaml --out " + dir.string()),
            0);
  const std::string check =
      "check " + (dir / "scenario.yaml").string() + " --plan " + (dir / "plan.csv").string();
  std::string out;
  EXPECT_EQ(run(check, &out), 0) << out;
  EXPECT_NE(out.find("plan check: valid (4 vehicles)"), std::string::npos) << out;
  EXPECT_EQ(run(check + " --set check.sample_spacing=0", &out), 2) << out;
  EXPECT_NE(out.find("check.sample_spacing"), std::string::npos) << out;
  fs::remove_all(dir);
}

}  // namespace
