// `fleetbed batch`: not built yet.
#include "commands.h"

namespace fleetbed::app {

void add_batch_command(CLI::App&, CommandFn&) {}

void add_merge_command(CLI::App&, CommandFn&) {}

}  // namespace fleetbed::app
