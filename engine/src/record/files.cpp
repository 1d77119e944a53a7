#include "fleetbed/record/files.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fleetbed {

namespace {

/// Closes a file descriptor on every path out of write_file_atomic().
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  /// Closes now and reports close()'s result: NFS and some disks report a failed write here.
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

/// Writes all `size` bytes, through short writes and signals. False with errno set on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The folder that holds `path`, to fsync after the rename: "." for a bare file name.
std::string parent_folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

/// A failure before the rename: removes the temporary file, so `path` keeps its old content.
[[noreturn]] void fail_before_rename(const std::string& path, const std::string& tmp,
                                     const char* step, int error) {
  ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write " + path + " (" + step + " " + tmp +
                           "): " + std::strerror(error));
}

/// Renames the synced temporary file into place, then makes the rename durable.
void rename_durably(const std::string& tmp, const std::string& path) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail_before_rename(path, tmp, "renaming", errno);
  // The rename itself is durable only once the folder's entry is on disk. `path` is complete
  // by now, so a failure here leaves it in place and only reports that it may not survive a
  // crash.
  sync_parent_folder(path);
}

}  // namespace

std::string temporary_path(const std::string& path) {
  // Unique within this process too: two threads writing the same file must not share one
  // temporary file.
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void sync_parent_folder(const std::string& path) {
  const std::string folder = parent_folder(path);
  auto fail = [&](int error) {
    throw std::runtime_error("cannot sync the folder " + folder + " holding " + path + ": " +
                             std::strerror(error));
  };
  FileDescriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() < 0) {
    if (errno == EACCES) return;
    fail(errno);
  }
  if (::fsync(dir.get()) != 0 && errno != EINVAL) fail(errno);
}

void create_folders(const std::string& dir) {
  if (dir.empty()) return;
  for (std::size_t i = 1; i <= dir.size(); ++i) {
    if (i != dir.size() && dir[i] != '/') continue;
    const std::string partial = dir.substr(0, i);
    if (::mkdir(partial.c_str(), 0755) == 0) {
      sync_parent_folder(partial);
    } else if (errno != EEXIST) {
      throw std::runtime_error("cannot create folder " + partial + ": " + std::strerror(errno));
    }
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error(dir + " is not a folder");
}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string tmp = temporary_path(path);
  auto fail = [&](const char* step, int error) { fail_before_rename(path, tmp, step, error); };
  {
    FileDescriptor file(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
    if (file.get() < 0) fail("creating", errno);
    if (!write_all(file.get(), contents.data(), contents.size())) fail("writing", errno);
    // The data must be on disk before the name points at it: otherwise a power cut after the
    // rename can leave `path` empty or short.
    if (::fsync(file.get()) != 0) fail("syncing", errno);
    if (!file.close()) fail("closing", errno);
  }
  rename_durably(tmp, path);
}

void commit_file_atomic(const std::string& temporary, const std::string& path) {
  auto fail = [&](const char* step, int error) {
    fail_before_rename(path, temporary, step, error);
  };
  {
    // fsync() through a read-only descriptor flushes the file's data like any other: what
    // matters is the file, not how it was opened.
    FileDescriptor file(::open(temporary.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) fail("opening", errno);
    if (::fsync(file.get()) != 0) fail("syncing", errno);
    if (!file.close()) fail("closing", errno);
  }
  rename_durably(temporary, path);
}

std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::optional<std::string> read_file_if_exists(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return std::nullopt;
    throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + path + ": read error");
  return buffer.str();
}

std::string read_text_file(const std::string& path) {
  auto contents = read_file_if_exists(path);
  if (!contents) throw std::runtime_error("cannot read " + path + ": " + std::strerror(ENOENT));
  return std::move(*contents);
}

void remove_file_durably(const std::string& path) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return;
    throw std::runtime_error("cannot remove " + path + ": " + std::strerror(errno));
  }
  sync_parent_folder(path);
}

namespace {

/// The writer's process id of a temporary_path() name of `name` ("NAME.tmp.PID.COUNTER"),
/// or -1 when `entry` is not one.
long temporary_writer(const std::string& entry, const std::string& name) {
  const std::string prefix = name + ".tmp.";
  if (entry.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string rest = entry.substr(prefix.size());
  const auto dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size()) return -1;
  if (rest.find_first_not_of("0123456789") != dot) return -1;
  if (rest.find_first_not_of("0123456789", dot + 1) != std::string::npos) return -1;
  if (dot > 9) return -1;  // longer than any process id
  return std::stol(rest.substr(0, dot));
}

/// True unless the process `pid` surely does not exist (kill() says ESRCH). EPERM is a live
/// process of another user.
bool process_may_exist(long pid) {
  if (pid <= 0) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

}  // namespace

std::vector<std::string> remove_stale_temporaries(const std::string& dir,
                                                  const std::vector<std::string>& names) {
  std::vector<std::string> removed;
  DIR* folder = ::opendir(dir.empty() ? "." : dir.c_str());
  if (folder == nullptr) {
    if (errno == ENOENT) return removed;
    throw std::runtime_error("cannot list the folder " + dir + ": " + std::strerror(errno));
  }
  std::vector<std::string> stale;
  while (const dirent* entry = ::readdir(folder)) {
    const std::string file = entry->d_name;
    for (const std::string& name : names) {
      const long pid = temporary_writer(file, name);
      if (pid > 0 && !process_may_exist(pid)) stale.push_back(file);
    }
  }
  ::closedir(folder);
  for (const std::string& file : stale) {
    const std::string path = join_path(dir, file);
    if (::unlink(path.c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error("cannot remove the stale temporary " + path + ": " +
                               std::strerror(errno));
    removed.push_back(file);
  }
  if (!removed.empty()) sync_parent_folder(join_path(dir, removed.front()));
  return removed;
}

}  // namespace fleetbed
