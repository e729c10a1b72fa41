#pragma once

// Paired, tie-aware rankings of the test-set entries (backend × profile),
// read from the per-problem results in the testset/ benchmarks' labels, on
// common denominators: a ranking covers a set of problems and only the
// entries that can take every one of them (a problem an entry cannot take
// — a wide herd for a square-only backend — is never a failure, and such
// an entry is left out of that ranking, not scored lower).

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench/compare/paired_ranking.h"
#include "bench/report/report_data.h"
#include "bench/testset/test_set_layout.h"
#include "bench/testset/test_set_runner.h"

namespace herdbench::report {

/// One entry's per-problem outcomes: index -> (applicable, solved, time).
struct EntryOutcomes {
  std::string solver, profile;
  std::map<int, testset::ProblemResult> results;
};

/// testset/<solver>/<profile>/<level>; for the mid level of a file written
/// before the levels existed, testset/<solver>/<profile> (the same
/// protocol).
const BenchmarkSummary& TestSetSummary(const ResultsIndex& index,
                                       const std::string& solver,
                                       const std::string& profile,
                                       const std::string& level = "mid");

/// Every testset/<solver>/<profile>/<level> benchmark of the level that ran
/// and whose label parses, in report order (profiles, then solvers).
std::vector<EntryOutcomes> ReadTestSetOutcomes(
    const ResultsIndex& index, const std::string& level = "mid");

struct ClassRanking {
  std::string title;          ///< e.g. "square, inverse, far"
  std::vector<int> problems;  ///< the problems ranked (all entries had them)
  std::vector<std::string> excluded;  ///< entries that cannot take them all
  compare::PairedRanking ranking;     ///< keys "<solver>/<profile>"
};

/// The ranking over the herd-v1 problems `in_class` accepts that every
/// entry of `entries` ran; the entries that cannot take one of them are
/// excluded. Failures count at `time_limit_s` in the SGM (shift 10 µs).
ClassRanking RankTestSetClass(
    const std::vector<EntryOutcomes>& entries, const std::string& title,
    const std::function<bool(const testset::ProblemClass&)>& in_class,
    double time_limit_s);

/// The shift of every shifted geometric mean of time in the report (s).
inline constexpr double kSgmShiftS = testset::kTimeShift;

}  // namespace herdbench::report
