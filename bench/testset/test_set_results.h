#pragma once

// The per-problem results of a testset/<backend>/<profile> benchmark, as a
// compact text carried in the benchmark's label inside the results JSON (so
// a merged shard file still has them and the report can draw a performance
// profile from the JSON alone; about 35 bytes per problem, against ~35 per
// Google Benchmark counter and value). Format, fields separated by single
// spaces:
//
//   <set> seed=<seed> generator=<version> | <library version> | results
//   <index>:S:<iterations>:<time us>:<h>:<g>:<d> ...
//   <index>:F:<iterations>:<time us>:<h>:<g>:<d> ... <index>:N
//
// S = solved, F = failed, N = not applicable; time in microseconds with 4
// significant digits; h = ||h||_2, g = ||J_u^T h||_2 and d = ||u - u0||_2 of
// the returned point with 3 (nan when not measurable). Labels written
// before the quality was recorded end after the time; they read as NaN.

#include <cstdint>
#include <string>
#include <vector>

#include "bench/testset/test_set_runner.h"

namespace herdbench::testset {

std::string FormatResultsLabel(const TestSet& set,
                               const std::string& library_version,
                               const std::vector<ProblemResult>& results);

struct LabelledResults {
  std::string set, generator, library;
  std::uint64_t seed = 0;
  std::vector<ProblemResult> results;
};

/// Parses a label written by FormatResultsLabel; false (and `error` set)
/// when it is not one.
bool ParseResultsLabel(const std::string& label, LabelledResults* out,
                       std::string* error);

}  // namespace herdbench::testset
