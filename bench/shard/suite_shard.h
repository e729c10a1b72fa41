#pragma once

// What `herdbench run --shard K/N` runs: the registered benchmarks (after
// the user's --filter) are listed through Google Benchmark's own list mode,
// costed (shard_costs.h), partitioned (shard_plan.h), and the K-th part is
// selected with an exact-name filter. The shard's identity goes into the
// results' JSON context so `herdbench merge` can check and order the parts:
//   suite_version           SuiteVersion of the whole registered suite
//                           (every run writes it, sharded or not)
//   shard_index, shard_count     K and N
//   shard_filter            the user's --filter ("" = none)
//   shard_plan              the plan's fingerprint (same in every shard)
//   shard_total             benchmarks after the filter, all shards
//   shard_members           this shard's suite indices (0-based, into the
//                           filtered list), comma-separated, increasing
//   shard_cost_source       the cost file ("" = none: 1 s per repetition)
//   shard_expected_cost_s   this shard's expected cost

#include <string>
#include <vector>

#include "bench/shard/shard_plan.h"

namespace herdbench::bench {

/// Names of the registered benchmark instances matching `filter` (a Google
/// Benchmark regex; "" = all), in run order. Call after registration and
/// before the run's own benchmark::Initialize (which must then pass
/// --benchmark_list_tests=false).
std::vector<std::string> ListRegisteredBenchmarks(const std::string& filter);

/// A regex (for --benchmark_filter) matching exactly `names`.
std::string ExactNameFilter(const std::vector<std::string>& names);

struct ShardSelection {
  ShardSpec spec;
  std::vector<std::string> names;  ///< every benchmark after the filter
  std::vector<double> costs;       ///< per name, seconds
  ShardPlan plan;
  std::string cost_source;                ///< "" = none
  std::vector<std::string> member_names;  ///< this shard's, in suite order
};

/// Lists, costs and plans. `cost_file` "" = no file. Throws
/// std::invalid_argument (too many shards, nothing matched) or
/// results::ResultsError (unreadable cost file).
ShardSelection SelectShard(const ShardSpec& spec, const std::string& filter,
                           const std::string& cost_file, int replay_stride);

/// Adds the shard_* keys above to the JSON context.
void AddShardContext(const ShardSelection& selection,
                     const std::string& filter);

/// One line per shard (benchmarks, expected seconds) and the imbalance.
std::string DescribePlan(const ShardSelection& selection);

}  // namespace herdbench::bench
