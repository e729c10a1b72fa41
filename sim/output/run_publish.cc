#include <herdbench/sim/output/run_publish.h>

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/output_folder.h>

namespace herdbench {

namespace fs = std::filesystem;

namespace {

std::string Pid() {
  return std::to_string(static_cast<long>(::getpid()));
}

[[noreturn]] void Fail(const std::string& directory, const std::string& what) {
  throw OutputError("cannot replace the outputs in '" + directory +
                    "': " + what + ": " + std::strerror(errno));
}

int ExchangePaths(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
#else
  errno = ENOSYS;
  return -1;
#endif
}

/// Makes `name` in `dir` a symbolic link to `target`, replacing what was
/// there in one rename.
void PointLink(const fs::path& dir, const std::string& name,
               const std::string& target, const std::string& directory) {
  const fs::path temp =
      dir / ("." + std::string(name[0] == '.' ? name.substr(1) : name) +
             ".tmp." + Pid());
  ::unlink(temp.c_str());
  if (::symlink(target.c_str(), temp.c_str()) != 0)
    Fail(directory, "link " + name);
  if (::rename(temp.c_str(), (dir / name).c_str()) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    errno = saved;
    Fail(directory, "rename " + name);
  }
}

/// The run folder `dir/.herdbench-run` names now, or "".
std::string CurrentRunFolder(const fs::path& dir) {
  std::error_code ec;
  const fs::path target = fs::read_symlink(dir / kRunLink, ec);
  return ec ? "" : target.filename().string();
}

bool IsOurRunFolder(const std::string& name) {
  const std::string prefix = std::string(kRunLink) + ".";
  return name.size() > prefix.size() &&
         name.compare(0, prefix.size(), prefix) == 0 &&
         name.find('/') == std::string::npos;
}

/// Makes trajectory.csv and summary.json in `dir` links through the run
/// link. Earlier regular files are hard-linked (or copied) into a run folder
/// of their own that the run link names first, so a reader keeps seeing the
/// earlier pair while their names change. Returns that folder's name or "".
std::string LinkThePair(const fs::path& dir, const std::string& directory) {
  std::error_code ec;
  bool linked = true, regular = false;
  for (const char* file : {kTrajectoryFile, kSummaryFile}) {
    const fs::path p = dir / file;
    const fs::file_status st = fs::symlink_status(p, ec);
    if (fs::is_symlink(st) &&
        fs::read_symlink(p, ec) == fs::path(kRunLink) / file)
      continue;
    linked = false;
    regular = regular || fs::is_regular_file(st);
  }
  if (linked) return "";
  std::string earlier;
  if (regular) {
    earlier = NewRunFolderName();
    const fs::path folder = dir / earlier;
    if (::mkdir(folder.c_str(), 0777) != 0) Fail(directory, "mkdir " + earlier);
    for (const char* file : {kTrajectoryFile, kSummaryFile}) {
      const fs::path p = dir / file;
      if (!fs::is_regular_file(fs::symlink_status(p, ec))) continue;
      if (::link(p.c_str(), (folder / file).c_str()) != 0) {
        fs::copy_file(p, folder / file,
                      ec);  // a file system without hard links
        if (ec) {
          errno = ec.value();
          Fail(directory, std::string("keep the earlier ") + file);
        }
      }
    }
    PointLink(dir, kRunLink, earlier, directory);
  }
  for (const char* file : {kTrajectoryFile, kSummaryFile}) {
    PointLink(dir, file, (fs::path(kRunLink) / file).string(), directory);
  }
  return earlier;
}

/// The staged run folder, already inside `dir`, becomes the current run.
void PublishThroughLink(const fs::path& dir, const std::string& run,
                        const std::string& directory) {
  const std::string previous = CurrentRunFolder(dir);
  const std::string earlier = LinkThePair(dir, directory);
  PointLink(dir, kRunLink, run, directory);  // the one step
  std::error_code ec;
  for (const std::string& old : {previous, earlier}) {
    if (IsOurRunFolder(old) && old != run) fs::remove_all(dir / old, ec);
  }
}

}  // namespace

std::string NewRunFolderName() {
  static std::atomic<unsigned> counter{0};
  struct timespec now {};
  ::clock_gettime(CLOCK_REALTIME, &now);
  return std::string(kRunLink) + "." + Pid() + "-" +
         std::to_string(static_cast<long long>(now.tv_sec) * 1000000000LL +
                        now.tv_nsec) +
         std::to_string(counter++);
}

void PublishRun(std::string& staged, const fs::path& dir,
                const std::string& directory) {
  const fs::path temp(staged);
  std::error_code ec;
  if (temp.parent_path() != dir) {
    // Staged beside DIR, on the same file system.
    if (!fs::exists(fs::symlink_status(dir, ec))) {
      if (::rename(temp.c_str(), dir.c_str()) == 0) {
        staged.clear();
        return;
      }
      if (errno != EEXIST && errno != ENOTEMPTY) Fail(directory, "rename");
    }
    if (HoldsOnlyRunFiles(dir) && !IsMountPoint(dir)) {
      if (ExchangePaths(temp, dir) == 0) {
        fs::remove_all(temp, ec);  // now the earlier run's folder
        staged.clear();
        return;
      }
      if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
        const fs::path old = dir.parent_path() /
                             ("." + dir.filename().string() + ".old." + Pid());
        fs::remove_all(old, ec);
        if (::rename(dir.c_str(), old.c_str()) != 0) Fail(directory, "rename");
        if (::rename(temp.c_str(), dir.c_str()) != 0) {
          const int saved = errno;
          ::rename(old.c_str(), dir.c_str());
          errno = saved;
          Fail(directory, "rename");
        }
        fs::remove_all(old, ec);
        staged.clear();
        return;
      }
    }
    // Other files arrived, or DIR cannot be swapped: move the run inside.
    const fs::path inside = dir / NewRunFolderName();
    if (::rename(temp.c_str(), inside.c_str()) != 0)
      Fail(directory, "move the run into it");
    staged = inside.string();
  }
  PublishThroughLink(dir, fs::path(staged).filename().string(), directory);
  staged.clear();
}

}  // namespace herdbench
