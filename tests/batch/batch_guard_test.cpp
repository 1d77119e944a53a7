// Tests of the batch folder's guards (sim/src/batch_*.cpp): a merge never writes into one
// of its inputs, an edited row is refused by its checksum, a folder in use by one batch is
// refused to a second, and worker threads that cannot start are not an abort.
#include "batch/batch_test_support.h"

#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <filesystem>
#include <future>
#include <optional>
#include <thread>

extern char** environ;

namespace fleetbed::sim {
namespace {

namespace fs = std::filesystem;

using test::options_for;
using test::read_file;
using test::write_file;

std::string fresh_dir(const std::string& name) {
  return test::fresh_batch_dir("batch-guard", name);
}

BatchSpec antipodal_spec(long count) { return test::antipodal_spec(count, 300, "guard"); }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const BatchInputError& e) {
    return e.what();
  }
  return "";
}

TEST(BatchGuard, MergeRefusesAnOutputFolderThatIsAnInput) {
  std::vector<std::string> dirs;
  for (int k = 0; k < 2; ++k) {
    dirs.push_back(fresh_dir("shard" + std::to_string(k + 1)));
    BatchOptions o = options_for(dirs.back());
    o.shard = Shard{k, 2};
    run_batch(antipodal_spec(4), o);
  }
  const std::string manifest = read_file(dirs[0] + "/batch.json");
  const std::string results = read_file(dirs[0] + "/results.csv");
  // The same folder spelt three ways.
  const std::string parent = fs::path(dirs[0]).parent_path().string();
  for (const std::string& out : {dirs[0], dirs[0] + "/", parent + "/./shard1"}) {
    const std::string error = error_of([&] { merge_batches(dirs, out); });
    EXPECT_NE(error.find("is one of the inputs"), std::string::npos) << out << ": " << error;
  }
  EXPECT_EQ(read_file(dirs[0] + "/batch.json"), manifest);
  EXPECT_EQ(read_file(dirs[0] + "/results.csv"), results);
  // The shard still resumes (nothing to do) after the refused merge.
  BatchOptions o = options_for(dirs[0]);
  o.shard = Shard{0, 2};
  o.resume = true;
  EXPECT_EQ(run_batch(antipodal_spec(4), o).executed, 0);
  EXPECT_EQ(merge_batches(dirs, fresh_dir("merged")).rows.size(), 4u);
}

TEST(BatchGuard, AnEditedRowIsRefusedByItsChecksum) {
  const std::string dir = fresh_dir("edited");
  run_batch(antipodal_spec(3), options_for(dir));
  const std::string text = read_file(dir + "/results.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), results_csv_header());
  EXPECT_NE(results_csv_header().find(",sim_wall_s,checksum"), std::string::npos);
  // Row 1 (the second line) claims a different vehicle count; every other byte is kept.
  const std::size_t row = text.find('\n') + 1;
  const std::size_t vehicles = text.find(',', text.find(',', text.find(',', row) + 1) + 1) + 1;
  ASSERT_EQ(text.substr(vehicles, 2), "2,");
  std::string edited = text;
  edited[vehicles] = '3';
  write_file(dir + "/results.csv", edited);
  BatchOptions o = options_for(dir);
  o.resume = true;
  const std::string error = error_of([&] { run_batch(antipodal_spec(3), o); });
  EXPECT_NE(error.find("results.csv:2: checksum"), std::string::npos) << error;
  EXPECT_NE(error.find("does not match"), std::string::npos) << error;
  EXPECT_NE(error_of([&] { merge_batches({dir}, fresh_dir("edited-merged")); }), "");
  // The original row is accepted again.
  write_file(dir + "/results.csv", text);
  EXPECT_EQ(run_batch(antipodal_spec(3), o).resumed, 3);
}

TEST(BatchGuard, ASecondBatchOnAFolderInUseIsRefused) {
  const std::string dir = fresh_dir("locked");
  std::promise<void> entered, release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> first_call{true};
  BatchSpec slow = antipodal_spec(2);
  const auto make = slow.make_run;
  slow.make_run = [&, make](long index) {
    if (first_call.exchange(false)) {
      entered.set_value();
      released.wait();
    }
    return make(index);
  };
  auto first = std::async(std::launch::async, [&] { return run_batch(slow, options_for(dir)); });
  entered.get_future().wait();
  // The first batch holds the folder: a second one (even with --resume) and a merge into it
  // are refused, and the first batch's files are left alone.
  BatchOptions o = options_for(dir);
  o.resume = true;
  const std::string error = error_of([&] { run_batch(antipodal_spec(2), o); });
  EXPECT_NE(error.find("is in use by another fleetbed batch"), std::string::npos) << error;
  const std::string other = fresh_dir("locked-other");
  run_batch(antipodal_spec(2), options_for(other));
  EXPECT_NE(error_of([&] { merge_batches({other}, dir); }).find("in use"), std::string::npos);
  release.set_value();
  const BatchOutcome done = first.get();
  EXPECT_EQ(done.executed, 2);
  EXPECT_EQ(read_results_csv(dir + "/results.csv").rows.size(), 2u);
  // Once it has ended, the folder is free again.
  EXPECT_EQ(run_batch(antipodal_spec(2), o).resumed, 2);
}

/// Runs `command` through /bin/sh; returns its wait status (stdout and stderr to `log`).
int run_shell(const std::string& command, const std::string& log) {
  const std::string line = command + " > '" + log + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(BatchGuard, WorkerThreadsThatCannotStartAreNotAnAbort) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory does not fit under ulimit -v";
#endif
  // Every thread reserves a 1 GiB stack (RLIMIT_STACK) in a 4 GiB address space: a few
  // threads start, the others fail with EAGAIN, as under `ulimit -u` on a shared machine.
  const std::string dir = fresh_dir("threads");
  const std::string log = dir + ".log";
  const std::string fleetbed = test::fleetbed_program();
  const int status = run_shell("ulimit -s 1048576 && ulimit -v 4194304 && exec '" + fleetbed +
                                   "' batch --generator antipodal:vehicles=2 --count 12 "
                                   "--planner straight --jobs 12 --quiet --out '" +
                                   dir + "'",
                               log);
  const std::string output = read_file(log);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << ":\n" << output;
  EXPECT_EQ(output.find("terminate"), std::string::npos) << output;
  if (WEXITSTATUS(status) == 0) {
    // Fewer workers: said so, and every run is there.
    EXPECT_NE(output.find("warning: started "), std::string::npos) << output;
    EXPECT_NE(output.find(" of 12 worker threads"), std::string::npos) << output;
    EXPECT_EQ(read_results_csv(dir + "/results.csv").rows.size(), 12u);
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 1) << output;
    EXPECT_NE(output.find("cannot start a worker thread"), std::string::npos) << output;
  }
}

TEST(BatchGuard, ABatchOfMoreRunsThanTheLimitIsRefusedBeforeAnythingIsWritten) {
  const std::string dir = fresh_dir("too-many");
  BatchSpec spec = antipodal_spec(kMaxBatchRuns + 1);
  spec.make_run = [](long) -> RunInput { throw std::runtime_error("no run may start"); };
  std::string error;
  try {
    run_batch(spec, options_for(dir));
  } catch (const std::exception& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("a batch of 1000001 runs: at most 1000000 runs"), std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(BatchGuard, TheCommandRefusesACountAboveTheLimitAndSeedsPast2To64) {
  // Under 4 GiB of address space, so that a batch that set out to list 10^9 runs would fail
  // at once instead of taking the machine's memory.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  const std::string limit;  // the sanitizers' shadow memory does not fit under ulimit -v
#else
  const std::string limit = "ulimit -v 4194304 && ";
#endif
  const std::string fleetbed = test::fleetbed_program();
  const auto batch = [&](const std::string& dir, const std::string& args) {
    return run_shell(limit + "exec '" + fleetbed +
                         "' batch --generator antipodal:vehicles=2 --planner straight --quiet " +
                         args + " --out '" + dir + "'",
                     dir + ".log");
  };
  for (const char* count : {"1000000000", "1000001"}) {
    const std::string dir = fresh_dir(std::string("count-") + count);
    const int status = batch(dir, std::string("--count ") + count);
    const std::string output = read_file(dir + ".log");
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 2) << output;
    EXPECT_NE(output.find("--count"), std::string::npos) << output;
    EXPECT_NE(output.find("from 1 to 1000000, got '" + std::string(count) + "'"), std::string::npos)
        << output;
    EXPECT_FALSE(fs::exists(dir));
  }
  // Run i has seed --seed + i: the last seed must not wrap past 2^64 - 1.
  const std::string wraps = fresh_dir("seed-wraps");
  const int status = batch(wraps, "--count 2 --seed 18446744073709551615");
  const std::string output = read_file(wraps + ".log");
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 2) << output;
  EXPECT_NE(output.find("command line: --seed 18446744073709551615 with --count 2: the last "
                        "run's seed would pass 18446744073709551615"),
            std::string::npos)
      << output;
  EXPECT_FALSE(fs::exists(wraps));
  const std::string last = fresh_dir("seed-last");
  ASSERT_EQ(batch(last, "--count 2 --seed 18446744073709551614"), 0) << read_file(last + ".log");
  const ResultsFile file = read_results_csv(last + "/results.csv");
  ASSERT_EQ(file.rows.size(), 2u);
  EXPECT_EQ(file.rows[1].seed, std::optional<std::uint64_t>(18446744073709551615u));
}

TEST(BatchGuard, TheCommandsRefusalsOfAFolderNameItsFileAndLine) {
  const std::string dir = fresh_dir("refusals");
  const std::string log = dir + ".log";
  const auto batch = [&](const std::string& args) {
    const int status = run_shell("exec '" + test::fleetbed_program() +
                                     "' batch --generator antipodal:vehicles=2 --count 2 "
                                     "--planner straight --quiet --out '" +
                                     dir + "' " + args,
                                 log);
    EXPECT_TRUE(WIFEXITED(status));
    return WEXITSTATUS(status);
  };
  // Each refusal is one line that begins with the file it is about, exit status 2.
  const auto expect_refusal = [&](const std::string& args, const std::string& message) {
    EXPECT_EQ(batch(args), 2) << args;
    EXPECT_EQ(read_file(log), message + "\n") << args;
  };
  ASSERT_EQ(batch("--seed 7"), 0) << read_file(log);
  const std::string results = dir + "/results.csv", manifest = dir + "/batch.json";
  expect_refusal("--seed 7", results +
                                 ": already holds 2 runs; pass --resume to continue that "
                                 "batch, or choose another --out");
  expect_refusal("--seed 8 --resume", manifest +
                                          ": describes a different batch (\"source.seed\": 7 "
                                          "there, 8 in this command); resume only the same "
                                          "command");
  const std::string text = read_file(results);
  const std::size_t row0 = text.find('\n') + 1;
  write_file(results, text + text.substr(row0, text.find('\n', row0) + 1 - row0));
  expect_refusal("--seed 7 --resume", results + ":4: run 0 appears twice (first on line 2)");
  fs::remove(manifest);
  expect_refusal("--seed 7 --resume", manifest + ": missing, so the 3 runs of " + results +
                                          " cannot be checked to be of this batch; choose "
                                          "another --out");
  write_file(results, text);  // the rows alone, without their batch.json: still refused
  EXPECT_EQ(batch("--seed 7 --resume"), 2);
  EXPECT_EQ(read_file(results), text);
}

}  // namespace
}  // namespace fleetbed::sim
