#pragma once

// `herdbench merge`'s work for suite results: joins the files written by
// `herdbench run --shard K/N` (suite_shard.h) into one file that reads like
// an unsharded run's.
//
// Refused (MergeError, naming the files): a file that is not a shard; shards
// of different commits, modes (suite_mode), suite versions, shard counts,
// filters or shard plans, or whose other run-wide context differs (machine,
// build, libraries, suite configuration — every key except the per-process
// ones: date, host_name, executable, num_cpus, mhz_per_cpu,
// cpu_scaling_enabled, caches, load_avg, and the shard's own shard_index,
// shard_members, shard_expected_cost_s); overlaps (one shard index in two
// files, or one benchmark in two files); missing parts (a shard index
// absent); a file whose benchmarks are not the ones its plan lists.
//
// Output: the context of shard 1 without the shard_* keys plus
// "merged_from_shards": "N", and every shard's benchmark entries, copied
// byte for byte (Google Benchmark's NaN tokens and repeated keys kept), in
// the suite's order, then one "skipped" array of every shard's skipped
// benchmarks with their places in the suite (bench/suite/suite_reporters.h). Written atomically (a .partial file renamed), after
// checking that it reads back. The figure trajectories shard 1 wrote
// (<shard 1 without .json>-trajectories/) are copied beside the output.

#include <stdexcept>
#include <string>
#include <vector>

namespace herdbench::bench {

/// Shards that cannot be merged; what() names the files and the reason.
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a JSON results file holds, from its top-level keys.
enum class ResultsKind {
  kSuite,       ///< Google Benchmark JSON of `herdbench run`
  kMonteCarlo,  ///< "format": "herdbench-montecarlo"
};

/// Reads the file's top level. Throws results::ResultsError when it cannot
/// be read or is not a JSON object.
ResultsKind DetectResultsKind(const std::string& path);

struct MergeSummary {
  int shards = 0;
  int benchmarks = 0;  ///< distinct benchmarks (base names)
  std::string output;
  std::string trajectories;  ///< copied folder, "" when shard 1 had none
};

/// Merges the shard files into `output` (see above). Throws MergeError,
/// results::ResultsError (a file unreadable or not valid results) or
/// OutputError.
MergeSummary MergeSuiteShards(const std::vector<std::string>& inputs,
                              const std::string& output);

/// Where an unsharded run of the merged shards would have written its
/// results: <results_dir>/<machine>/<date>-<commit>[-quick].json, from the
/// first input's context (date = the first 10 characters of "date").
/// Throws MergeError / results::ResultsError.
std::string DefaultMergedPath(const std::string& first_input,
                              const std::string& results_dir);

}  // namespace herdbench::bench
