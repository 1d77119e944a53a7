#pragma once
// batch.json of the batch runner and merge: its reader and the JSON text of the batch files
// (paths, reads and writes are fleetbed/record/files.h).

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fleetbed::sim::detail {

/// batch.json of a folder, or nullopt if there is none. Throws BatchInputError if it is
/// not valid JSON.
std::optional<nlohmann::json> read_manifest(const std::string& dir);

/// The text written to batch.json and summary.json: indented, with a final newline.
std::string dump_json(const nlohmann::json& j);

}  // namespace fleetbed::sim::detail
