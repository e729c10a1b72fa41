#pragma once

// Test sets of root problems (docs/testset.md): seeded, versioned
// collections like Maros-Meszaros for QP solvers. `herd-v1` holds 324
// problems, every combination of
//   size   m = n in {2, 3, 5, 10, 20, 50} and wide n = 2m for m in {2, 5, 10}
//   model  inverse, exponential, mixed
//   origin planted (u* chosen, f* := f(x, u*)) and snapshot (x_k, u_k of a
//          closed loop of a random herd, u* solved to ||h|| <= 1e-11 and
//          verified)
//   start  near (<= 0.1 m), mid (0.1-0.5 m), far (0.5-3 m) from u*
// with 2 instances each. Generated from (name, seed) with PortableRandom
// only, so the same name and seed give the same problems everywhere.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "bench/testset/test_problem.h"

namespace herdbench::testset {

/// The one test set defined so far and its default seed.
inline constexpr char kHerdV1[] = "herd-v1";
inline constexpr std::uint64_t kDefaultSeed = 1;
/// Version of the generator; changes whenever the problems of a (name,
/// seed) would change. Recorded in every result.
inline constexpr char kGeneratorVersion[] = "herd-v1-generator-1";
/// Every stored root satisfies ||h(u*)||_2 <= kRootTolerance (m/s).
inline constexpr double kRootTolerance = 1e-9;

struct TestSet {
  std::string name;
  std::uint64_t seed = kDefaultSeed;
  std::string generator_version;
  std::vector<TestProblem> problems;
  /// Snapshot candidates dropped because no root could be verified (or the
  /// root was ill-conditioned); planted candidates redrawn likewise.
  int rejected_snapshots = 0;
  int rejected_planted = 0;
  double generation_time_s = 0;  ///< wall time of the generation
};

/// The sizes (m, n) of herd-v1, square first then wide.
const std::vector<std::pair<int, int>>& HerdV1Sizes();

/// Called after each (size, model) combination of the generation: how many
/// of `total` are done, the share of the expected work done (weighted by
/// size) and what was just generated, e.g. "m:10,n:20 inverse".
using TestSetProgress = std::function<void(
    int done, int total, double fraction_done, const std::string& what)>;

/// Generates the set `name` (only "herd-v1" is defined) with `seed`.
/// Throws std::invalid_argument for an unknown name, std::runtime_error
/// when the generator cannot complete the composition (a bug). `progress`
/// (optional) does not change the set.
TestSet GenerateTestSet(const std::string& name, std::uint64_t seed,
                        const TestSetProgress& progress = {});

/// The generated herd-v1 with the default seed, generated once per process
/// (not thread safe).
const TestSet& DefaultTestSet();

}  // namespace herdbench::testset
