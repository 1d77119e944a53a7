// Tests of sim/src/batch_*.cpp: results.csv rows, determinism across --jobs, resume after
// a cut row and after a SIGKILL'ed process, shard + merge equal to one unsharded batch.
#include "batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

extern char** environ;

namespace fleetbed::sim {
namespace {

namespace fs = std::filesystem;
using test::options_for;
using test::read_file;
using test::write_file;

std::string fresh_dir(const std::string& name) { return test::fresh_batch_dir("batch", name); }

BatchSpec antipodal_spec(long count, std::uint64_t seed = 100) {
  return test::antipodal_spec(count, seed, "antipodal-2");
}

std::vector<RunRow> deterministic(const std::vector<RunRow>& rows) {
  std::vector<RunRow> out;
  for (const RunRow& r : rows) out.push_back(without_wall_times(r));
  return out;
}

nlohmann::json without_timing(nlohmann::json summary) {
  summary.erase("timing");
  summary.erase("batch");
  return summary;
}

TEST(BatchRows, FormatAndParseRoundTrip) {
  RunRow r;
  r.index = 12;
  r.scenario = "odd, \"name\"";
  r.seed = 18446744073709551615ull;
  r.vehicles = 3;
  r.success = true;
  r.status = "completed";
  r.collisions = 2;
  r.vehicle_vehicle = 1;
  r.vehicle_wall = 1;
  r.goals_reached = 3;
  r.vehicles_succeeded = 1;
  r.vehicles_collided = 2;
  r.vehicles_timed_out = 0;
  r.vehicles_heading_off = 1;
  r.makespan = 12.3456789;
  r.flowtime = 30.1 + 0.2;
  r.min_vehicle_separation = -0.0123456789012345;
  r.plan_valid = false;
  r.plan_violations = 4;
  r.plan_curvature_violations = 3;
  r.steer_saturation_s = 0.1 + 0.2;
  r.planner_status = "converged";
  r.planner_iterations = 345;
  r.plan_wall_s = 0.25;
  r.sim_wall_s = 0.5;
  const std::string line = format_row(r);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  RunRow back;
  ASSERT_FALSE(parse_row(line.substr(0, line.size() - 1), back));
  EXPECT_EQ(back, r);
  EXPECT_FALSE(back.min_obstacle_clearance);
  EXPECT_EQ(*back.min_vehicle_separation, *r.min_vehicle_separation);  // bit-identical
  EXPECT_EQ(back.steer_saturation_s, r.steer_saturation_s);
  EXPECT_EQ(*back.flowtime, *r.flowtime);
  EXPECT_EQ(back.plan_valid, std::optional<bool>(false));
  RunRow unchecked = r;  // nothing executed: no verdict, an empty cell
  unchecked.plan_valid.reset();
  unchecked.makespan.reset();
  const std::string unchecked_line = format_row(unchecked);
  ASSERT_FALSE(parse_row(unchecked_line.substr(0, unchecked_line.size() - 1), back));
  EXPECT_FALSE(back.plan_valid);
  EXPECT_FALSE(back.makespan);
  EXPECT_TRUE(parse_row("1,2,3", back));
  EXPECT_TRUE(parse_row(line.substr(0, line.size() / 2), back));
}

TEST(BatchRows, ReadingDropsOnlyAPartialLastLine) {
  const std::string dir = fresh_dir("read");
  fs::create_directories(dir);
  RunRow a, b;
  a.index = 0;
  b.index = 1;
  const std::string full = results_csv_text({a, b});
  write_file(dir + "/results.csv", full.substr(0, full.size() - 5));
  ResultsFile file = read_results_csv(dir + "/results.csv");
  EXPECT_TRUE(file.dropped_partial_line);
  ASSERT_EQ(file.rows.size(), 1u);
  EXPECT_EQ(file.complete_bytes, results_csv_text({a}).size());
  write_file(dir + "/results.csv", results_csv_header() + "\n1,broken\n" + format_row(b));
  EXPECT_THROW(read_results_csv(dir + "/results.csv"), BatchInputError);
  EXPECT_TRUE(read_results_csv(dir + "/missing.csv").rows.empty());
}

TEST(Shard, ParsesOneBasedKOverN) {
  std::string error;
  const auto s = parse_shard("2/3", error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 1);
  EXPECT_TRUE(s->contains(4));
  EXPECT_FALSE(s->contains(3));
  EXPECT_EQ(s->to_string(), "2/3");
  for (const char* bad : {"0/3", "4/3", "3", "/3", "1/", "a/b", "1/0", "1/3x"})
    EXPECT_FALSE(parse_shard(bad, error)) << bad;
}

class BatchFixture : public ::testing::Test {
 protected:
  static constexpr long kCount = 12;
  static void SetUpTestSuite() {
    reference_dir_ = fresh_dir("reference");
    reference_ =
        new BatchOutcome(run_batch(antipodal_spec(kCount), options_for(reference_dir_, 2)));
  }
  static void TearDownTestSuite() {
    delete reference_;
    fs::remove_all(fs::path(reference_dir_).parent_path());
  }
  static std::string reference_dir_;
  static BatchOutcome* reference_;
};
std::string BatchFixture::reference_dir_;
BatchOutcome* BatchFixture::reference_ = nullptr;

TEST_F(BatchFixture, WritesOneSortedRowPerRunAndASummary) {
  ASSERT_EQ(reference_->rows.size(), static_cast<std::size_t>(kCount));
  for (long i = 0; i < kCount; ++i) {
    EXPECT_EQ(reference_->rows[i].index, i);
    EXPECT_EQ(*reference_->rows[i].seed, 100u + i);
    EXPECT_EQ(reference_->rows[i].status, "completed");
  }
  const ResultsFile file = read_results_csv(reference_dir_ + "/results.csv");
  EXPECT_EQ(deterministic(file.rows), deterministic(reference_->rows));
  const auto summary = nlohmann::json::parse(read_file(reference_dir_ + "/summary.json"));
  EXPECT_EQ(summary["runs"], kCount);
  EXPECT_TRUE(summary["complete"].get<bool>());
  long collided = 0;
  for (const RunRow& r : reference_->rows) collided += r.collided() ? 1 : 0;
  EXPECT_EQ(summary["collision"]["count"], collided);
  EXPECT_EQ(summary["batch"]["shard"], "1/1");
  EXPECT_EQ(summary["batch"]["planner"], "straight");
}

TEST_F(BatchFixture, ResultsDoNotDependOnJobs) {
  const std::string dir = fresh_dir("jobs1");
  const BatchOutcome one = run_batch(antipodal_spec(kCount), options_for(dir, 1));
  EXPECT_EQ(deterministic(one.rows), deterministic(reference_->rows));
  EXPECT_EQ(without_timing(one.summary), without_timing(reference_->summary));
}

TEST_F(BatchFixture, ResumeAfterARowCutMidWriteGivesTheSameResults) {
  const std::string dir = fresh_dir("cut");
  fs::create_directories(dir);
  fs::copy_file(reference_dir_ + "/batch.json", dir + "/batch.json");
  // Keep the header, four rows and half of the fifth, as a SIGKILL in write() could.
  const std::string text = read_file(reference_dir_ + "/results.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 5; ++line) cut = text.find('\n', cut) + 1;
  cut += (text.find('\n', cut) - cut) / 2;
  write_file(dir + "/results.csv", text.substr(0, cut));

  BatchOptions o = options_for(dir, 2);
  o.resume = true;
  const BatchOutcome resumed = run_batch(antipodal_spec(kCount), o);
  EXPECT_EQ(resumed.resumed, 4);
  EXPECT_EQ(resumed.executed, kCount - 4);
  EXPECT_EQ(deterministic(resumed.rows), deterministic(reference_->rows));
  EXPECT_EQ(deterministic(read_results_csv(dir + "/results.csv").rows),
            deterministic(reference_->rows));
  EXPECT_EQ(without_timing(resumed.summary), without_timing(reference_->summary));

  // Resuming a finished batch runs nothing and changes nothing.
  const BatchOutcome again = run_batch(antipodal_spec(kCount), o);
  EXPECT_EQ(again.executed, 0);
  EXPECT_EQ(deterministic(again.rows), deterministic(reference_->rows));
}

TEST_F(BatchFixture, RefusesToMixBatches) {
  // Without --resume a folder with results is not overwritten.
  EXPECT_THROW(run_batch(antipodal_spec(kCount), options_for(reference_dir_, 1)), BatchInputError);
  // --resume of a different batch (another seed) is refused.
  const std::string dir = fresh_dir("mix");
  fs::create_directories(dir);
  fs::copy_file(reference_dir_ + "/batch.json", dir + "/batch.json");
  fs::copy_file(reference_dir_ + "/results.csv", dir + "/results.csv");
  BatchOptions o = options_for(dir, 1);
  o.resume = true;
  EXPECT_THROW(run_batch(antipodal_spec(kCount, 999), o), BatchInputError);
  // Merging a folder with itself would count every run twice.
  EXPECT_THROW(merge_batches({reference_dir_, dir}, fresh_dir("mix-merged")), BatchInputError);
}

TEST_F(BatchFixture, ShardsMergedEqualTheUnshardedBatch) {
  std::vector<std::string> dirs;
  for (int k = 0; k < 3; ++k) {
    dirs.push_back(fresh_dir("shard" + std::to_string(k + 1)));
    BatchOptions o = options_for(dirs.back(), 1 + k % 2);
    o.shard = Shard{k, 3};
    const BatchOutcome shard = run_batch(antipodal_spec(kCount), o);
    EXPECT_EQ(shard.shard_runs, 4);
    for (const RunRow& r : shard.rows) EXPECT_EQ(r.index % 3, k);
  }
  const std::string merged_dir = fresh_dir("merged");
  const MergeOutcome merged = merge_batches({dirs[2], dirs[0], dirs[1]}, merged_dir);
  EXPECT_EQ(merged.missing, 0);
  EXPECT_EQ(deterministic(merged.rows), deterministic(reference_->rows));
  EXPECT_EQ(deterministic(read_results_csv(merged_dir + "/results.csv").rows),
            deterministic(reference_->rows));
  EXPECT_EQ(without_timing(merged.summary), without_timing(reference_->summary));
  // Two of three shards: a partial merge that says so.
  const MergeOutcome partial = merge_batches({dirs[0], dirs[1]}, fresh_dir("merged-partial"));
  EXPECT_EQ(partial.missing, 4);
  EXPECT_FALSE(partial.summary["complete"].get<bool>());
}

/// Runs the fleetbed program with `args`; returns its pid.
pid_t spawn_fleetbed(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{test::fleetbed_program()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

long complete_lines(const std::string& path) {
  const std::string text = read_file(path);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

TEST(BatchKill, SigkilledBatchResumesToTheSameResults) {
  const std::vector<std::string> batch{"batch",   "--generator", "antipodal:vehicles=3",
                                       "--count", "24",          "--seed",
                                       "5",       "--planner",   "straight",
                                       "--jobs",  "2",           "--quiet",
                                       "--out"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = batch;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const std::string reference = fresh_dir("kill-reference"), killed = fresh_dir("kill-resumed");
  const pid_t ref = spawn_fleetbed(with({reference}));
  ASSERT_GT(ref, 0);
  ASSERT_TRUE(WIFEXITED(wait_status(ref)));

  const pid_t child = spawn_fleetbed(with({killed}));
  ASSERT_GT(child, 0);
  // Kill it once a few rows are on disk, wherever its threads are.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (complete_lines(killed + "/results.csv") < 6 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(child, SIGKILL);
  const int status = wait_status(child);
  const long rows_at_kill = complete_lines(killed + "/results.csv") - 1;
  std::printf("killed: %s after %ld rows\n",
              WIFSIGNALED(status) ? "by SIGKILL" : "no (it had finished)", rows_at_kill);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the batch finished before the kill; make it longer";
  EXPECT_LT(rows_at_kill, 24);

  const pid_t resumed = spawn_fleetbed(with({killed, "--resume"}));
  ASSERT_GT(resumed, 0);
  const int resumed_status = wait_status(resumed);
  ASSERT_TRUE(WIFEXITED(resumed_status));
  EXPECT_EQ(WEXITSTATUS(resumed_status), 0);
  const auto want = deterministic(read_results_csv(reference + "/results.csv").rows);
  const auto got = deterministic(read_results_csv(killed + "/results.csv").rows);
  ASSERT_EQ(want.size(), 24u);
  EXPECT_EQ(got, want);
  EXPECT_EQ(without_timing(nlohmann::json::parse(read_file(killed + "/summary.json"))),
            without_timing(nlohmann::json::parse(read_file(reference + "/summary.json"))));

  // Without --resume the program refuses the used folder with exit status 2.
  const pid_t refused = spawn_fleetbed(with({killed}));
  const int refused_status = wait_status(refused);
  ASSERT_TRUE(WIFEXITED(refused_status));
  EXPECT_EQ(WEXITSTATUS(refused_status), 2);
}

}  // namespace
}  // namespace fleetbed::sim
