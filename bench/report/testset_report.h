#pragma once

// The report's "Test set" section and its performance profile, read from the
// testset/<backend>/<profile> benchmarks of a results file: the counters for
// the tables, the per-problem results in the labels for the profile (so a
// merged shard file suffices).

#include <string>

#include "bench/report/report_data.h"
#include "bench/report/report_markdown.h"

namespace herdbench::report {

/// Dolan-More profile over the test-set problems that every entry
/// ("<solver>/<profile>" with a testset benchmark) ran and can take (a
/// problem some entry cannot take is left out, never a failure): cost = the
/// problem's solve time; unsolved = ratio +inf.
PerformanceProfile ComputeTestSetProfile(const ResultsIndex& index);

/// "## Test set" (empty when the file has no testset/ benchmark).
std::string TestSetSection(const ResultsIndex& index, const ReportLinks& links);

}  // namespace herdbench::report
