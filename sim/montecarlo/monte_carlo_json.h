#pragma once

// The layout of montecarlo.json (sim/montecarlo/monte_carlo_file.h) that
// its writer (monte_carlo_file_writer.cc) and its reader and merge
// (monte_carlo_file.cc) share. Internal to sim/montecarlo/.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/montecarlo/monte_carlo.h>

namespace herdbench::monte_carlo_json {

using Json = nlohmann::ordered_json;

inline constexpr const char* kFormat = "herdbench-montecarlo";
// The keys every shard of one experiment shares, in file order.
inline constexpr const char* kIdentityKeys[] = {
    "scenario", "settings", "overrides",        "seed",
    "runs",     "perturb",  "herdbench_commit", "solver_library"};

/// A metric's key in the rows or the aggregate (sim/metrics/metric_schema.h).
inline const char* Key(metrics::Metric id) {
  return metrics::Spec(id).montecarlo_key;
}

/// The whole file from its identity keys, shard and rows.
std::string Compose(const Json& identity, const MonteCarloShard& shard,
                    const MonteCarloRunRange& range,
                    const std::vector<MonteCarloRow>& rows);

}  // namespace herdbench::monte_carlo_json
