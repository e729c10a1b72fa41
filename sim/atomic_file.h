#pragma once

#include <stdexcept>
#include <string>

namespace herdbench {

/// An output that could not be written: names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `directory` (and parents) if needed and proves it writable by
/// creating and removing a temporary file in it. Throws OutputError.
void PrepareOutputDirectory(const std::string& directory);

/// Writes `contents` to `path` atomically: a temporary file in the same
/// folder, flushed, then renamed over `path`. On failure the temporary file
/// is removed and an existing `path` is left untouched. Throws OutputError.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace herdbench
