#include "batch_files.h"

#include "fleetbed/record/files.h"
#include "fleetbed/sim/batch.h"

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

}  // namespace fleetbed::sim::detail
