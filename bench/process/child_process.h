#pragma once

// Starting helper programs and waiting for them: the gate's herdbench-bench
// and valgrind, the report's Python plotting script.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace herdbench::process {

/// A program that could not be started (not found, not executable, ...).
class ChildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ChildSpec {
  /// argv[0] is the program: a path (with '/') is used as is, relative to
  /// `working_directory` when that is set; a bare name is searched on PATH.
  std::vector<std::string> argv;
  /// Empty: the child inherits ours. Otherwise stdout/stderr go to these
  /// files (created or truncated).
  std::string stdout_path, stderr_path;
  /// Empty: the child starts in our working directory.
  std::string working_directory;
  /// "NAME=value" entries, the child's whole environment; nullopt: ours.
  std::optional<std::vector<std::string>> environment;
};

/// Runs the child and waits for it. Returns its exit status (0-255), or
/// 128 + N when signal N ended it. Throws ChildError when it cannot be
/// started.
int RunChild(const ChildSpec& spec);

/// The full path of `name` on PATH ("" when not found or PATH is unset).
std::string FindOnPath(const std::string& name);

/// The folder holding the running executable (via /proc/self/exe).
/// Throws ChildError when it cannot be determined.
std::string CurrentExecutableDirectory();

}  // namespace herdbench::process
