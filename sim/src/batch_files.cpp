// batch.json (the manifests of generator and file batches, its reader), the JSON text of
// the batch files and the folder lock.
#include "batch_files.h"

#include "fleetbed/record/files.h"
#include "fleetbed/sim/batch.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fleetbed::sim {
namespace {

/// The planner settings of the command line.
nlohmann::json overrides_json(const ScenarioOverrides& o) {
  return nlohmann::json{{"preset", o.preset},
                        {"algorithm", o.planner},
                        {"interference", o.interference},
                        {"max_iterations", o.max_iterations},
                        {"sets", o.sets}};
}

}  // namespace

nlohmann::json generator_batch_manifest(const ScenarioOverrides& overrides,
                                        const GeneratorRequest& base, std::uint64_t seed,
                                        long count) {
  nlohmann::json manifest = overrides_json(overrides);
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& [key, value] : base.settings) settings.push_back({key, value});
  manifest["source"] = {{"generator", base.kind},
                        {"settings", settings},
                        {"vehicles", base.vehicles},
                        {"seed", seed},
                        {"count", count}};
  return manifest;
}

nlohmann::json files_batch_manifest(const ScenarioOverrides& overrides,
                                    const std::vector<std::string>& files, const std::string& plans,
                                    const ExternalPlanOptions& plan_options) {
  nlohmann::json manifest = overrides_json(overrides);
  manifest["source"] = {{"files", files}};
  if (!plans.empty())
    manifest["plans"] = {{"folder", plans},
                         {"step_time", plan_options.step_time},
                         {"retime", plan_options.retime.has_value()}};
  return manifest;
}

}  // namespace fleetbed::sim

namespace fleetbed::sim::detail {

std::optional<nlohmann::json> read_manifest(const std::string& dir) {
  const std::string path = join_path(dir, "batch.json");
  const auto text = read_file_if_exists(path);
  if (!text) return std::nullopt;
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    throw BatchInputError(path + ": not valid JSON: " + e.what());
  }
}

std::string dump_json(const nlohmann::json& j) { return j.dump(2) + "\n"; }

bool same_folder(const std::string& a, const std::string& b) {
  std::error_code error;
  return std::filesystem::equivalent(a, b, error) && !error;
}

FolderLock::FolderLock(const std::string& dir) {
  const std::string path = join_path(dir, "batch.lock");
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  int rc = 0;
  while ((rc = ::flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (rc != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw BatchInputError(dir + " is in use by another fleetbed batch or merge (" + path +
                            " is locked): wait for it to end, or choose another --out");
    throw std::runtime_error("cannot lock " + path + ": " + std::strerror(error));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace fleetbed::sim::detail
