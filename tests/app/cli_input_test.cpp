// Adversarial inputs through the `fleetbed` program: shapes Box2D cannot hold, render and
// command-line values out of range. Each must exit 2 with "file:line:column: key: message"
// (or "command line: --flag: message") and write nothing; none may abort.
#include "app/cli_test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() /
         ("fleetbed_cli_input_" + name + "_" + std::to_string(::getpid()));
}

/// Runs the program with `args`, capturing stderr into `err`.
int run(const std::string& args, std::string* err = nullptr) {
  return fleetbed::test::run_fleetbed(args, err, fleetbed::test::Printed::stderr_only);
}

/// Writes `yaml` to a scenario file named after `name`; returns its path.
std::string scenario_file(const std::string& name, const std::string& yaml) {
  const fs::path path = temp_path(name + ".yaml");
  std::ofstream(path) << yaml;
  return path.string();
}

/// One vehicle driving 3 m, and `obstacle` (a YAML flow map) well away from it.
std::string with_obstacle(const std::string& obstacle) {
  return "name: adversarial\n"
         "world:\n"
         "  obstacles:\n"
         "    - " +
         obstacle +
         "\n"
         "vehicles:\n"
         "  - {name: a, start: [0, -5, 0], goal: [3, -5, 0]}\n";
}

/// Expects `fleetbed run FILE` to exit 2 naming `key` at a line and column of FILE, and to
/// leave its output folder unwritten.
void expect_rejected_run(const std::string& name, const std::string& yaml, const std::string& key) {
  const std::string file = scenario_file(name, yaml);
  const fs::path out = temp_path(name + "_out");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run("run " + file + " --out " + out.string(), &err), 2) << err;
  const std::regex located(
      std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      ":[1-9][0-9]*:[1-9][0-9]*: " + std::regex_replace(key, std::regex(R"([.\[\]])"), R"(\$&)") +
      ": ");
  EXPECT_TRUE(std::regex_search(err, located)) << err;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written on bad input";
  fs::remove(file);
}

TEST(CliInput, ThinBoxIsRejectedNotAborted) {
  expect_rejected_run("thin_box", with_obstacle("{box: {center: [5, 5], size: [4, 0.002]}}"),
                      "world.obstacles[0].box.size");
}

TEST(CliInput, SliverPolygonIsRejectedNotAborted) {
  expect_rejected_run("sliver", with_obstacle("{polygon: {points: [[5, 5], [9, 5], [5, 5.0001]]}}"),
                      "world.obstacles[0].polygon.points");
}

TEST(CliInput, MillimetreTriangleIsRejectedNotAborted) {
  expect_rejected_run("mm_triangle",
                      with_obstacle("{polygon: {points: [[5, 5], [5.001, 5], [5, 5.001]]}}"),
                      "world.obstacles[0].polygon.points");
}

TEST(CliInput, TinyVehicleModelIsRejectedNotAborted) {
  expect_rejected_run("tiny_model",
                      "vehicles:\n"
                      "  - name: a\n"
                      "    start: [0, 0, 0]\n"
                      "    goal: [3, 0, 0]\n"
                      "    model: {length: 0.001, width: 0.0001, wheelbase: 0.0005}\n",
                      "vehicles[0].model.width");
}

TEST(CliInput, BatchWithOneThinBoxExitsTwoUpFront) {
  const std::string good =
      scenario_file("batch_good", with_obstacle("{circle: {center: [5, 5], radius: 1}}"));
  const std::string bad =
      scenario_file("batch_bad", with_obstacle("{box: {center: [5, 5], size: [4, 0.002]}}"));
  const fs::path out = temp_path("batch_out");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run("batch " + good + " " + bad + " --quiet --jobs 1 --out " + out.string(), &err), 2)
      << err;
  EXPECT_NE(err.find(bad + ":"), std::string::npos) << err;
  EXPECT_NE(err.find("world.obstacles[0].box.size"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(good);
  fs::remove(bad);
}

TEST(CliInput, OddFrameWidthWithVideoIsCaughtBeforeAnythingIsWritten) {
  const std::string file =
      scenario_file("odd_width", with_obstacle("{circle: {center: [5, 5], radius: 1}}") +
                                     "render: {width: 1281}\n");
  const fs::path out = temp_path("odd_width_out");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run("run " + file + " --video --out " + out.string(), &err), 2) << err;
  EXPECT_NE(err.find("render.width"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out)) << "the CSVs and report.json must not be written";
  fs::remove(file);
}

TEST(CliInput, OddFrameWidthWithRenderFailuresIsCaughtBeforeTheBatch) {
  const std::string file =
      scenario_file("odd_batch", with_obstacle("{circle: {center: [5, 5], radius: 1}}") +
                                     "render: {width: 1281}\n");
  const fs::path out = temp_path("odd_batch_out");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run("batch " + file + " --quiet --render-failures 1 --out " + out.string(), &err), 2)
      << err;
  EXPECT_NE(err.find("render.width"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(file);
}

TEST(CliInput, RenderFpsOutOfRangeIsALoaderError) {
  for (const char* fps : {"1e9", "1e-300"}) {
    SCOPED_TRACE(fps);
    expect_rejected_run(
        "fps",
        with_obstacle("{circle: {center: [5, 5], radius: 1}}") + "render: {fps: " + fps + "}\n",
        "render.fps");
  }
}

TEST(CliInput, NonFiniteFpsFlagIsRejected) {
  for (const char* fps : {"nan", "inf", "-inf"}) {
    SCOPED_TRACE(fps);
    const fs::path out = temp_path("fps_flag_out");
    fs::remove_all(out);
    std::string err;
    EXPECT_EQ(run(std::string("run --fps ") + fps + " --out " + out.string(), &err), 2) << err;
    EXPECT_NE(err.find("--fps"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CliInput, NegativeSeedGetsAClearMessage) {
  // An output folder of their own: an accepted seed would write a batch there.
  const std::string out = " --out " + temp_path("seed_out").string();
  for (const std::string command :
       {"generate antipodal --seed -1", "batch -g antipodal -c 1 --seed -1"}) {
    SCOPED_TRACE(command);
    std::string err;
    EXPECT_EQ(run(command + out, &err), 2) << err;
    EXPECT_NE(err.find("--seed"), std::string::npos) << err;
    EXPECT_NE(err.find("whole number"), std::string::npos) << err;
    EXPECT_EQ(err.find("At Most"), std::string::npos) << err;
  }
}

TEST(CliInput, RangeMessagesAreShort) {
  // A range check must not print DBL_MAX in full (309 digits).
  for (const std::string command : {"run --duration -5", "run --max-iterations -3",
                                    "batch -g antipodal -c -1", "batch -g antipodal -c 1 -j -2"}) {
    SCOPED_TRACE(command);
    std::string err;
    EXPECT_EQ(run(command + " --out " + temp_path("range_out").string(), &err), 2) << err;
    EXPECT_LT(err.size(), 400u) << err;
    EXPECT_EQ(err.find("0000000000"), std::string::npos) << err;
  }
}

TEST(CliInput, TinySimStepFromSetIsRejected) {
  // Was "completed, 0.00 s simulated", success no, exit 0.
  const fs::path out = temp_path("tiny_dt_out");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run("run --set sim.dt=1e-300 --out " + out.string(), &err), 2) << err;
  EXPECT_NE(err.find("--set sim.dt=1e-300:1:8: sim.dt: "), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliInput, HugeDurationIsRejected) {
  // Was std::length_error from vector::reserve (exit 1).
  std::string err;
  EXPECT_EQ(run("run --set sim.duration=1e17 --out " + temp_path("huge_out").string(), &err), 2)
      << err;
  EXPECT_NE(err.find("sim.duration: "), std::string::npos) << err;
}

TEST(CliInput, DevZeroIsRejectedWithoutReadingItAll) {
  std::string err;
  EXPECT_EQ(run("plan /dev/zero --out " + temp_path("zero_out").string(), &err), 2) << err;
  EXPECT_NE(err.find("/dev/zero:"), std::string::npos) << err;
  EXPECT_NE(err.find("MiB"), std::string::npos) << err;
}

}  // namespace
