// `fleetbed generate`: not built yet.
#include "commands.h"

namespace fleetbed::app {

void add_generate_command(CLI::App&, CommandFn&) {}

}  // namespace fleetbed::app
