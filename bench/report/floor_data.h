#pragma once

// The floor family (floor/<path>/m:<m>,n:<n>, docs/benchmarks.md) as the
// report reads it: for each herd size, the time of one h + J_u evaluation
// plus one dense solve by the fastest linear-algebra path, and every
// backend's cost per iteration against it ("x floor"). Pure functions of a
// ResultsIndex.

#include <string>
#include <utility>
#include <vector>

#include "bench/report/report_data.h"

namespace herdbench::report {

/// The floor of a herd of m evaders and n herders: the smallest median time
/// (s) of the floor/<path>/m:<m>,n:<n> benchmarks that ran, the
/// evaluation-only path excluded; NaN when none ran. The winning path's
/// name goes into *path when non-null ("" when none).
double FloorSeconds(const ResultsIndex& index, int m, int n,
                    std::string* path = nullptr);

/// The floor family's paths in file order, the evaluation-only one first
/// when present, and its sizes (square first, then wide).
std::vector<std::string> FloorPaths(const ResultsIndex& index);
std::vector<std::pair<int, int>> FloorSizes(const ResultsIndex& index);

/// Cost per iteration (s) of a per-solve or closed-loop summary: the mean
/// time per solve over the mean iterations per solve (tau_mean / k_mean for
/// closed loops, tau_mean / solver_iterations for replay and scaling). NaN
/// when not run or when no iteration was taken.
double PerIterationSeconds(const BenchmarkSummary& s);

}  // namespace herdbench::report
