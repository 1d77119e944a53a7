// run_batch(): worker threads pull run indices from one atomic counter, run each scenario
// in its own world, and append its row to results.csv in one write() followed by fsync(),
// so that a kill leaves at most one partial last line (which --resume drops and reruns).
#include "fleetbed/sim/batch.h"

#include "batch_files.h"

#include "fleetbed/record/files.h"
#include "fleetbed/scenario/import_clcbs.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace fleetbed::sim {

std::string Shard::to_string() const {
  return std::to_string(index + 1) + "/" + std::to_string(count);
}

std::optional<Shard> parse_shard(const std::string& text, std::string& error) {
  const auto slash = text.find('/');
  char* end = nullptr;
  const long k = slash == std::string::npos ? 0 : std::strtol(text.c_str(), &end, 10);
  const bool k_ok = slash != std::string::npos && end == text.c_str() + slash && slash > 0;
  const long n = k_ok ? std::strtol(text.c_str() + slash + 1, &end, 10) : 0;
  if (!k_ok || *end != '\0' || slash + 1 == text.size() || n < 1 || n > 1000000 || k < 1 || k > n) {
    error = "--shard '" + text + "': expected K/N with 1 <= K <= N (K is 1-based)";
    return std::nullopt;
  }
  return Shard{static_cast<int>(k - 1), static_cast<int>(n)};
}

nlohmann::json manifest_without_shard(nlohmann::json manifest) {
  manifest.erase("shard");
  return manifest;
}

namespace {

using Clock = std::chrono::steady_clock;

/// results.csv opened for appending; every append is one write() of a whole row, then fsync().
class ResultsAppender {
 public:
  explicit ResultsAppender(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
    // The rows' fsync() makes their bytes durable, not the name of a file this open() may
    // just have created: without this, a crash could lose results.csv with every row in it.
    try {
      sync_parent_folder(path);
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
  ~ResultsAppender() {
    if (fd_ >= 0) ::close(fd_);
  }
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;

  void append(const std::string& line) {
    std::size_t written = 0;
    // One write() normally takes the whole row; the loop only covers a short write
    // (disk full, a signal), after which the row may be partial: read_results_csv() then
    // drops it on --resume if it is the last line.
    while (written < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        throw std::runtime_error("cannot append to " + path_ + ": " + std::strerror(errno));
      written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0)
      throw std::runtime_error("cannot flush " + path_ + ": " + std::strerror(errno));
  }

 private:
  std::string path_;
  int fd_ = -1;
};

/// Progress on stderr: one line overwritten in place on a terminal; elsewhere (CI logs,
/// Slurm output) a line at every tenth of the work, so a log stays short.
class Progress {
 public:
  Progress(bool enabled, long total, long already_done)
      : enabled_(enabled && total > 0),
        tty_(::isatty(STDERR_FILENO) == 1),
        total_(total),
        done_(already_done),
        first_done_(already_done),
        start_(Clock::now()),
        last_print_(start_) {
    next_tenth_ = tenth_after(done_);
  }

  /// Called with the lock held after each finished run.
  void run_finished() {
    ++done_;
    if (!enabled_) return;
    const auto now = Clock::now();
    if (tty_) {
      if (now - last_print_ < std::chrono::milliseconds(200) && done_ < total_) return;
      std::fprintf(stderr, "\r%s   ",
                   line(now).c_str());  // the spaces cover a longer previous line
      if (done_ == total_) std::fputc('\n', stderr);
    } else {
      if (done_ < next_tenth_ && done_ < total_) return;
      std::fprintf(stderr, "%s\n", line(now).c_str());
      next_tenth_ = tenth_after(done_);
    }
    std::fflush(stderr);
    last_print_ = now;
  }

 private:
  long tenth_after(long done) const {
    const long step = std::max(1L, total_ / 10);
    return (done / step + 1) * step;
  }

  std::string line(Clock::time_point now) const {
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const long ran = done_ - first_done_;
    const double rate = elapsed > 0.0 ? ran / elapsed : 0.0;
    char eta[32] = "-";
    if (rate > 0.0) {
      const long left = static_cast<long>((total_ - done_) / rate + 0.5);
      std::snprintf(eta, sizeof eta, "%ldm%02lds", left / 60, left % 60);
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "batch: %ld/%ld runs (%3.0f%%)  %.2f runs/s  %s left", done_,
                  total_, 100.0 * done_ / total_, rate, eta);
    return buf;
  }

  bool enabled_;
  bool tty_;
  long total_;
  long done_;
  long first_done_;
  long next_tenth_ = 0;
  Clock::time_point start_;
  Clock::time_point last_print_;
};

/// The row of a scenario without its external plan (`fleetbed batch --plans`).
RunRow plan_missing_row(long index, const RunInput& input, const Scenario& scenario) {
  RunRow r;
  r.index = index;
  r.scenario = input.scenario_id;
  r.seed = input.seed;
  r.vehicles = static_cast<int>(scenario.vehicles.size());
  r.status = "plan_missing";
  return r;
}

/// The first key (dotted, into nested objects) whose values differ between two manifests,
/// as `"key": A there, B in this command` (values cut at 60 characters); "" when they agree.
std::string first_difference(const nlohmann::json& there, const nlohmann::json& here,
                             const std::string& path = "") {
  if (there == here) return "";
  if (!there.is_object() || !here.is_object()) {
    const auto shown = [](const nlohmann::json& value) {
      std::string text = value.is_null() ? "nothing" : value.dump();
      return text.size() > 60 ? text.substr(0, 57) + "..." : text;
    };
    return "\"" + path + "\": " + shown(there) + " there, " + shown(here) + " in this command";
  }
  std::set<std::string> keys;
  for (const nlohmann::json* m : {&there, &here})
    for (const auto& item : m->items()) keys.insert(item.key());
  const nlohmann::json missing;  // null: the key is not there
  for (const std::string& key : keys) {
    const std::string difference = first_difference(there.contains(key) ? there[key] : missing,
                                                    here.contains(key) ? here[key] : missing,
                                                    path.empty() ? key : path + "." + key);
    if (!difference.empty()) return difference;
  }
  return "";
}

/// Checks the folder against the batch and returns the rows already done (for --resume).
/// Every refusal names the file it is about (and the line of results.csv).
std::vector<RunRow> prepare_folder(const BatchSpec& spec, const BatchOptions& options,
                                   const nlohmann::json& manifest) {
  const std::string results_path = join_path(options.out_dir, "results.csv");
  const std::string manifest_path = join_path(options.out_dir, "batch.json");
  const auto previous_manifest = detail::read_manifest(options.out_dir);
  ResultsFile existing = read_results_csv(results_path);
  const std::string runs = std::to_string(existing.rows.size()) + " runs";
  if (!options.resume) {
    if (!existing.rows.empty())
      throw BatchInputError(results_path + ": already holds " + runs +
                            "; pass --resume to continue that batch, or choose another --out");
    existing = ResultsFile{};
  } else if (!existing.rows.empty() || previous_manifest) {
    if (!previous_manifest)
      throw BatchInputError(manifest_path + ": missing, so the " + runs + " of " + results_path +
                            " cannot be checked to be of this batch; choose another --out");
    if (*previous_manifest != manifest)
      throw BatchInputError(manifest_path + ": describes a different batch (" +
                            first_difference(*previous_manifest, manifest) +
                            "); resume only the same command");
  }
  std::map<long, std::size_t> line_of;  // run index -> its line in results.csv
  for (std::size_t i = 0; i < existing.rows.size(); ++i) {
    const long index = existing.rows[i].index;
    const std::string at = results_path + ":" + std::to_string(i + 2) + ": run " +
                           std::to_string(index);  // line 1 is the header
    if (index >= spec.count || !options.shard.contains(index))
      throw BatchInputError(at + " does not belong to this batch or shard");
    const auto [first, inserted] = line_of.emplace(index, i + 2);
    if (!inserted)
      throw BatchInputError(at + " appears twice (first on line " + std::to_string(first->second) +
                            ")");
  }
  // Drop a partial last row (a kill mid-write) and, without --resume, everything.
  const off_t keep = static_cast<off_t>(existing.complete_bytes);
  if (::truncate(results_path.c_str(), keep) != 0 && errno != ENOENT)
    throw std::runtime_error("cannot truncate " + results_path + ": " + std::strerror(errno));
  write_file_atomic(manifest_path, detail::dump_json(manifest));
  return existing.rows;
}

}  // namespace

BatchOutcome run_batch(const BatchSpec& spec, const BatchOptions& options) {
  if (spec.count < 0 || !spec.make_run)
    throw std::invalid_argument("run_batch: a count >= 0 and make_run are needed");
  if (options.shard.count < 1 || options.shard.index < 0 ||
      options.shard.index >= options.shard.count)
    throw std::invalid_argument("run_batch: bad shard");
  if (spec.count > kMaxBatchRuns)
    throw BatchInputError("a batch of " + std::to_string(spec.count) + " runs: at most " +
                          std::to_string(kMaxBatchRuns) +
                          " runs per batch; make a larger study of several batches");
  const auto start = Clock::now();
  nlohmann::json manifest = spec.manifest;
  manifest["runs"] = spec.count;
  manifest["planner"] = spec.planner ? enum_name(*spec.planner) : "each scenario's algorithm";
  manifest["shard"] = options.shard.to_string();

  BatchOutcome outcome;
  create_folders(options.out_dir);
  // Held until the batch has written its last file: a second batch on this folder is refused.
  const detail::FolderLock lock(options.out_dir);
  outcome.rows = prepare_folder(spec, options, manifest);
  outcome.resumed = static_cast<long>(outcome.rows.size());
  std::set<long> done;
  for (const RunRow& r : outcome.rows) done.insert(r.index);
  std::vector<long> pending;
  for (long i = 0; i < spec.count; ++i) {
    if (!options.shard.contains(i)) continue;
    ++outcome.shard_runs;
    if (!done.count(i)) pending.push_back(i);
  }

  const std::string results_path = join_path(options.out_dir, "results.csv");
  {
    ResultsAppender appender(results_path);
    if (outcome.resumed == 0 && read_results_csv(results_path).complete_bytes == 0)
      appender.append(results_csv_header() + "\n");

    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // guards the appender, outcome.rows, progress and first_error
    std::string first_error;
    Progress progress(options.progress, outcome.shard_runs, outcome.resumed);

    auto worker = [&] {
      while (!stop) {
        const std::size_t k = next++;
        if (k >= pending.size()) return;
        const long index = pending[k];
        RunRow row;
        try {
          const RunInput input = spec.make_run(index);
          if (!input.scenario) {
            row = generator_failed_row(index, input.scenario_id, input.seed.value_or(0), 0);
          } else if (!footprint_conflicts(*input.scenario).empty()) {
            // Starts or goals on an obstacle or on each other: no plan can be executed.
            row = invalid_instance_row(index, input.scenario_id, input.seed,
                                       static_cast<int>(input.scenario->vehicles.size()));
          } else if (input.plan_missing) {
            row = plan_missing_row(index, input, *input.scenario);
          } else if (!input.plan_file.empty()) {
            const RunResult run =
                run_plan_file(*input.scenario, input.plan_file, spec.plan_options);
            row = make_row(index, input.scenario_id, input.seed, run);
          } else {
            const RunResult run = run_scenario(*input.scenario, spec.planner);
            row = make_row(index, input.scenario_id, input.seed, run);
          }
          const std::string line = format_row(row);
          std::lock_guard<std::mutex> lock(mutex);
          appender.append(line);
          outcome.rows.push_back(std::move(row));
          ++outcome.executed;
          progress.run_finished();
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mutex);
          if (first_error.empty()) first_error = "run " + std::to_string(index) + ": " + e.what();
          stop = true;
        }
      }
    };

    int jobs =
        options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
    jobs = std::max(
        1, std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(1, pending.size()))));
    // A thread that cannot start (EAGAIN under a process limit) leaves the batch to the
    // workers already running; with none, it is an error, never std::terminate.
    std::vector<std::thread> workers;
    std::string start_error;
    for (int j = 0; j < jobs && start_error.empty(); ++j) {
      try {
        workers.emplace_back(worker);
      } catch (const std::exception& e) {
        start_error = e.what();
      }
    }
    for (std::thread& t : workers) t.join();
    outcome.workers = static_cast<int>(workers.size());
    if (workers.empty()) throw std::runtime_error("cannot start a worker thread: " + start_error);
    if (!start_error.empty())
      outcome.warning = "started " + std::to_string(workers.size()) + " of " +
                        std::to_string(jobs) + " worker threads (" + start_error +
                        "); the batch ran on those";
    if (!first_error.empty())
      throw std::runtime_error(first_error + " (rows written so far are kept; --resume continues)");
  }

  std::sort(outcome.rows.begin(), outcome.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  // Once complete, the file is rewritten in index order: the same batch gives the same file.
  if (static_cast<long>(outcome.rows.size()) == outcome.shard_runs)
    write_file_atomic(results_path, results_csv_text(outcome.rows));
  outcome.summary = batch_summary(outcome.rows, manifest, outcome.shard_runs);
  write_file_atomic(join_path(options.out_dir, "summary.json"), detail::dump_json(outcome.summary));
  outcome.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return outcome;
}

std::function<RunInput(long index)> generated_runs(const GeneratorRequest& base,
                                                   const ScenarioOverrides& overrides,
                                                   std::uint64_t seed,
                                                   const std::string& error_prefix) {
  return [base, overrides, seed, error_prefix](long index) {
    GeneratorRequest request = base;
    request.seed = seed + static_cast<std::uint64_t>(index);
    RunInput input;
    input.seed = request.seed;
    input.scenario_id = request.kind + "-s" + std::to_string(request.seed);
    GeneratorResult generated = generate_scenario(request);
    if (!generated.ok()) {
      input.error = error_prefix + generated.error;
      return input;
    }
    if (auto error = apply_scenario_overrides(*generated.scenario, overrides)) {
      input.error = *error;
      return input;
    }
    input.scenario_id = generated.scenario->name;
    input.scenario = std::move(generated.scenario);
    return input;
  };
}

}  // namespace fleetbed::sim
