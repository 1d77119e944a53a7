// fleetbed: plan, execute, measure and render fleets of car-like vehicles.
#include "commands.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"fleetbed: multi-vehicle CHOMP planning executed in Box2D, measured and rendered"};
  app.require_subcommand(1);
  fleetbed::app::CommandFn selected;
  fleetbed::app::add_plan_command(app, selected);
  fleetbed::app::add_run_command(app, selected);
  fleetbed::app::add_render_command(app, selected);
  fleetbed::app::add_generate_command(app, selected);
  fleetbed::app::add_import_command(app, selected);
  fleetbed::app::add_check_command(app, selected);
  fleetbed::app::add_batch_command(app, selected);
  fleetbed::app::add_merge_command(app, selected);
  fleetbed::app::add_keys_command(app, selected);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : fleetbed::app::kExitBadInput;
  }
  try {
    return selected ? selected() : fleetbed::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "fleetbed: " << e.what() << '\n';
    return fleetbed::app::kExitFailure;
  }
}
