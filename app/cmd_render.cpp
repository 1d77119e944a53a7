// `fleetbed render`: not built yet.
#include "commands.h"

namespace fleetbed::app {

void add_render_command(CLI::App&, CommandFn&) {}

}  // namespace fleetbed::app
