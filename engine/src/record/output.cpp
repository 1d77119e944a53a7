#include "fleetbed/record/output.h"

#include "fleetbed/record/csv.h"

#include <atomic>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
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
[[noreturn]] void fail_before_rename(const std::string& path, const std::string& tmp, const char* step, int error) {
  ::unlink(tmp.c_str());
  throw std::runtime_error("cannot write " + path + " (" + step + " " + tmp + "): " + std::strerror(error));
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
    throw std::runtime_error("cannot sync the folder " + folder + " holding " + path + ": " + std::strerror(error));
  };
  FileDescriptor dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir.get() < 0) {
    if (errno == EACCES) return;
    fail(errno);
  }
  if (::fsync(dir.get()) != 0 && errno != EINVAL) fail(errno);
}

void create_folders(const std::string& dir) {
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
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) throw std::runtime_error(dir + " is not a folder");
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
  auto fail = [&](const char* step, int error) { fail_before_rename(path, temporary, step, error); };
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

namespace {

// "%.17g" of `value` into buf (at least 32 chars); returns the end. std::to_chars with a
// precision is specified as printf in the C locale, and is several times faster (about 70
// against 370 ns a number here); infinities and NaNs keep printf's spelling.
char* write_double(char* buf, double value) {
  if (!std::isfinite(value)) return buf + std::snprintf(buf, 32, "%.17g", value);
  return std::to_chars(buf, buf + 32, value, std::chars_format::general, 17).ptr;
}

}  // namespace

std::string format_double(double value) {
  char buf[32];
  return std::string(buf, write_double(buf, value));
}

void append_double(std::string& out, double value) {
  char buf[32];
  out.append(buf, write_double(buf, value));
}

std::string format_shortest(double value) {
  char buf[40];
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

std::string plan_csv(const Scenario& scenario, const PlanResult& plan) {
  std::ostringstream out;
  out << "vehicle,k,t,x,y,heading,curvature\n";
  for (size_t r = 0; r < plan.trajectories.size(); ++r) {
    const Trajectory& tr = plan.trajectories[r];
    const VehicleSpec& v = scenario.vehicles[r];
    const auto headings = waypoint_headings(tr, v.start.heading, v.goal.heading);
    const auto curvatures = waypoint_curvatures(tr);
    const std::string vehicle = csv_cell(tr.vehicle);
    for (size_t k = 0; k < tr.points.size(); ++k) {
      out << vehicle << ',' << k << ',' << format_double(tr.dt * static_cast<double>(k)) << ','
          << format_double(tr.points[k].x()) << ',' << format_double(tr.points[k].y()) << ','
          << format_double(headings[k]) << ',' << format_double(curvatures[k]) << '\n';
    }
  }
  return out.str();
}

std::string convergence_csv(const PlanResult& plan) {
  std::ostringstream out;
  out << "iteration,grad_norm,cost_total,cost_smooth,cost_obstacle,cost_interference,cost_curvature,cost_speed\n";
  for (const IterationRecord& r : plan.history) {
    out << r.iteration << ',' << format_double(r.grad_norm) << ',' << format_double(r.cost_total) << ','
        << format_double(r.cost_smooth) << ',' << format_double(r.cost_obstacle) << ','
        << format_double(r.cost_interference) << ',' << format_double(r.cost_curvature) << ','
        << format_double(r.cost_speed) << '\n';
  }
  return out.str();
}

}  // namespace fleetbed
