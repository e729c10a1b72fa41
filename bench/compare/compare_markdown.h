#pragma once

// The Markdown report of a comparison (compare_results.h) and its one-line
// verdict, as `herdbench compare` prints them.

#include <string>

#include "bench/compare/compare_results.h"

namespace herdbench::compare {

/// The whole report: the two files, the gates and their thresholds, any
/// file-level warning, a table with columns benchmark | metric | baseline |
/// current | change | verdict, a note on the wall-time test, the added and
/// removed benchmarks, and VerdictLine() as the last line.
///
/// Table rows: every row whose verdict is not kUnchanged (so wall-time rows
/// only with p < alpha), or every row when options.all; ordered regressions,
/// warnings, n/a, improvements, new data, reported, unchanged, and by
/// benchmark within each. With no row to show, a sentence replaces the
/// table.
std::string RenderComparisonMarkdown(const ComparisonResult& result,
                                     const CompareOptions& options);

/// "compare: FAIL — 2 regressions (deterministic 1, instructions 1),
/// 3 improvements, 1 new, 0 removed, 140 matched" (PASS when there is no
/// regression), followed by "; 1 warning, 2 n/a, 1 newly working" for the
/// counts of those that are not zero.
std::string VerdictLine(const ComparisonResult& result);

}  // namespace herdbench::compare
