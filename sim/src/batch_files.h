#pragma once
// batch.json of the batch runner and merge (its reader and the JSON text of the batch
// files) and the folder lock; paths, reads and writes are fleetbed/record/files.h.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fleetbed::sim::detail {

/// batch.json of a folder, or nullopt if there is none. Throws BatchInputError if it is
/// not valid JSON.
std::optional<nlohmann::json> read_manifest(const std::string& dir);

/// The text written to batch.json and summary.json: indented, with a final newline.
std::string dump_json(const nlohmann::json& j);

/// True if `a` and `b` name the same existing folder (through symlinks, "./", a trailing
/// slash); false if either does not exist.
bool same_folder(const std::string& a, const std::string& b);

/// An exclusive flock() on DIR/batch.lock (created if missing, left in place), held while
/// the object lives. The kernel releases it when the process ends however it ends, so a
/// killed batch never leaves a stale lock. Throws BatchInputError if another batch or
/// merge holds it, std::runtime_error if the file cannot be opened.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace fleetbed::sim::detail
