// `fleetbed generate KIND`: write a seeded scenario file (antipodal, intersection,
// random, terminal); docs/batch.md lists every generator's keys.
#include "cli_checks.h"
#include "commands.h"

#include "fleetbed/record/files.h"
#include "fleetbed/scenario/generators.h"
#include "fleetbed/scenario/scenario_loader.h"

#include <iostream>
#include <memory>

namespace fleetbed::app {
namespace {

struct GenerateOptions {
  std::string kind;
  std::uint64_t seed = 0;
  int vehicles = -1;
  std::vector<std::string> sets;
  std::string out;  ///< empty: stdout
};

std::string keys_help() {
  std::string text = "generator keys for --set (key: default, meaning):\n";
  for (const std::string& kind : generator_names()) {
    text += "  " + kind + " (default " + std::to_string(generator_default_vehicles(kind)) +
            " vehicles): " + generator_description(kind) + "\n";
    for (const GeneratorKey& k : generator_keys(kind))
      text += "    " + k.key + ": " + k.default_value + ", " + k.doc + "\n";
  }
  return text;
}

int run_generate(const GenerateOptions& opt) {
  GeneratorRequest request;
  request.kind = opt.kind;
  request.seed = opt.seed;
  request.vehicles = opt.vehicles;
  for (const std::string& assignment : opt.sets) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "command line: --set: '" << assignment << "' is not key=value\n";
      return kExitBadInput;
    }
    request.settings.emplace_back(assignment.substr(0, eq), assignment.substr(eq + 1));
  }
  const GeneratorResult result = generate_scenario(request);
  if (!result.ok()) {
    std::cerr << "command line: " << result.error << '\n';
    return kExitBadInput;
  }
  const std::string yaml =
      generator_file_comment(request, *result.scenario) + scenario_to_yaml(*result.scenario);
  if (opt.out.empty()) {
    std::cout << yaml;
  } else {
    write_file_atomic(opt.out, yaml);
    std::cerr << "wrote " << opt.out << " (" << result.scenario->name << ", "
              << result.scenario->vehicles.size() << " vehicles)\n";
  }
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, CommandFn& selected) {
  auto opt = std::make_shared<GenerateOptions>();
  CLI::App* sub = app.add_subcommand(
      "generate", "write a seeded scenario file: antipodal, intersection, random or terminal");
  sub->add_option("kind", opt->kind, "generator: antipodal, intersection, random or terminal")
      ->required();
  sub->add_option("--seed", opt->seed, "random seed; the same seed gives the same file")
      ->check(seed_number())
      ->capture_default_str();
  sub->add_option("--vehicles,-n", opt->vehicles, "number of vehicles (default: the generator's)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--set", opt->sets, "generator parameter key=value (repeatable; see below)");
  sub->add_option("--out,-o", opt->out, "output file (default: stdout)");
  sub->footer(keys_help());
  sub->callback([opt, &selected] { selected = [opt] { return run_generate(*opt); }; });
}

}  // namespace fleetbed::app
