#pragma once

// Hang and memory guards for tests of inputs that used to loop: the work
// runs in a forked child that is killed when it outlives a generous time
// limit or grows past a resident-memory limit.

#include <functional>
#include <string>
#include <vector>

namespace herdbench::testing {

struct BoundedResult {
  bool finished = false;    ///< exited on its own (no kill, no crash)
  bool timed_out = false;   ///< killed at the time limit
  bool too_big = false;     ///< killed at the memory limit
  int exit_code = -1;       ///< when finished
  long peak_rss_kb = 0;     ///< the child's peak resident set (getrusage)
  std::string output;       ///< stdout and stderr (commands only)
};

/// Runs `work` in a child process; its return value is the exit code.
BoundedResult RunBounded(const std::function<int()>& work, double seconds,
                         long max_rss_mb);

/// Runs a command (no shell), with extra environment entries "K=V" and an
/// optional working folder, under the same guards.
BoundedResult RunCommandBounded(const std::string& program,
                                const std::vector<std::string>& args,
                                double seconds, long max_rss_mb,
                                const std::vector<std::string>& env = {},
                                const std::string& cwd = "");

}  // namespace herdbench::testing
