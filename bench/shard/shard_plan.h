#pragma once

// Partition of the benchmark suite into N shards (`herdbench run --shard
// K/N`), balanced by expected cost.
//
// Contract: PlanShards is a pure function of (names, costs, count): the same
// inputs give the same plan on every machine. Every benchmark is in exactly
// one shard, and no shard is empty (count <= number of benchmarks, costs
// > 0). Balancing is the longest-processing-time-first rule: benchmarks in
// decreasing expected cost (ties: suite order) each go to the shard with the
// smallest expected load so far (ties: the lowest shard number). Its largest
// load is at most 4/3 of the best possible partition's (Graham's bound) and
// never more than the mean load plus the largest single cost.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace herdbench::bench {

/// A `--shard K/N` request: shard `index` (1-based) of `count`.
struct ShardSpec {
  int index = 1;
  int count = 1;
};

/// Parses "K/N" with integers 1 <= K <= N. Throws std::invalid_argument with
/// a message saying what was expected.
ShardSpec ParseShardSpec(const std::string& text);

/// A partition of the benchmarks (in suite order) into `count` shards.
struct ShardPlan {
  int count = 0;
  /// Per benchmark, in suite order: its shard, 1..count.
  std::vector<int> shard_of;
  /// Per shard (index 0 = shard 1): the sum of its benchmarks' costs.
  std::vector<double> load;

  /// Suite indices of shard `shard` (1-based), increasing.
  std::vector<int> Members(int shard) const;
  /// Largest load over mean load (1 = perfectly balanced).
  double Imbalance() const;
  /// 16 hex digits identifying the names and the assignment: shards of one
  /// run carry the same fingerprint (merge checks it).
  std::string Fingerprint(const std::vector<std::string>& names) const;
};

/// Plans `count` shards of `names` with the expected `costs` (same size,
/// each finite and > 0). Throws std::invalid_argument when count < 1,
/// count > names.size(), or a cost is invalid.
ShardPlan PlanShards(const std::vector<std::string>& names,
                     const std::vector<double>& costs, int count);

/// 64-bit FNV-1a of `text` (stable across platforms), as 16 hex digits.
std::string Fnv1aHex(const std::string& text);

/// The suite's version: a fingerprint of every registered benchmark name
/// (with Google Benchmark's repetition and time suffixes), in suite order.
/// Two runs with the same version registered the same benchmarks.
std::string SuiteVersion(const std::vector<std::string>& all_names);

}  // namespace herdbench::bench
