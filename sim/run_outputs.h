#pragma once

#include <string>

#include "sim/experiment.h"
#include "sim/scenario.h"

namespace herdbench {

/// trajectory.csv (DESIGN §4): a header row, then one row per sample k with
/// t, p{j}_x, p{j}_y, h{i}_x, h{i}_y, r{j}_x, r{j}_y, iterations, residual,
/// solve_time_s, status; numbers with 17 significant digits. A last row
/// holds the final state after the last update, with status "end",
/// iterations 0, residual nan and solve_time_s 0.
std::string FormatTrajectoryCsv(const Trajectory& trajectory);

/// A reduced trajectory.csv (same columns) for figures: every `every`-th
/// sample plus the final "end" row, numbers with `significant_digits`.
struct CsvFormat {
  int every = 1;
  int significant_digits = 17;
};
std::string FormatTrajectoryCsv(const Trajectory& trajectory,
                                const CsvFormat& format);

/// summary.json (DESIGN §4) with every listed key, plus seed, jacobian,
/// solver_library, status_counts and herdbench_commit.
std::string FormatSummaryJson(const Scenario& scenario,
                              const ExperimentResult& result);

/// Writes both files into `directory` atomically (see WriteFileAtomically).
void WriteRunOutputs(const std::string& directory, const Scenario& scenario,
                     const ExperimentResult& result);

/// The one-line summary `herdbench simulate` prints.
std::string FormatOneLineSummary(const Scenario& scenario,
                                 const ExperimentResult& result);

}  // namespace herdbench
