#pragma once

// The history of one machine: its results files in order (history_run.h),
// the values of every benchmark and counter in each (run_values.h), and
// the gate's verdict on each step from one file to the next
// (pair_verdicts.h). What the site (history_site.h) shows.

#include <map>
#include <string>
#include <vector>

#include "bench/history/history_run.h"
#include "bench/history/pair_verdicts.h"
#include "bench/history/results_folder.h"

namespace herdbench::history {

struct CounterSeries {
  /// One per run; NaN where the file has no value (benchmark or counter
  /// absent, every repetition errored, or NaN in the file).
  std::vector<double> values;
  /// One per run: steps[i] is the verdict on runs[i - 1] -> runs[i];
  /// steps[0] is kNone.
  std::vector<StepVerdict> steps;
};

struct BenchmarkHistory {
  std::string name;  ///< base name (no option suffixes)
  /// One per run: "ok", "errored: <message>", or "" when not in the file.
  std::vector<std::string> status;
  /// One per run: the benchmark's own step (BenchmarkStep).
  std::vector<StepVerdict> steps;
  /// Every counter any run has for it, kWallTimeCounter included.
  std::map<std::string, CounterSeries> counters;
};

struct MachineHistory {
  std::string machine;
  std::vector<HistoryRun> runs;  ///< in order (RunsInOrder)
  /// pairs[i]: runs[i] -> runs[i + 1], without its rows (they are in the
  /// series).
  std::vector<PairVerdicts> pairs;
  /// In order of first appearance over the runs.
  std::vector<BenchmarkHistory> benchmarks;
};

/// Reads every file of `folder` (each is read twice: once to order the
/// files, once more in order, two at a time, so memory holds two files and
/// the values). Throws results::ResultsError naming the file that cannot be
/// read, is not a results file, or has no usable date.
MachineHistory BuildMachineHistory(const MachineFolder& folder);

}  // namespace herdbench::history
