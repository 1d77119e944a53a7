// `fleetbed import clcbs`: one instance to a file, a folder to a folder with index.csv, the
// invalid instances named, bad input refused with nothing written.
#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const fs::path kInstance =
    fs::path(FLEETBED_SOURCE_DIR) / "tests/data/clcbs/map_50by50_obst25_agents10_ex0.yaml";

/// Runs the program with `args`, capturing stderr into `err`.
int run(const std::string& args, std::string* err = nullptr) {
  return fleetbed::test::run_fleetbed(args, err, fleetbed::test::Printed::stderr_only);
}

std::string read(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

fs::path fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("fleetbed_import_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(ImportCommand, OneInstanceBecomesAScenarioThatRuns) {
  const fs::path dir = fresh("one");
  fs::create_directories(dir);
  ASSERT_EQ(run("import clcbs " + kInstance.string() + " -o " + (dir / "s.yaml").string()), 0);
  EXPECT_NE(read(dir / "s.yaml").find("name: \"clcbs\""), std::string::npos);
  ASSERT_EQ(run("plan " + (dir / "s.yaml").string() + " --max-iterations 5 --out " +
                (dir / "plan").string()),
            0);
  EXPECT_TRUE(fs::exists(dir / "plan/plan.csv"));
  fs::remove_all(dir);
}

TEST(ImportCommand, AFolderGivesAFolderAndAnIndexNamingTheInvalidInstances) {
  const fs::path in = fresh("in"), out = fresh("out");
  fs::create_directories(in / "obstacle");
  fs::copy_file(kInstance, in / "obstacle/valid.yaml");
  // agent0's body (x in [11, 14]) overlaps the disc at 14.2 (radius 0.8).
  std::ofstream(in / "obstacle/overlap.yaml")
      << "agents:\n  - {name: agent0, start: [12, 10, 0], goal: [30, 10, 0]}\n"
         "map: {dimensions: [40, 30], obstacles: [[14.2, 10]]}\n";
  std::string err;
  ASSERT_EQ(run("import clcbs " + in.string() + " -o " + out.string(), &err), 0) << err;
  EXPECT_TRUE(fs::exists(out / "obstacle/valid.yaml"));
  EXPECT_TRUE(fs::exists(out / "obstacle/overlap.yaml"));
  EXPECT_NE(read(out / "obstacle/overlap.yaml").find("# invalid instance"), std::string::npos);
  const std::string index = read(out / "index.csv");
  EXPECT_NE(
      index.find(
          "obstacle/overlap.yaml,1,1,false,\"start of agent0 overlaps obstacle 0 at (14.2, 10)\""),
      std::string::npos)
      << index;
  EXPECT_NE(index.find("obstacle/valid.yaml,10,25,true,"), std::string::npos) << index;
  EXPECT_NE(err.find("1 invalid"), std::string::npos) << err;
  fs::remove_all(in);
  fs::remove_all(out);
}

TEST(ImportCommand, AMalformedInstanceInAFolderWritesNothing) {
  const fs::path in = fresh("bad_in"), out = fresh("bad_out");
  fs::create_directories(in);
  fs::copy_file(kInstance, in / "a.yaml");
  std::ofstream(in / "b.yaml") << "map: {dimensions: [10, 10]}\nagents:\n"
                                  "  - {name: a, start: [1, 1, x], goal: [2, 2, 0]}\n";
  std::string err;
  EXPECT_EQ(run("import clcbs " + in.string() + " -o " + out.string(), &err), 2);
  EXPECT_NE(err.find("b.yaml:3:"), std::string::npos) << err;
  EXPECT_NE(err.find("agents[0].start[2]"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("import mapf " + kInstance.string()), 2);
  fs::remove_all(in);
}

}  // namespace
