#pragma once

// Running a built command from a test: its exit code, stdout and stderr.

#include <string>
#include <vector>

namespace herdbench::testing {

struct CommandResult {
  int exit_code = -1;  ///< -1 when it could not run or did not exit normally
  std::string out;     ///< stdout
  std::string err;     ///< stderr
};

/// Runs `program` with `args` (each passed as one argument, no shell
/// interpretation) and waits for it.
CommandResult RunCommand(const std::string& program,
                         const std::vector<std::string>& args);

}  // namespace herdbench::testing
