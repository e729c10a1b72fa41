#pragma once

// montecarlo.json: the file `herdbench montecarlo` writes, and the merge of
// the files of one experiment's shards (docs/contracts.md, montecarlo.json).
//
// One JSON object, keys in this order: format ("herdbench-montecarlo"),
// format_version, scenario, settings, overrides, seed, runs, perturb,
// herdbench_commit, solver_library (the experiment's identity: every shard
// of one experiment has the same values), shard ({index, count, first_run,
// end_run}: the runs [first_run, end_run) this file holds), timing_keys
// (the keys whose values are wall-clock times), rows (one object per run, in
// run order) and aggregate (over the file's rows). Numbers are written as
// the shortest text that reads back to the same double; a NaN is null.
// Apart from the values of the timing keys, the text is a deterministic
// function of the identity and the runs it holds: the same command gives the
// same bytes, whatever the parallelism, and merging shards gives the bytes
// of the unsharded file.

#include <stdexcept>
#include <string>
#include <vector>

#include <herdbench/sim/montecarlo/monte_carlo.h>
#include <herdbench/sim/montecarlo/monte_carlo_aggregate.h>
#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/sim/scenario/scenario_override.h>

namespace herdbench {

/// The format version written in `format_version`.
/// 2: rows' failure_class and settled_and_stayed, and their aggregates.
/// 3: rows' and aggregates' root tracking; settings.predictor (was
/// warm_start) and settings.step_limit (with step_limit_factor or
/// penalty_weight when it is reachable-box or penalty).
inline constexpr int kMonteCarloFormatVersion = 3;

/// The keys whose values are timings and may differ between two runs of
/// the same command ("rows.tau_mean_s": that key of every row).
const std::vector<std::string>& MonteCarloTimingKeys();

/// montecarlo.json for the rows of one shard. `scenario` is the loaded
/// scenario (overrides applied), `overrides` the ones given, in order
/// (recorded as "path=value").
std::string FormatMonteCarloJson(const Scenario& scenario,
                                 const std::vector<ScenarioOverride>& overrides,
                                 const MonteCarloSettings& settings,
                                 const MonteCarloResult& result);

/// A montecarlo.json file that cannot be merged: what() is
/// "FILE: problem" (or names both files).
class MonteCarloMergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a montecarlo.json file holds, read back and checked.
struct MonteCarloFileContents {
  std::string scenario;
  int runs = 0;
  std::uint64_t seed = 0;
  MonteCarloShard shard;
  MonteCarloRunRange range;  ///< the runs it holds
  std::vector<MonteCarloRow> rows;
};

/// Reads and checks one file: the format and version, the identity keys,
/// a shard range inside [0, runs), rows that are exactly the runs of that
/// range in order, each with its run's seed. Throws MonteCarloMergeError
/// naming the file and the field.
MonteCarloFileContents ReadMonteCarloFile(const std::string& path);

/// True when `path` holds a JSON object whose "format" is
/// "herdbench-montecarlo" (false for anything else, unreadable included).
bool IsMonteCarloFile(const std::string& path);

/// Joins the files of the shards of one experiment into the file the
/// unsharded command would have written (its rows and aggregate; the
/// timing values are the shards'), written atomically to `output_path`.
/// Throws MonteCarloMergeError, before writing anything, when a file cannot
/// be read or is not a montecarlo.json, when the files differ in scenario,
/// settings, overrides, seed, runs, perturb, commit or solver library, when
/// two files hold the same run (overlap) or no file holds some run
/// (missing); OutputError when the output cannot be written.
void MergeMonteCarloFiles(const std::vector<std::string>& input_paths,
                          const std::string& output_path);

}  // namespace herdbench
