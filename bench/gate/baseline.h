#pragma once

// `herdbench baseline`: measures the regression gate's suite and writes one
// results file (Google Benchmark JSON, see bench/gate/instruction_results.h).
//
//  1. The quick Google Benchmark suite: the sibling `herdbench-bench` with
//     kGateSuiteFlags (its console output is the progress report).
//  2. For every requested backend that is built in, the instruction workload
//     (bench/gate/instruction_workload.h): the sibling `herdbench-workload`
//     under `valgrind --tool=callgrind`, in a fixed environment and started
//     as ./herdbench-workload from its own folder, so the count does not
//     depend on the caller's environment or on where the build lives.
//     A backend that is not built in is listed as skipped and gets no entry.
//
// The file is written atomically; nothing is written when a step fails.

#include <string>
#include <vector>

namespace herdbench::gate {

/// The herdbench-bench flags of the gate suite (besides --benchmark_out*).
inline constexpr const char* kGateSuiteFlags[] = {"--quick", "--repetitions=5",
                                                  "--closed-loop-repetitions=1",
                                                  "--min-time=0.02"};

struct BaselineOptions {
  /// The results file to write (parent folders are created).
  std::string out = "results/baseline/baseline.json";
  /// Backends to measure; empty: every registered one.
  std::vector<std::string> solvers;
  bool instructions_only = false;  ///< skip step 1
  bool skip_instructions = false;  ///< skip step 2 (valgrind not needed)
};

/// Exit codes of RunBaseline.
inline constexpr int kBaselineOk = 0;
inline constexpr int kBaselineBadInput = 2;    ///< flags, unknown backend
inline constexpr int kBaselineToolFailed = 3;  ///< a tool missing or failing

/// Runs the measurement, printing progress on stdout and problems on
/// stderr, and returns one of the exit codes above. Throws OutputError
/// (sim/output/atomic_file.h) when the output cannot be written.
int RunBaseline(const BaselineOptions& options);

}  // namespace herdbench::gate
