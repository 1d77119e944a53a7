#pragma once
/// \file files.h
/// The file helpers of every room that writes or reads files (run folders, batches,
/// renders): paths, whole-file reads, durable atomic writes, folders and the clean-up of
/// temporaries a killed process left behind. One error convention: a failure throws
/// std::runtime_error whose message names the path and the reason; a file that is absent
/// where absence is expected is not a failure (read_file_if_exists()).

#include <optional>
#include <string>
#include <vector>

namespace fleetbed {

/// Joins a folder and a file name with one '/'; an empty folder gives the name alone.
std::string join_path(const std::string& dir, const std::string& name);

/// True if `path` names a regular file (following symbolic links).
bool file_exists(const std::string& path);

/// The whole contents of the file at `path`. Throws std::runtime_error ("cannot read PATH:
/// reason") when it cannot be read, a missing file included.
std::string read_text_file(const std::string& path);

/// The whole contents of the file at `path`, or nullopt when there is no such file. Throws
/// std::runtime_error ("cannot read PATH: reason") for any other failure.
std::optional<std::string> read_file_if_exists(const std::string& path);

/// Writes `contents` to `path` atomically and durably: a temporary file in the same folder
/// is written and fsync()ed, renamed to `path`, then the folder is fsync()ed. Readers see
/// either the old file or the whole new one, also after a crash or a power cut. Safe to call
/// from several threads, also for the same path. Throws std::runtime_error naming `path` on
/// failure; a failure before the rename removes the temporary file and leaves `path` as it
/// was. Costs two fsync() calls: a few milliseconds on a disk.
void write_file_atomic(const std::string& path, const std::string& contents);

/// A fresh temporary name beside `path` (same folder, so a rename stays atomic), unique
/// within this process and across processes: `path.tmp.PID.COUNTER`. For a file another
/// program writes (ffmpeg's video) before commit_file_atomic().
std::string temporary_path(const std::string& path);

/// Makes the finished file `temporary` the file `path`, atomically and durably, like the
/// end of write_file_atomic(): fsync()s its data, renames it to `path` (both in the same
/// folder), then fsync()s the folder. Throws std::runtime_error naming `path` on failure; a
/// failure before the rename removes `temporary` and leaves `path` as it was, a failure of
/// the folder sync leaves the complete `path` in place.
void commit_file_atomic(const std::string& temporary, const std::string& path);

/// Removes the file `path` durably (unlink, then sync_parent_folder()). A missing file is
/// fine. Throws std::runtime_error naming `path` otherwise.
void remove_file_durably(const std::string& path);

/// Removes the temporaries (temporary_path() names, `NAME.tmp.PID.COUNTER`) of the files
/// `names` in `dir` whose writing process no longer exists: what a process killed with
/// SIGKILL, or by a power cut, leaves behind forever otherwise. Temporaries of a live
/// process (this one included) and every other file are kept, so two writers of one folder
/// never remove each other's work. Returns the names removed. A missing folder has none.
/// Throws std::runtime_error naming the folder or file that could not be listed or removed.
std::vector<std::string> remove_stale_temporaries(const std::string& dir,
                                                  const std::vector<std::string>& names);

/// fsync()s the folder holding `path`, so that the file's name (a creation, a rename)
/// survives a crash, not only its data. A folder that may not be opened for reading
/// (EACCES) or whose file system cannot sync folders (EINVAL) is skipped: there is no way
/// to do better. Throws std::runtime_error naming `path` otherwise.
void sync_parent_folder(const std::string& path);

/// Creates the folder `dir` and any missing parents (like `mkdir -p`, mode 0755), each new
/// folder synced into its parent (sync_parent_folder), so that files written durably inside
/// do not vanish with their folder in a crash. An existing folder is fine; "" is nothing to
/// do. Throws std::runtime_error naming the folder that could not be created, or `dir` when
/// it exists but is not a folder.
void create_folders(const std::string& dir);

}  // namespace fleetbed
