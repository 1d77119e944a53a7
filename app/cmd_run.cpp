// `fleetbed run`: not built yet.
#include "commands.h"

namespace fleetbed::app {

void add_run_command(CLI::App&, CommandFn&) {}

}  // namespace fleetbed::app
