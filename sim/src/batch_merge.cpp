// merge_batches(): the shards of one batch combined into one results.csv and summary.json.
#include "fleetbed/sim/batch.h"

#include "batch_files.h"

#include "fleetbed/record/files.h"

#include <algorithm>
#include <map>

namespace fleetbed::sim {

MergeOutcome merge_batches(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw BatchInputError("merge: no folders given");
  // Writing into an input would replace that shard's batch.json and break its --resume.
  for (const std::string& dir : dirs)
    if (detail::same_folder(dir, out_dir))
      throw BatchInputError("the output folder " + out_dir + " is one of the inputs (" + dir +
                            "): choose another --out");
  std::optional<nlohmann::json> common;  // the manifest without "shard"
  std::string common_dir;
  std::map<long, std::string> owner;  // run index -> folder it came from
  MergeOutcome outcome;
  for (const std::string& dir : dirs) {
    const auto manifest = detail::read_manifest(dir);
    if (!manifest) throw BatchInputError(dir + ": no batch.json (not a fleetbed batch folder)");
    const nlohmann::json shared = manifest_without_shard(*manifest);
    if (!common) {
      common = shared;
      common_dir = dir;
    } else if (shared != *common) {
      throw BatchInputError(dir + "/batch.json and " + common_dir +
                            "/batch.json describe different batches");
    }
    const ResultsFile file = read_results_csv(join_path(dir, "results.csv"));
    for (const RunRow& row : file.rows) {
      const auto [it, inserted] = owner.emplace(row.index, dir);
      if (!inserted)
        throw BatchInputError("run " + std::to_string(row.index) + " appears twice: in " +
                              it->second + " and " + dir);
      outcome.rows.push_back(row);
    }
  }
  std::sort(outcome.rows.begin(), outcome.rows.end(),
            [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
  outcome.expected_runs = common->value("runs", static_cast<long>(outcome.rows.size()));
  for (const RunRow& row : outcome.rows)
    if (row.index >= outcome.expected_runs)
      throw BatchInputError("run " + std::to_string(row.index) + " in " + owner[row.index] +
                            " lies outside the batch of " + std::to_string(outcome.expected_runs) +
                            " runs");
  outcome.missing = outcome.expected_runs - static_cast<long>(outcome.rows.size());

  nlohmann::json manifest = *common;
  manifest["shard"] = "1/1";
  manifest["merged_from"] = dirs;
  outcome.summary = batch_summary(outcome.rows, manifest, outcome.expected_runs);
  create_folders(out_dir);
  const detail::FolderLock lock(out_dir);
  write_file_atomic(join_path(out_dir, "results.csv"), results_csv_text(outcome.rows));
  write_file_atomic(join_path(out_dir, "batch.json"), detail::dump_json(manifest));
  write_file_atomic(join_path(out_dir, "summary.json"), detail::dump_json(outcome.summary));
  return outcome;
}

}  // namespace fleetbed::sim
