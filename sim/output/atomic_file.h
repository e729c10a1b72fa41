#pragma once

#include <string>

#include <herdbench/sim/output/output_error.h>

namespace herdbench {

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

/// Writes `contents` to `path` atomically (sim/output/staged_write.h): a
/// temporary file `.<name>.tmp.<pid>` in the same folder, flushed, then renamed over
/// `path`; such temporaries of dead processes are removed first. On failure the
/// temporary file is removed and an existing `path` is left untouched. Throws
/// OutputError.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace herdbench
