// `fleetbed import clcbs PATH`: convert CL-CBS benchmark instances into scenario files, one
// file or a whole folder, and say which instances are infeasible for exact footprints.
#include "commands.h"

#include "fleetbed/record/csv.h"
#include "fleetbed/record/files.h"
#include "fleetbed/scenario/import_clcbs.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

namespace fs = std::filesystem;

struct ImportOptions {
  std::string format;
  std::string path;
  std::string out;  ///< a file for one instance (empty: stdout), a folder for a folder
};

/// The scenario file of an import: a comment naming the instance and, for an infeasible one,
/// every conflict, then the resolved scenario.
std::string scenario_file(const ClcbsImport& import) {
  std::string text = "# imported from CL-CBS instance " + import.scenario.source + "\n";
  if (!import.valid()) {
    text += "# invalid instance: infeasible for an exact footprint\n";
    for (const std::string& why : import.infeasible) text += "#   " + why + "\n";
  }
  return text + scenario_to_yaml(import.scenario);
}

/// Imports one instance, adding the loader's own verdict to the footprint conflicts (so an
/// instance called valid also loads).
ClcbsImportResult import_instance(const std::string& path) {
  ClcbsImportResult result = import_clcbs_file(path);
  if (result.ok() && result.import->valid()) {
    if (const auto error = validate_scenario(result.import->scenario))
      result.import->infeasible.push_back(error->key + ": " + error->message);
  }
  return result;
}

int import_one(const ImportOptions& opt) {
  const ClcbsImportResult result = import_instance(opt.path);
  if (!result.ok()) {
    std::cerr << result.error->to_string() << '\n';
    return kExitBadInput;
  }
  const ClcbsImport& import = *result.import;
  if (opt.out.empty()) {
    std::cout << scenario_file(import);
  } else {
    write_file_atomic(opt.out, scenario_file(import));
    std::cerr << "wrote " << opt.out << " (" << import.scenario.vehicles.size() << " vehicles, "
              << import.scenario.world.obstacles.size() << " obstacles)\n";
  }
  for (const std::string& why : import.infeasible)
    std::cerr << opt.path << ": invalid instance: " << why << '\n';
  return kExitOk;
}

/// A folder: every *.yaml below it, read and checked before anything is written; the
/// scenarios mirror the instances' relative paths, and index.csv lists each with its verdict.
int import_folder(const ImportOptions& opt) {
  if (opt.out.empty()) {
    std::cerr << "command line: --out: a folder of instances needs an output folder\n";
    return kExitBadInput;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(opt.path))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << opt.path << ": no .yaml instance below this folder\n";
    return kExitBadInput;
  }
  std::vector<std::pair<fs::path, ClcbsImport>> imports;
  for (const fs::path& file : files) {
    ClcbsImportResult result = import_instance(file.string());
    if (!result.ok()) {
      std::cerr << result.error->to_string() << '\n';
      return kExitBadInput;
    }
    imports.emplace_back(fs::relative(file, opt.path), std::move(*result.import));
  }
  std::string index = "instance,scenario,vehicles,obstacles,valid,issues\n";
  std::size_t invalid = 0;
  for (const auto& [relative, import] : imports) {
    const fs::path target = fs::path(opt.out) / relative;
    fs::create_directories(target.parent_path());
    write_file_atomic(target.string(), scenario_file(import));
    std::string issues;
    for (const std::string& why : import.infeasible) issues += (issues.empty() ? "" : "; ") + why;
    index += csv_cell(import.scenario.source) + ',' + csv_cell(relative.string()) + ',' +
             std::to_string(import.scenario.vehicles.size()) + ',' +
             std::to_string(import.scenario.world.obstacles.size()) + ',' +
             (import.valid() ? "true" : "false") + ',' + csv_cell(issues) + '\n';
    if (!import.valid()) {
      ++invalid;
      std::cerr << import.scenario.source << ": invalid instance: " << issues << '\n';
    }
  }
  write_file_atomic((fs::path(opt.out) / "index.csv").string(), index);
  std::cerr << "imported " << imports.size() << " instances into " << opt.out << ", " << invalid
            << " invalid for an exact footprint (index.csv)\n";
  return kExitOk;
}

int run_import(const ImportOptions& opt) {
  if (opt.format != "clcbs") {
    std::cerr << "command line: import: unknown format '" << opt.format << "' (known: clcbs)\n";
    return kExitBadInput;
  }
  std::error_code ec;
  if (fs::is_directory(opt.path, ec)) return import_folder(opt);
  return import_one(opt);
}

}  // namespace

void add_import_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<ImportOptions>();
  CLI::App* sub = app.add_subcommand(
      "import", "convert benchmark instances (CL-CBS) into scenario files, one or a folder");
  sub->add_option("format", opt->format, "the benchmark's format: clcbs")->required();
  sub->add_option("path", opt->path, "an instance file, or a folder of them")->required();
  sub->add_option("--out,-o", opt->out,
                  "scenario file (default: stdout), or output folder for a folder of instances");
  sub->callback([opt, &selected] { selected = [opt] { return run_import(*opt); }; });
}

}  // namespace fleetbed::app
