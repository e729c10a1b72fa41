#pragma once

// Staged writes: an output is built under a temporary name in the folder
// it will live in, flushed to disk, and only then renamed over its final
// name, so a reader sees the earlier output or the new one, never half of
// one, and a failed writer leaves no stray entry behind. The staged
// writers of herdbench use this: WriteFileAtomically
// (sim/output/atomic_file.h) for one file, the run folder
// (sim/output/run_output_writer.cc; sim/output/run_publish.h publishes its
// pair in one step), the results file of `herdbench run`, the report's
// figure folders, the merged shard's trajectories and the gate's scratch
// folder.

#include <filesystem>
#include <string>
#include <system_error>

namespace herdbench {

/// `.<name>.tmp.<pid>` beside `target`: the name a file or folder that will
/// replace `target` is staged under (the same folder, so the final rename
/// is atomic; RemoveDeadTemporaries, sim/output/stale_temporaries.h, recognises
/// those of dead processes by the prefix `.<name>.tmp.`).
std::filesystem::path StagingPathBeside(const std::filesystem::path& target);

/// Writes `contents` to a new file `path` and flushes it to disk (fsync)
/// before closing it. Returns false with errno set on the first failure;
/// a file that was created is then left for the caller to remove.
bool WriteSynced(const std::string& path, const std::string& contents);

/// A file or folder under construction at its staging path. Publish()
/// renames it over its target in one step; until then, and when
/// publishing fails, the destructor removes it (recursively), unless
/// Keep() was called. Nothing is created on disk by the constructor: the
/// caller writes at path().
class StagedEntry {
 public:
  /// Stages at `staged`, to become `target`; an empty target makes a
  /// scratch entry that is never published.
  StagedEntry(std::filesystem::path staged, std::filesystem::path target);
  /// A fresh, empty scratch folder `<parent>/<prefix>XXXXXX` (mkdtemp),
  /// to become `target` if one is given. Throws OutputError(`error`) when
  /// it cannot be created.
  static StagedEntry NewFolder(const std::filesystem::path& parent,
                               const std::string& prefix,
                               const std::string& error,
                               std::filesystem::path target = {});
  ~StagedEntry();
  StagedEntry(StagedEntry&& other) noexcept;
  StagedEntry(const StagedEntry&) = delete;
  StagedEntry& operator=(const StagedEntry&) = delete;
  StagedEntry& operator=(StagedEntry&&) = delete;

  const std::filesystem::path& path() const { return staged_; }
  /// `path()/name`, for an entry that is a folder.
  std::string File(const std::string& name) const;

  /// Renames the staged entry over the target (a file or an empty folder
  /// there is replaced). Returns false and sets `ec` on failure; the
  /// staged entry is then still there (and removed on destruction).
  bool Publish(std::error_code& ec);
  /// Leaves the staged entry on disk (e.g. logs a failure report points to).
  void Keep() { keep_ = true; }
  /// Removes the staged entry now; errors are ignored.
  void Discard();

 private:
  std::filesystem::path staged_;
  std::filesystem::path target_;
  bool done_ = false;
  bool keep_ = false;
};

}  // namespace herdbench
