#pragma once

// Publishing a run's complete pair (trajectory.csv, summary.json) into its
// output folder DIR in one atomic step, so that a reader of DIR sees the
// older pair or the newer pair, never one file of each. Called with the
// CommitLock held, so two runs committing into one DIR go one after the
// other. docs/failure_behaviour.md, "Output folder".

#include <filesystem>
#include <string>

namespace herdbench {

/// A fresh name for a run folder inside DIR: `.herdbench-run.<pid>-<n>`.
std::string NewRunFolderName();

/// Publishes the folder `staged` (holding both files, flushed) as the pair
/// of `dir` (resolved, see ResolveOutputFolder); `directory` is the name
/// for messages. `staged` is a sibling of `dir` or a folder inside it.
///
/// - `dir` absent: `staged` is renamed to `dir`.
/// - `dir` holds only an earlier pair of regular files and is no mount
///   point: the two folders are exchanged (renameat2 RENAME_EXCHANGE; where
///   the file system lacks it, the old folder is renamed aside first).
/// - otherwise (other files live in `dir`, or it is a mount point): the
///   staged folder is moved into `dir` as a run folder, `dir`'s
///   trajectory.csv and summary.json are symbolic links through the link
///   `dir/.herdbench-run`, and one rename of that link switches both files
///   at once. An earlier pair of regular files is first hard-linked into a
///   run folder of its own, so it stays readable while the names become
///   links. The earlier run folder is removed afterwards.
///
/// On return `staged` names where the staged files now are, or is empty
/// once they are published. Throws OutputError; the earlier pair is then
/// what `dir` shows.
void PublishRun(std::string& staged, const std::filesystem::path& dir,
                const std::string& directory);

}  // namespace herdbench
