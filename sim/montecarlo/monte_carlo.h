#pragma once

// Monte Carlo closed loop: N independent closed-loop runs of one scenario
// from randomly perturbed initial positions (docs/contracts.md,
// `herdbench montecarlo`).
//
// Run i (0-based) of an experiment with seed S:
//   - its seed is MonteCarloRunSeed(S, i), a function of (S, i) only, so run
//     i is the same whatever the number of runs, the shard or the number of
//     workers;
//   - every evader's and every herder's initial position moves by an
//     independent offset uniform in the disc of radius `perturb` metres
//     (PerturbScenario), the scenario's `seed` is set to the run's seed, and
//     the scenario runs in closed loop exactly as `herdbench simulate` would
//     run it (Experiment::Build, RunExperimentStreamed);
//   - its row holds the run's metrics (sim/montecarlo/monte_carlo_row.h).
// Everything in a row except tau_mean_s is deterministic. A solver time
// limit (solver.time_limit > 0) makes results depend on timing; without one,
// nothing does.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <herdbench/sim/montecarlo/monte_carlo_row.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// Bad Monte Carlo settings (runs, perturb, shard, jobs): the message names
/// the flag and what was expected.
class MonteCarloError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The K-th of N parts of the runs (1 <= K <= N).
struct MonteCarloShard {
  int index = 1;
  int count = 1;
};

/// Parses "K/N" (whole numbers, 1 <= K <= N); throws MonteCarloError.
MonteCarloShard ParseMonteCarloShard(const std::string& text);

struct MonteCarloSettings {
  int runs = 0;            ///< runs of the whole experiment, >= 1
  std::uint64_t seed = 0;  ///< the experiment's seed
  double perturb = 0.3;    ///< radius of the position perturbation (m), >= 0
  MonteCarloShard shard;   ///< which runs this invocation does; N <= runs
  /// CPU seconds one run may use before it is stopped and recorded as
  /// failed (MonteCarloRow::cpu_limited); 0: no limit. For libraries that
  /// can loop inside one call without returning, which no solver time
  /// limit stops. Whole seconds, >= 0.
  int run_cpu_limit_s = 0;
};

/// Throws MonteCarloError when runs < 1, perturb is negative or not finite,
/// run_cpu_limit_s is negative, or the shard is not 1 <= K <= N <= runs.
void ValidateMonteCarloSettings(const MonteCarloSettings& settings);

/// Runs [first, end) of an experiment.
struct MonteCarloRunRange {
  int first = 0;
  int end = 0;
  int size() const { return end - first; }
};

/// The runs of shard K/N: the contiguous block [floor((K−1)·runs/N),
/// floor(K·runs/N)). The N blocks partition [0, runs); their sizes differ by
/// at most one.
MonteCarloRunRange ShardRunRange(int runs, const MonteCarloShard& shard);

/// The seed of run `run` (>= 0) of an experiment seeded `seed`: SplitMix64
/// of (SplitMix64(seed) xor run), top 53 bits (exact in any JSON reader).
std::uint64_t MonteCarloRunSeed(std::uint64_t seed, int run);

/// The scenario with every evader and herder start moved by an offset
/// uniform in the disc of radius `perturb`: a std::mt19937_64 seeded with
/// `run_seed` draws, per agent (evaders in order, then herders), u1 and u2
/// uniform in [0, 1) from the top 53 bits of one output each; the offset is
/// perturb·sqrt(u1)·(cos 2πu2, sin 2πu2). The scenario's seed becomes
/// `run_seed`. perturb = 0 leaves the positions as they are.
Scenario PerturbScenario(const Scenario& scenario, double perturb,
                         std::uint64_t run_seed);

/// Runs run `run` of the experiment (perturbation, closed loop, metrics).
/// Throws ScenarioError when the scenario cannot be built.
MonteCarloRow RunMonteCarloRun(const Scenario& scenario, double perturb,
                               std::uint64_t seed, int run);

struct MonteCarloResult {
  std::vector<MonteCarloRow> rows;  ///< the shard's runs, in run order
  std::string solver_name, solver_library, integrator;  ///< as Experiment
  /// CPU time (user + system, s) of the runs: this process and its worker
  /// processes. A timing, unlike the rows it does not depend on the load of
  /// the machine much, so it measures a run's cost.
  double cpu_seconds = 0.0;
};

/// Called in the calling process after each finished run: the row, how many
/// of the shard's runs are done, and how many it has.
using MonteCarloProgress =
    std::function<void(const MonteCarloRow& row, int done, int total)>;

/// Runs the shard's runs of the experiment in up to `jobs` worker processes
/// (sim/montecarlo/worker_processes.h; jobs <= 1: in this process, unless a CPU limit
/// per run is set, which needs one worker process). The rows are the
/// same whatever `jobs` (every value crosses from a worker as an exact
/// hexadecimal float). Validates the settings (MonteCarloError) and builds
/// the unperturbed scenario once before any run (ScenarioError), so bad
/// input is refused before any work; throws WorkerError when a worker fails.
MonteCarloResult RunMonteCarlo(const Scenario& scenario,
                               const MonteCarloSettings& settings, int jobs,
                               const MonteCarloProgress& progress = {});

/// Worker processes to use by default: the number of CPUs (at least 1).
int DefaultMonteCarloJobs();

}  // namespace herdbench
