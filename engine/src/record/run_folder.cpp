// A run folder's writer and reader side by side (run_folder.h): the files in one order,
// each written by its writer and read by its reader (output.h, trace.h, report_json.cpp,
// the scenario writer and loader).
#include "fleetbed/record/run_folder.h"

#include "fleetbed/record/files.h"
#include "fleetbed/record/output.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <utility>

namespace fleetbed {

const char* const kIncompleteMarker = "INCOMPLETE";

namespace {

const char* const kScenarioFile = "scenario.yaml";
const char* const kPlanFile = "plan.csv";
const char* const kConvergenceFile = "convergence.csv";
const char* const kTraceFile = "trace.csv";
const char* const kReportFile = "report.json";

const char* const kMarkerText =
    "fleetbed is writing this run folder, or its writing was interrupted or failed (a full\n"
    "disk, a killed process): the other files here may be missing, partial or from an\n"
    "earlier run. A complete run removes this file after its last file.\n";

std::vector<std::string> vehicle_names(const Scenario& scenario) {
  std::vector<std::string> names;
  for (const VehicleSpec& v : scenario.vehicles) names.push_back(v.name);
  return names;
}

}  // namespace

const std::vector<std::string>& run_folder_file_names() {
  static const std::vector<std::string> names = {
      kIncompleteMarker, kScenarioFile, kPlanFile,  kConvergenceFile,  kTraceFile,
      kReportFile,       "video.mp4",   "plan.png", "convergence.png", "curvature.png"};
  return names;
}

void remove_stale_run_temporaries(const std::string& dir) {
  remove_stale_temporaries(dir, run_folder_file_names());
}

void write_run_folder(const std::string& dir, const RunRecord& record) {
  create_folders(dir);
  remove_stale_run_temporaries(dir);
  // First the marker, last its removal: in between, the folder says it is incomplete.
  const std::string marker = join_path(dir, kIncompleteMarker);
  write_file_atomic(marker, kMarkerText);
  write_file_atomic(join_path(dir, kScenarioFile), scenario_to_yaml(record.scenario));
  write_file_atomic(join_path(dir, kPlanFile), plan_csv(record.scenario, record.plan));
  write_file_atomic(join_path(dir, kConvergenceFile), convergence_csv(record.plan));
  if (record.execution)
    write_file_atomic(join_path(dir, kTraceFile),
                      trace_csv(record.trace, vehicle_names(record.scenario)));
  else  // an earlier run's trace does not belong to this plan
    remove_file_durably(join_path(dir, kTraceFile));
  write_file_atomic(join_path(dir, kReportFile), report_json(record));
  remove_file_durably(marker);
}

RunFolderRead read_run_folder(const std::string& dir) {
  RunFolderRead read;
  auto fail = [&read](std::string error) {
    read = RunFolderRead{};
    read.error = std::move(error);
    return std::move(read);
  };
  const std::string marker = join_path(dir, kIncompleteMarker);
  if (file_exists(marker))
    return fail(dir + " is an incomplete run folder: its writing was interrupted or failed (" +
                marker + " exists); run again");
  const std::string scenario_path = join_path(dir, kScenarioFile);
  const auto scenario_text = read_file_if_exists(scenario_path);
  if (!scenario_text) return fail(scenario_path + " not found (is " + dir + " a run folder?)");
  ScenarioLoad load = load_scenario_text(*scenario_text, scenario_path);
  if (!load.ok()) return fail(load.error->to_string());
  RunRecord& record = read.record;
  record.scenario = std::move(*load.scenario);

  // The rest is optional: a `fleetbed plan` folder has no trace, an old one no report.
  const std::string plan_path = join_path(dir, kPlanFile);
  if (const auto text = read_file_if_exists(plan_path)) {
    auto plan = parse_plan_csv(*text, plan_path);
    if (!plan.ok()) return fail(plan.error);
    record.plan.trajectories = std::move(plan.value);
  }
  const std::string convergence_path = join_path(dir, kConvergenceFile);
  if (const auto text = read_file_if_exists(convergence_path)) {
    auto history = parse_convergence_csv(*text, convergence_path);
    if (!history.ok()) return fail(history.error);
    record.plan.history = std::move(history.value);
  }
  const std::string trace_path = join_path(dir, kTraceFile);
  if (const auto text = read_file_if_exists(trace_path)) {
    auto trace = parse_trace_csv(*text, vehicle_names(record.scenario), trace_path);
    if (!trace.ok()) return fail(trace.error);
    record.trace = std::move(trace.value);
  }
  const std::string report_path = join_path(dir, kReportFile);
  if (const auto text = read_file_if_exists(report_path)) {
    const std::string error = parse_report_json(*text, record, report_path);
    if (!error.empty()) return fail(error);
  }
  return read;
}

}  // namespace fleetbed
