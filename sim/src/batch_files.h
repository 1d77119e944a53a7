#pragma once
// File helpers of the batch runner and merge: folders, whole-file reads, batch.json, the
// folder lock.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fleetbed::sim::detail {

/// Creates `dir` and its parents if missing, each new folder synced into its parent
/// (create_folders). Throws std::runtime_error on failure.
void make_directories(const std::string& dir);

/// Joins a folder and a file name.
std::string join_path(const std::string& dir, const std::string& file);

/// The file's contents, or nullopt if it does not exist. Throws on a read error.
std::optional<std::string> read_text_file(const std::string& path);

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
