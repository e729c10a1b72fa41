#pragma once

// The output folder DIR of a run (`herdbench simulate --out DIR`): where it
// really is, whether a run can be written there, and what is left of runs
// that were killed. docs/failure_behaviour.md, "Output folder".

#include <filesystem>
#include <string>

namespace herdbench {

inline constexpr char kTrajectoryFile[] = "trajectory.csv";
inline constexpr char kSummaryFile[] = "summary.json";
/// The symbolic link inside DIR that names the current run's folder when DIR
/// cannot be swapped as a whole (see sim/output/run_publish.h).
inline constexpr char kRunLink[] = ".herdbench-run";

/// `directory` as an absolute path with every symbolic link followed (a
/// link to a missing folder gives that folder, so a run creates it there).
/// Throws OutputError for an empty path or a loop of links.
std::filesystem::path ResolveOutputFolder(const std::string& directory);
/// The same for a run's folder, which cannot be the root folder (the pair
/// is swapped with a sibling folder).
std::filesystem::path ResolveRunOutputFolder(const std::string& directory);

/// True when `dir` is the root of a mount (a volume, a bind mount, a tmpfs):
/// such a folder cannot be renamed or swapped.
bool IsMountPoint(const std::filesystem::path& dir);

/// True when `dir` holds nothing but regular trajectory.csv / summary.json
/// (and the short-lived probes of CheckRunOutputFolder).
bool HoldsOnlyRunFiles(const std::filesystem::path& dir);

/// Checks, before the run and without leaving anything behind, that a run's
/// outputs can be written to `directory`: the path is not empty, not a file,
/// the files of the pair are not folders, the folder (or, when it does not
/// exist yet, its nearest existing parent) accepts new entries, and the file
/// system the run is staged on has `needed_bytes` free. Throws OutputError
/// naming the folder and what is wrong.
void CheckRunOutputFolder(const std::string& directory, double needed_bytes);

/// Removes temporaries left by dead herdbench processes for `directory`:
/// sibling folders `.<name>.tmp.<pid>` / `.<name>.old.<pid>`, and inside it
/// the files `.trajectory.csv.tmp.<pid>`, `.summary.json.tmp.<pid>`,
/// `.probe.tmp.<pid>`, `.herdbench-run.tmp.<pid>` and the run folders
/// `.herdbench-run.<pid>-<n>` other than the one the run link names. Works
/// whether or not `directory` exists. Returns how many were removed.
int RemoveStaleTemporaries(const std::string& directory);

/// Free bytes on the file system that holds `directory` (or its nearest
/// existing parent); negative when unknown.
double FreeBytesFor(const std::string& directory);

/// An exclusive lock for the commit of a run into a folder: flock(2) on the
/// folder `parent` (which the commit never renames). Waits at most a
/// generous 300 s for another run's commit, then throws OutputError; where
/// the file system has no locks the commit goes on without one. Released
/// when destroyed or when the process dies.
class CommitLock {
 public:
  explicit CommitLock(const std::filesystem::path& parent,
                      const std::string& directory);
  ~CommitLock();
  CommitLock(const CommitLock&) = delete;
  CommitLock& operator=(const CommitLock&) = delete;

 private:
  int fd_ = -1;
};

/// Test hook (for deterministic tests of concurrent commits): when the
/// environment variable `name` holds a path, creates that file; when `wait`,
/// then waits until it is removed (at most 300 s).
void CommitTestHook(const char* name, bool wait);

}  // namespace herdbench
