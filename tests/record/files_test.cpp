// The file helpers (engine/src/record/files.cpp). write_file_atomic() and
// commit_file_atomic(): the file holds exactly what was written, no temporary file is ever
// left behind (after success or after a failure), a failure keeps the old file, and the
// error names the file; create_folders() and sync_parent_folder(); the readers and
// remove_stale_temporaries(). That the data reaches the disk (fsync) cannot be observed
// from a test without cutting the power; these tests cover everything around it.
#include "fleetbed/record/files.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fleetbed {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under the system's temporary folder, removed at the end of the test.
struct ScratchFolder {
  fs::path path;
  explicit ScratchFolder(const std::string& tag) {
    path =
        fs::temp_directory_path() / ("fleetbed_output_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::permissions(path, fs::perms::owner_all, ignored);
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The names in `folder`, sorted.
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Calls write_file_atomic() and returns the message of the runtime_error it must throw.
std::string failure_message(const std::string& path, const std::string& contents) {
  try {
    write_file_atomic(path, contents);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "write_file_atomic(" << path << ") did not throw";
  return {};
}

TEST(WriteFileAtomic, WritesTheContentsAndNothingElse) {
  ScratchFolder folder("write");
  const std::string contents =
      std::string("a\0b\n", 4) + std::string(1 << 20, 'x');  // binary, 1 MiB
  write_file_atomic(folder.file("out.bin"), contents);
  EXPECT_EQ(read_all(folder.file("out.bin")), contents);
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"out.bin"});
}

TEST(WriteFileAtomic, WritesAnEmptyFile) {
  ScratchFolder folder("empty");
  write_file_atomic(folder.file("empty.txt"), "");
  EXPECT_TRUE(fs::exists(folder.file("empty.txt")));
  EXPECT_EQ(fs::file_size(folder.file("empty.txt")), 0u);
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"empty.txt"});
}

TEST(WriteFileAtomic, ReplacesAnExistingFile) {
  ScratchFolder folder("replace");
  write_file_atomic(folder.file("report.json"), "a long first version\n");
  write_file_atomic(folder.file("report.json"), "short\n");
  EXPECT_EQ(read_all(folder.file("report.json")), "short\n");
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"report.json"});
}

TEST(WriteFileAtomic, BareFileNameGoesToTheWorkingFolder) {
  ScratchFolder folder("bare");
  const fs::path previous = fs::current_path();
  fs::current_path(folder.path);
  EXPECT_NO_THROW(write_file_atomic("bare.txt", "here\n"));
  fs::current_path(previous);
  EXPECT_EQ(read_all(folder.file("bare.txt")), "here\n");
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"bare.txt"});
}

TEST(WriteFileAtomic, MissingFolderIsAnErrorNamingTheFile) {
  ScratchFolder folder("missing");
  const std::string path = folder.file("no/such/folder/plan.csv");
  const std::string message = failure_message(path, "x");
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  EXPECT_TRUE(entries(folder.path).empty());
}

// The rename fails (the target is a folder that is not empty): the temporary file, already
// written and synced by then, must go.
TEST(WriteFileAtomic, FailedRenameRemovesTheTemporaryFile) {
  ScratchFolder folder("rename");
  fs::create_directories(folder.path / "trace.csv" / "inside");
  const std::string message = failure_message(folder.file("trace.csv"), "t,vehicle\n");
  EXPECT_NE(message.find(folder.file("trace.csv")), std::string::npos) << message;
  EXPECT_NE(message.find("renaming"), std::string::npos) << message;
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"trace.csv"});
  EXPECT_TRUE(fs::is_directory(folder.path / "trace.csv" / "inside"));
}

// A write that fails half-way (the file size limit stands in for a full disk; it holds for
// root too): the old file stays as it was and no temporary file remains.
TEST(WriteFileAtomic, FailedWriteKeepsTheOldFileAndRemovesTheTemporaryFile) {
  ScratchFolder folder("full");
  const std::string path = folder.file("results.csv");
  write_file_atomic(path, "old\n");

  rlimit previous_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &previous_limit), 0);
  rlimit small = previous_limit;
  small.rlim_cur = 4096;
  // Past the limit write() must fail with EFBIG instead of SIGXFSZ killing the test.
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = failure_message(path, std::string(64 * 1024, 'y'));
  ::setrlimit(RLIMIT_FSIZE, &previous_limit);
  std::signal(SIGXFSZ, previous_handler);

  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("writing"), std::string::npos) << message;
  EXPECT_EQ(read_all(path), "old\n");
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"results.csv"});
}

TEST(WriteFileAtomic, ReadOnlyFolderIsAnErrorAndLeavesNothing) {
  ScratchFolder folder("readonly");
  write_file_atomic(folder.file("summary.json"), "{}\n");
  fs::permissions(folder.path, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(folder.path.c_str(), W_OK) == 0)
    GTEST_SKIP() << "this user may write into a read-only folder (root)";
  const std::string message = failure_message(folder.file("summary.json"), "{\"new\": 1}\n");
  fs::permissions(folder.path, fs::perms::owner_all);
  EXPECT_NE(message.find(folder.file("summary.json")), std::string::npos) << message;
  EXPECT_EQ(read_all(folder.file("summary.json")), "{}\n");
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"summary.json"});
}

// Several threads replacing one file at once (as PNG workers or batch workers might): every
// write succeeds, the file ends up as one whole version, and no temporary file remains.
TEST(WriteFileAtomic, ConcurrentWritersOfOneFileLeaveOneWholeVersion) {
  ScratchFolder folder("concurrent");
  const std::string path = folder.file("batch.json");
  constexpr int kThreads = 4;
  constexpr int kWritesPerThread = 10;
  auto version = [](int thread) {
    return std::string(1000 * (thread + 1), static_cast<char>('a' + thread));
  };
  std::vector<std::thread> writers;
  std::vector<std::string> errors(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    writers.emplace_back([&, t] {
      try {
        for (int i = 0; i < kWritesPerThread; ++i) write_file_atomic(path, version(t));
      } catch (const std::exception& e) {
        errors[static_cast<size_t>(t)] = e.what();
      }
    });
  }
  for (std::thread& w : writers) w.join();
  for (const std::string& e : errors) EXPECT_EQ(e, "");
  const std::string final_contents = read_all(path);
  bool whole = false;
  for (int t = 0; t < kThreads; ++t) whole = whole || final_contents == version(t);
  EXPECT_TRUE(whole) << final_contents.size() << " bytes";
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"batch.json"});
}

// commit_file_atomic(): a file another program wrote (ffmpeg's video) moved into place.
std::string commit_failure_message(const std::string& temporary, const std::string& path) {
  try {
    commit_file_atomic(temporary, path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "commit_file_atomic(" << temporary << ", " << path << ") did not throw";
  return {};
}

void write_plain(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
}

TEST(CommitFileAtomic, MovesTheWholeFileIntoPlace) {
  ScratchFolder folder("commit");
  const std::string path = folder.file("video.mp4");
  write_file_atomic(path, "old video\n");
  const std::string tmp = temporary_path(path);
  const std::string contents = std::string(3 << 20, 'v') + "end";
  write_plain(tmp, contents);
  commit_file_atomic(tmp, path);
  EXPECT_EQ(read_all(path), contents);
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"video.mp4"});
}

TEST(CommitFileAtomic, MissingTemporaryFileKeepsTheOldFile) {
  ScratchFolder folder("commit_missing");
  const std::string path = folder.file("video.mp4");
  write_file_atomic(path, "old video\n");
  const std::string message = commit_failure_message(temporary_path(path), path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("opening"), std::string::npos) << message;
  EXPECT_EQ(read_all(path), "old video\n");
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"video.mp4"});
}

TEST(CommitFileAtomic, FailedRenameRemovesTheTemporaryFile) {
  ScratchFolder folder("commit_rename");
  fs::create_directories(folder.path / "video.mp4" / "inside");
  const std::string tmp = temporary_path(folder.file("video.mp4"));
  write_plain(tmp, "frames");
  const std::string message = commit_failure_message(tmp, folder.file("video.mp4"));
  EXPECT_NE(message.find("renaming"), std::string::npos) << message;
  EXPECT_EQ(entries(folder.path), std::vector<std::string>{"video.mp4"});
  EXPECT_TRUE(fs::is_directory(folder.path / "video.mp4" / "inside"));
}

TEST(TemporaryPath, FreshNameBesideTheFile) {
  const std::string a = temporary_path("runs/x/video.mp4");
  const std::string b = temporary_path("runs/x/video.mp4");
  EXPECT_NE(a, b);
  EXPECT_EQ(fs::path(a).parent_path(), fs::path("runs/x"));
  EXPECT_EQ(a.rfind("runs/x/video.mp4.tmp." + std::to_string(::getpid()) + ".", 0), 0u) << a;
}

TEST(SyncParentFolder, ExistingFoldersAndAMissingOne) {
  ScratchFolder folder("sync");
  EXPECT_NO_THROW(sync_parent_folder(folder.file("results.csv")));  // the file need not exist
  EXPECT_NO_THROW(sync_parent_folder("bare-name.csv"));             // the working folder
  const std::string missing = folder.file("gone/results.csv");
  try {
    sync_parent_folder(missing);
    ADD_FAILURE() << "a missing folder must be an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST(CreateFolders, CreatesParentsAndAcceptsExistingOnes) {
  ScratchFolder folder("mkdir");
  const std::string deep = folder.file("a/b/c");
  create_folders(deep);
  EXPECT_TRUE(fs::is_directory(deep));
  EXPECT_NO_THROW(create_folders(deep));
  EXPECT_NO_THROW(create_folders(deep + "/"));
  write_file_atomic(folder.file("a/file"), "x");
  try {
    create_folders(folder.file("a/file/d"));
    ADD_FAILURE() << "a file in the way must be an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(folder.file("a/file")), std::string::npos) << e.what();
  }
  try {
    create_folders(folder.file("a/file"));
    ADD_FAILURE() << "an existing file is not a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a folder"), std::string::npos) << e.what();
  }
}

TEST(JoinPath, OneSlashBetween) {
  EXPECT_EQ(join_path("out", "plan.csv"), "out/plan.csv");
  EXPECT_EQ(join_path("out/", "plan.csv"), "out/plan.csv");
  EXPECT_EQ(join_path("", "plan.csv"), "plan.csv");
  EXPECT_EQ(join_path("/", "plan.csv"), "/plan.csv");
}

TEST(ReadTextFile, WholeFileOrAnErrorNamingIt) {
  ScratchFolder folder("read");
  write_file_atomic(folder.file("a.txt"), std::string("one\0two\n", 8));
  EXPECT_EQ(read_text_file(folder.file("a.txt")), std::string("one\0two\n", 8));
  EXPECT_EQ(read_file_if_exists(folder.file("a.txt")), std::string("one\0two\n", 8));
  EXPECT_FALSE(read_file_if_exists(folder.file("missing.txt")).has_value());
  EXPECT_TRUE(file_exists(folder.file("a.txt")));
  EXPECT_FALSE(file_exists(folder.file("missing.txt")));
  EXPECT_FALSE(file_exists(folder.path.string()));  // a folder is not a file
  try {
    read_text_file(folder.file("missing.txt"));
    ADD_FAILURE() << "a missing file must be an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read " + folder.file("missing.txt")),
              std::string::npos)
        << e.what();
  }
}

// A process killed between creating its temporary and the rename (SIGKILL during a video)
// leaves NAME.tmp.PID.N behind; only those of the named files whose writer is gone go.
TEST(RemoveStaleTemporaries, RemovesOnlyTheDeadWritersTemporariesOfTheNamedFiles) {
  ScratchFolder folder("stale");
  // A process id no process has: the child below, once reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  const std::string dead = std::to_string(child), alive = std::to_string(::getpid());
  const std::vector<std::string> kept = {"video.mp4",  // the finished file itself
                                         "video.mp4.tmp." + alive + ".3",  // a live writer's
                                         "notes.txt.tmp." + dead + ".0",   // not a named file
                                         "video.mp4.tmp." + dead,          // not a temporary name
                                         "video.mp4.tmp." + dead + ".x",
                                         "video.mp4.tmp.." + dead,
                                         "video.mp4.old"};
  for (const std::string& name : kept) write_file_atomic(folder.file(name), "keep");
  write_file_atomic(folder.file("video.mp4.tmp." + dead + ".0"), "stale");
  write_file_atomic(folder.file("report.json.tmp." + dead + ".12"), "stale");
  const auto removed = remove_stale_temporaries(folder.path.string(), {"report.json", "video.mp4"});
  EXPECT_EQ(removed.size(), 2u);
  std::vector<std::string> expected = kept;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(entries(folder.path), expected);
  EXPECT_TRUE(remove_stale_temporaries(folder.file("missing"), {"video.mp4"}).empty());
}

TEST(RemoveFileDurably, RemovesAndAcceptsAMissingFile) {
  ScratchFolder folder("remove");
  write_file_atomic(folder.file("INCOMPLETE"), "x");
  remove_file_durably(folder.file("INCOMPLETE"));
  EXPECT_TRUE(entries(folder.path).empty());
  EXPECT_NO_THROW(remove_file_durably(folder.file("INCOMPLETE")));
}

}  // namespace
}  // namespace fleetbed
