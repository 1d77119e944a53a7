// `fleetbed plan`: not built yet.
#include "commands.h"

namespace fleetbed::app {

void add_plan_command(CLI::App&, CommandFn&) {}

}  // namespace fleetbed::app
