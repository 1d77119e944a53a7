// Behaviour guard for refactors: every shipped scenario and a set of generated ones give the
// same plan.csv, trace.csv, convergence.csv and report.json (wall times removed) as the
// recorded hashes in tests/data/golden_outputs.txt. The hashes are a record, not a
// specification: a commit that changes behaviour on purpose regenerates them with
//   FLEETBED_UPDATE_GOLDEN=1 ctest --test-dir build -R GoldenOutputs
// and says so in its message; a commit that only moves code must leave them as they are.
#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kSource = FLEETBED_SOURCE_DIR;
const fs::path kGoldenFile = fs::path(kSource) / "tests/data/golden_outputs.txt";

struct GoldenCase {
  std::string name;
  std::string generate;  // arguments of `fleetbed generate`, empty for a shipped file
  std::string verb;      // run or plan
  std::string options;   // after the scenario file, e.g. "--planner straight"
  std::string scenario;  // a shipped file below scenarios/, when `generate` is empty
};

const std::vector<GoldenCase> kCases = {
    {"port-terminal", "", "run", "", "port-terminal.yaml"},
    {"port-terminal-straight", "", "run", "--planner straight", "port-terminal.yaml"},
    {"port-terminal-search-chomp", "", "run", "--planner search-chomp", "port-terminal.yaml"},
    {"port-terminal-chomp", "", "run", "--planner chomp", "port-terminal.yaml"},
    {"thesis-1", "", "plan", "", "thesis-case-1.yaml"},
    {"thesis-2", "", "plan", "", "thesis-case-2.yaml"},
    {"thesis-3", "", "plan", "", "thesis-case-3.yaml"},
    {"thesis-4", "", "plan", "", "thesis-case-4.yaml"},
    {"thesis-5", "", "plan", "", "thesis-case-5.yaml"},
    {"thesis-6", "", "plan", "", "thesis-case-6.yaml"},
    {"thesis-4-unit", "", "plan", "--interference unit", "thesis-case-4.yaml"},
    {"thesis-1-agv", "", "run", "--vehicle-model agv", "thesis-case-1.yaml"},
    {"thesis-2-agv", "", "run", "--vehicle-model agv", "thesis-case-2.yaml"},
    {"thesis-3-agv", "", "run", "--vehicle-model agv", "thesis-case-3.yaml"},
    {"thesis-4-agv", "", "run", "--vehicle-model agv", "thesis-case-4.yaml"},
    {"thesis-5-agv", "", "run", "--vehicle-model agv", "thesis-case-5.yaml"},
    {"thesis-6-agv", "", "run", "--vehicle-model agv", "thesis-case-6.yaml"},
    {"antipodal-1", "antipodal --seed 1", "run", "", ""},
    {"antipodal-12-3", "antipodal --seed 3 --vehicles 12", "run", "", ""},
    {"intersection-1", "intersection --seed 1", "run", "", ""},
    {"random-1", "random --seed 1", "run", "", ""},
    {"random-1-chomp", "random --seed 1", "run", "--planner chomp", ""},
    {"random-2", "random --seed 2", "run", "", ""},
    {"random-8-4", "random --seed 4 --vehicles 8", "run", "", ""},
    {"terminal-1", "terminal --seed 1", "run", "", ""},
    {"terminal-1-chomp", "terminal --seed 1", "run", "--planner chomp", ""},
    {"terminal-2", "terminal --seed 2", "run", "", ""},
};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// 64-bit FNV-1a: a short, dependency-free fingerprint of a file's bytes.
std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/// report.json without the fields that measure wall-clock time.
std::string report_without_times(const std::string& text) {
  nlohmann::json report = nlohmann::json::parse(text);
  report.erase("timing");
  if (report.contains("planner")) report["planner"].erase("wall_time_s");
  return report.dump(1);
}

/// Runs one case into `dir` and returns file name -> fingerprint of every file it wrote.
std::map<std::string, std::string> fingerprints(const GoldenCase& c, const fs::path& dir) {
  std::string scenario = kSource + "/scenarios/" + c.scenario;
  if (!c.generate.empty()) {
    scenario = (dir.parent_path() / (c.name + ".yaml")).string();
    EXPECT_EQ(fleetbed::test::run_fleetbed("generate " + c.generate + " -o " + scenario), 0)
        << c.name;
  }
  EXPECT_EQ(fleetbed::test::run_fleetbed(c.verb + " " + scenario + " --out " + dir.string() + " " +
                                         c.options),
            0)
      << c.name;
  std::map<std::string, std::string> out;
  for (const char* f :
       {"plan.csv", "trace.csv", "convergence.csv", "report.json", "scenario.yaml"}) {
    if (!fs::exists(dir / f)) continue;
    std::string bytes = read_file(dir / f);
    if (std::string(f) == "report.json") bytes = report_without_times(bytes);
    out[f] = fnv1a(bytes);
  }
  return out;
}

TEST(GoldenOutputs, EveryCaseGivesTheRecordedFiles) {
  const fs::path root =
      fs::temp_directory_path() / ("fleetbed_golden_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  std::ostringstream now;
  for (const GoldenCase& c : kCases)
    for (const auto& [file, hash] : fingerprints(c, root / c.name))
      now << c.name << ' ' << file << ' ' << hash << '\n';
  fs::remove_all(root);

  if (std::getenv("FLEETBED_UPDATE_GOLDEN")) {
    std::ofstream(kGoldenFile) << now.str();
    GTEST_SKIP() << "wrote " << kGoldenFile;
  }
  ASSERT_TRUE(fs::exists(kGoldenFile)) << kGoldenFile;
  const std::string recorded = read_file(kGoldenFile);
  // Line by line, so that a failure names the case and the file.
  std::istringstream want(recorded), got(now.str());
  std::string w, g;
  while (std::getline(want, w)) {
    ASSERT_TRUE(std::getline(got, g)) << "missing: " << w;
    EXPECT_EQ(g, w);
  }
  EXPECT_FALSE(std::getline(got, g)) << "extra: " << g;
}

}  // namespace
