#pragma once
// What the command-line tests share: running the fleetbed program of this build the way a
// user's shell does, and reading back what it printed.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fleetbed::test {

/// Which of the program's streams run_fleetbed() hands back; the other goes to /dev/null.
enum class Printed { stdout_and_stderr, stderr_only };

/// Runs BUILD/app/fleetbed with `args` (shell-quoted by the test itself) through /bin/sh.
/// With `log`, fills it with what the program printed on the streams `kept` names; without,
/// discards both. Returns the exit status, or 128 + the signal that ended the program
/// (134: an abort), as a shell reports it.
inline int run_fleetbed(const std::string& args, std::string* log = nullptr,
                        Printed kept = Printed::stdout_and_stderr) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("fleetbed_cli_log_" + std::to_string(::getpid()));
  const std::string to = log ? file.string() : "/dev/null";
  const std::string streams =
      kept == Printed::stderr_only && log ? " > /dev/null 2> '" + to + "'" : " > '" + to + "' 2>&1";
  const std::string program = std::string(FLEETBED_BINARY_DIR) + "/app/fleetbed";
  const int raw = std::system(("'" + program + "' " + args + streams).c_str());
  if (log) {
    std::stringstream s;
    s << std::ifstream(file).rdbuf();
    *log = s.str();
    std::filesystem::remove(file);
  }
  if (WIFSIGNALED(raw)) return 128 + WTERMSIG(raw);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace fleetbed::test
