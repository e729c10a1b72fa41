#include <herdbench/sim/output/output_folder.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <system_error>
#include <thread>

#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/stale_temporaries.h>

namespace herdbench {

namespace fs = std::filesystem;

namespace {

std::string Pid() {
  return std::to_string(static_cast<long>(::getpid()));
}

/// The nearest existing ancestor of `p` (itself when it exists).
fs::path NearestExisting(fs::path p) {
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.root_path())
    p = p.parent_path();
  return p;
}

[[noreturn]] void Refuse(const std::string& directory,
                         const std::string& what) {
  throw OutputError("output folder '" + directory + "': " + what);
}

}  // namespace

fs::path ResolveOutputFolder(const std::string& directory) {
  if (directory.empty()) {
    throw OutputError("--out: expected an output folder, got an empty value");
  }
  // Walk the path one part at a time, replacing each symbolic link by its
  // target (as realpath does, but a missing tail is kept as it is).
  const fs::path start = fs::absolute(fs::path(directory));
  const fs::path start_parts = start.relative_path();
  std::deque<fs::path> rest(start_parts.begin(), start_parts.end());
  fs::path done = start.root_path();
  int links = 0;
  while (!rest.empty()) {
    const fs::path part = rest.front();
    rest.pop_front();
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      done = done.parent_path();
      continue;
    }
    const fs::path next = done / part;
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(next, ec))) {
      done = next;
      continue;
    }
    if (++links > 40) Refuse(directory, "too many levels of symbolic links");
    const fs::path target = fs::read_symlink(next, ec);
    if (ec)
      Refuse(directory,
             "cannot read the link '" + next.string() + "': " + ec.message());
    const fs::path base = target.is_absolute() ? target : done / target;
    const fs::path base_parts = base.relative_path();
    std::deque<fs::path> parts(base_parts.begin(), base_parts.end());
    parts.insert(parts.end(), rest.begin(), rest.end());
    rest.swap(parts);
    done = base.root_path();
  }
  return done;
}

fs::path ResolveRunOutputFolder(const std::string& directory) {
  fs::path dir = ResolveOutputFolder(directory);
  if (!dir.has_relative_path()) {
    Refuse(directory, "cannot write a run's outputs into the root folder");
  }
  return dir;
}

bool IsMountPoint(const fs::path& dir) {
#ifdef STATX_ATTR_MOUNT_ROOT
  struct statx info {};
  if (::statx(AT_FDCWD, dir.c_str(), 0, STATX_BASIC_STATS, &info) == 0 &&
      (info.stx_attributes_mask & STATX_ATTR_MOUNT_ROOT) != 0) {
    return (info.stx_attributes & STATX_ATTR_MOUNT_ROOT) != 0;
  }
#endif
  struct stat self {
  }, parent{};
  if (::stat(dir.c_str(), &self) != 0 ||
      ::stat((dir / "..").c_str(), &parent) != 0)
    return false;
  return self.st_dev != parent.st_dev || self.st_ino == parent.st_ino;
}

bool HoldsOnlyRunFiles(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".probe.tmp.", 0) == 0) continue;  // another run's probe
    if (name != kTrajectoryFile && name != kSummaryFile) return false;
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) return false;
  }
  return !ec;
}

void CheckRunOutputFolder(const std::string& directory, double needed_bytes) {
  const fs::path dir = ResolveRunOutputFolder(directory);
  std::error_code ec;
  const fs::path existing = NearestExisting(dir);
  if (!fs::is_directory(existing, ec)) {
    Refuse(directory, existing == dir
                          ? "exists and is not a folder"
                          : "'" + existing.string() + "' is not a folder");
  }
  if (existing == dir) {
    for (const char* file : {kTrajectoryFile, kSummaryFile}) {
      if (fs::is_directory(fs::symlink_status(dir / file, ec))) {
        Refuse(directory, std::string("'") + file + "' in it is a folder");
      }
    }
  }
  // Prove that the folder takes new entries: a probe made and removed.
  const fs::path probe = existing / (".probe.tmp." + Pid());
  if (::mkdir(probe.c_str(), 0700) != 0) {
    const std::string reason = std::strerror(errno);
    Refuse(directory, existing == dir ? "cannot create files in it: " + reason
                                      : "cannot create it in '" +
                                            existing.string() + "': " + reason);
  }
  ::rmdir(probe.c_str());
  const double available = FreeBytesFor(dir.string());
  if (available >= 0 && needed_bytes > available) {
    char message[256];
    std::snprintf(
        message, sizeof message,
        "the trajectory needs up to %.3g MB, only %.3g MB are free there; "
        "shorten the run or raise T",
        needed_bytes / 1e6, available / 1e6);
    Refuse(directory, message);
  }
}

int RemoveStaleTemporaries(const std::string& directory) {
  fs::path dir;
  try {
    dir = ResolveRunOutputFolder(directory);
  } catch (const OutputError&) {
    return 0;
  }
  const std::string name = dir.filename().string();
  int removed = RemoveDeadTemporaries(
      dir.parent_path().string(), {"." + name + ".tmp.", "." + name + ".old."});
  removed += RemoveDeadTemporaries(
      dir.string(), {".trajectory.csv.tmp.", ".summary.json.tmp.",
                     ".probe.tmp.", std::string(kRunLink) + ".tmp."});
  std::error_code ec;
  const std::string current =
      fs::read_symlink(dir / kRunLink, ec).filename().string();
  removed += RemoveDeadTemporaries(dir.string(), {std::string(kRunLink) + "."},
                                   '-', current);
  return removed;
}

double FreeBytesFor(const std::string& directory) {
  const fs::path p = NearestExisting(fs::absolute(fs::path(directory)));
  struct statvfs info {};
  if (::statvfs(p.c_str(), &info) != 0) return -1;
  return static_cast<double>(info.f_bavail) *
         static_cast<double>(info.f_frsize);
}

CommitLock::CommitLock(const fs::path& parent, const std::string& directory) {
  fd_ = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) return;  // an unreadable parent: no lock to take
  const auto start = std::chrono::steady_clock::now();
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK &&
        errno != EINTR) {  // no locks on this file system
      ::close(fd_);
      fd_ = -1;
      return;
    }
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(300)) {
      ::close(fd_);
      fd_ = -1;
      Refuse(directory,
             "another run has been committing into it for 300 s; this run is "
             "not written");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

CommitLock::~CommitLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the only descriptor releases the lock
}

void CommitTestHook(const char* name, bool wait) {
  const char* path = std::getenv(name);
  if (path == nullptr || *path == '\0') return;
  if (std::FILE* f = std::fopen(path, "w")) std::fclose(f);
  if (!wait) return;
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  while (fs::exists(path, ec) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(300)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace herdbench
