#pragma once

#include <stdexcept>
#include <string>

namespace herdbench {

/// An output that could not be written: names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `directory` (and parents) if needed, following symbolic links
/// (a link to a missing folder creates the target), removes probe files of
/// dead processes and proves it writable by creating and removing a
/// temporary file in it. Throws OutputError for an empty path or a folder
/// that cannot be created or written.
void PrepareOutputDirectory(const std::string& directory);

/// Checks, before any expensive work, that `path` can later be written by
/// WriteFileAtomically: its folder exists and is writable and `path` is not a
/// folder. Writes nothing (a probe file is created and removed). Throws
/// OutputError naming the path and the reason.
void CheckOutputFile(const std::string& path);

/// Writes `contents` to `path` atomically: a temporary file
/// `.<name>.tmp.<pid>` in the same folder, flushed, then renamed over
/// `path`; such temporaries of dead processes are removed first. On failure the
/// temporary file is removed and an existing `path` is left untouched. Throws
/// OutputError.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace herdbench
