// Monte Carlo closed loop (sim/montecarlo/monte_carlo.h, sim/montecarlo/monte_carlo_aggregate.h,
// sim/montecarlo/worker_processes.h): the Wilson interval against published values,
// medians with runs that never settle, per-run seeds that depend on (seed,
// run) only, shards that partition the runs, the perturbation, and rows that
// are the same whatever the number of worker processes or the shard.
#include <herdbench/sim/montecarlo/monte_carlo.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

#include <herdbench/sim/montecarlo/monte_carlo_aggregate.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/montecarlo/worker_processes.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Wilson interval --------------------------------------------------

struct WilsonCase {
  int successes, n;
  double low, high;  // four decimals
};

TEST(WilsonInterval, MatchesPublishedValues) {
  // Newcombe (1998), "Two-sided confidence intervals for the single
  // proportion: comparison of seven methods", Statistics in Medicine 17,
  // Table II, method 3 (Wilson score interval without continuity
  // correction), 95 %.
  const WilsonCase cases[] = {{81, 263, 0.2553, 0.3662},
                              {15, 148, 0.0624, 0.1605},
                              {0, 20, 0.0000, 0.1611},
                              {1, 29, 0.0061, 0.1718}};
  for (const WilsonCase& c : cases) {
    const ProportionInterval ci = Wilson95(c.successes, c.n);
    EXPECT_NEAR(ci.low, c.low, 5e-5) << c.successes << "/" << c.n;
    EXPECT_NEAR(ci.high, c.high, 5e-5) << c.successes << "/" << c.n;
  }
}

TEST(WilsonInterval, EndsAreExactAndTheIntervalIsSymmetric) {
  EXPECT_EQ(Wilson95(0, 10).low, 0.0);
  EXPECT_NEAR(Wilson95(0, 10).high, 0.2775, 5e-5);
  EXPECT_EQ(Wilson95(10, 10).high, 1.0);
  EXPECT_NEAR(Wilson95(10, 10).low, 0.7225, 5e-5);
  const ProportionInterval half = Wilson95(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 5e-5);
  EXPECT_NEAR(half.high, 0.7634, 5e-5);
  for (int x = 0; x <= 17; ++x) {
    const ProportionInterval a = Wilson95(x, 17);
    const ProportionInterval b = Wilson95(17 - x, 17);
    EXPECT_NEAR(a.low, 1.0 - b.high, 1e-12);
    EXPECT_LE(a.low, x / 17.0);
    EXPECT_GE(a.high, x / 17.0);
  }
  // No trials, no information.
  EXPECT_EQ(Wilson95(0, 0).low, 0.0);
  EXPECT_EQ(Wilson95(0, 0).high, 1.0);
  // A wider quantile gives a wider interval.
  EXPECT_LT(WilsonInterval(3, 10, 2.5).low, Wilson95(3, 10).low);
}

// ---- Medians and the aggregate ---------------------------------------

TEST(MedianWorstLast, NonFiniteValuesCountAsWorst) {
  EXPECT_EQ(MedianWorstLast({3, 1, 2}), 2.0);
  EXPECT_EQ(MedianWorstLast({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(MedianWorstLast({kNaN, 1, 2}), 2.0);
  EXPECT_EQ(MedianWorstLast({1, 2, 3, kInf}), 2.5);
  EXPECT_EQ(MedianWorstLast({1, kInf, 2, kInf, 3}), 3.0);
  // At least half never: the median is "never".
  EXPECT_FALSE(MedianWorstLast({1, kInf, kInf}).has_value());
  EXPECT_FALSE(MedianWorstLast({1, 2, kInf, kNaN}).has_value());
  EXPECT_FALSE(MedianWorstLast({}).has_value());
}

MonteCarloRow Row(int run, bool success, double error,
                  std::optional<double> settle, double k) {
  MonteCarloRow r;
  r.run = run;
  r.success = success;
  r.final_error_max = error;
  r.settling_time_s = settle;
  r.k_mean = k;
  r.eta_mean = 1e-3 * (run + 1);
  r.tau_mean_s = 1e-6 * (run + 1);
  return r;
}

TEST(AggregateMonteCarlo, CountsRatesAndMedians) {
  const std::vector<MonteCarloRow> rows = {
      Row(0, true, 0.01, 12.0, 3), Row(1, false, 0.5, std::nullopt, 9),
      Row(2, true, 0.02, 14.0, 4), Row(3, true, 0.03, 16.0, 5),
      Row(4, false, kNaN, std::nullopt, 7)};
  const MonteCarloAggregate a = AggregateMonteCarlo(rows);
  EXPECT_EQ(a.runs, 5);
  EXPECT_EQ(a.successes, 3);
  EXPECT_DOUBLE_EQ(a.success_rate, 0.6);
  EXPECT_EQ(a.success_ci95.low, Wilson95(3, 5).low);
  EXPECT_EQ(a.success_ci95.high, Wilson95(3, 5).high);
  EXPECT_EQ(a.settled_runs, 3);
  EXPECT_EQ(a.median_final_error_max, 0.03);  // NaN sorts last
  EXPECT_EQ(a.median_settling_time_s, 16.0);  // two never: 12 14 16 ∞ ∞
  EXPECT_EQ(a.median_k_mean, 5.0);
  EXPECT_EQ(a.median_eta_mean, 3e-3);
  EXPECT_EQ(a.median_tau_mean_s, 3e-6);
  // One more run that never settles: 3 of 6 never -> no median.
  std::vector<MonteCarloRow> more = rows;
  more.push_back(Row(5, false, 1.0, std::nullopt, 8));
  EXPECT_FALSE(AggregateMonteCarlo(more).median_settling_time_s.has_value());
  EXPECT_EQ(AggregateMonteCarlo({}).runs, 0);
  EXPECT_EQ(AggregateMonteCarlo({}).success_rate, 0.0);
}

// ---- Seeds, shards, settings -----------------------------------------

TEST(MonteCarloRunSeed, DependsOnSeedAndRunOnlyAndFitsJson) {
  // Pinned: the same seed must give the same runs in every version of the
  // file format (docs/contracts.md).
  EXPECT_EQ(MonteCarloRunSeed(1, 0), 3316356330981164ULL);
  std::set<std::uint64_t> seen;
  for (int run = 0; run < 10000; ++run) {
    const std::uint64_t s = MonteCarloRunSeed(1, run);
    EXPECT_LT(s, 1ULL << 53);
    EXPECT_EQ(s, MonteCarloRunSeed(1, run));
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), 10000u);
  for (int run = 0; run < 100; ++run) {
    EXPECT_NE(MonteCarloRunSeed(1, run), MonteCarloRunSeed(2, run));
  }
}

TEST(ShardRunRange, ShardsPartitionTheRunsInContiguousBlocks) {
  for (int runs = 1; runs <= 40; ++runs) {
    for (int count = 1; count <= runs; ++count) {
      int next = 0, smallest = runs, largest = 0;
      for (int index = 1; index <= count; ++index) {
        const MonteCarloRunRange r = ShardRunRange(runs, {index, count});
        EXPECT_EQ(r.first, next) << runs << " " << index << "/" << count;
        EXPECT_GE(r.size(), 1);
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
        next = r.end;
      }
      EXPECT_EQ(next, runs);
      EXPECT_LE(largest - smallest, 1);
    }
  }
  EXPECT_EQ(ShardRunRange(20, {2, 2}).first, 10);
  EXPECT_EQ(ShardRunRange(20, {2, 2}).end, 20);
}

TEST(MonteCarloSettings, BadShardsRunsAndPerturbationsAreRefused) {
  EXPECT_EQ(ParseMonteCarloShard("2/3").index, 2);
  EXPECT_EQ(ParseMonteCarloShard("2/3").count, 3);
  for (const char* bad : {"", "1", "0/2", "3/2", "a/b", "1/2/3", "-1/2", "1/-2",
                          "1/ 2", "1.0/2", "99999999999/99999999999"}) {
    EXPECT_THROW(ParseMonteCarloShard(bad), MonteCarloError) << bad;
  }
  MonteCarloSettings ok;
  ok.runs = 4;
  EXPECT_NO_THROW(ValidateMonteCarloSettings(ok));
  const auto refused = [](MonteCarloSettings s, const std::string& needle) {
    try {
      ValidateMonteCarloSettings(s);
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const MonteCarloError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << e.what();
    }
  };
  MonteCarloSettings s = ok;
  s.runs = 0;
  refused(s, "--runs");
  s.runs = -3;
  refused(s, "--runs");
  s = ok;
  s.perturb = -0.1;
  refused(s, "--perturb");
  s.perturb = kNaN;
  refused(s, "--perturb");
  s.perturb = kInf;
  refused(s, "--perturb");
  s = ok;
  s.shard = {5, 5};  // more shards than runs
  refused(s, "--shard");
  s.shard = {3, 2};
  refused(s, "--shard");
}

// ---- Perturbation ------------------------------------------------------

Scenario Exponential(const std::vector<ScenarioOverride>& overrides = {}) {
  return LoadScenario(
      testing::SourcePath("scenarios/paper/table1-exponential.yaml"),
      overrides);
}

TEST(PerturbScenario, MovesEveryAgentWithinTheDiscAsDocumented) {
  const Scenario base = Exponential();
  const double R = 0.3;
  const std::uint64_t seed = MonteCarloRunSeed(7, 3);
  const Scenario a = PerturbScenario(base, R, seed);
  EXPECT_EQ(a.seed, seed);
  // The documented draw: per agent two outputs of mt19937_64(seed), evaders
  // first, then herders.
  std::mt19937_64 rng(seed);
  const auto uniform = [&rng]() { return (rng() >> 11) * 0x1.0p-53; };
  for (int j = 0; j < base.num_evaders(); ++j) {
    const double r = R * std::sqrt(uniform());
    const double angle = 6.283185307179586 * uniform();
    EXPECT_DOUBLE_EQ(a.evaders[j].position[0],
                     base.evaders[j].position[0] + r * std::cos(angle));
    EXPECT_DOUBLE_EQ(a.evaders[j].position[1],
                     base.evaders[j].position[1] + r * std::sin(angle));
  }
  for (int i = 0; i < base.num_herders(); ++i) {
    const double dx = a.herders[i][0] - base.herders[i][0];
    const double dy = a.herders[i][1] - base.herders[i][1];
    EXPECT_LE(std::hypot(dx, dy), R);
    EXPECT_GT(std::hypot(dx, dy), 0.0);
  }
  // Same seed, same scenario; another seed, other positions; no radius, no
  // change.
  EXPECT_EQ(PerturbScenario(base, R, seed).herders, a.herders);
  EXPECT_NE(PerturbScenario(base, R, seed + 1).herders, a.herders);
  EXPECT_EQ(PerturbScenario(base, 0.0, seed).herders, base.herders);
}

TEST(PerturbScenario, OffsetsAreUniformInTheDisc) {
  // Uniform in a disc of radius R: E[r²] = R²/2, E[cos θ] = E[sin θ] = 0,
  // and a quarter of the points within R/2.
  const Scenario base = Exponential();
  const double R = 0.3;
  double r2 = 0, c = 0, s = 0;
  int inner = 0, count = 0;
  for (int run = 0; run < 2000; ++run) {
    const Scenario p = PerturbScenario(base, R, MonteCarloRunSeed(11, run));
    for (int i = 0; i < p.num_herders(); ++i) {
      const double dx = p.herders[i][0] - base.herders[i][0];
      const double dy = p.herders[i][1] - base.herders[i][1];
      const double r = std::hypot(dx, dy);
      r2 += r * r / (R * R);
      c += dx / r;
      s += dy / r;
      inner += r < R / 2 ? 1 : 0;
      ++count;
    }
  }
  EXPECT_NEAR(r2 / count, 0.5, 0.01);
  EXPECT_NEAR(c / count, 0.0, 0.03);
  EXPECT_NEAR(s / count, 0.0, 0.03);
  EXPECT_NEAR(static_cast<double>(inner) / count, 0.25, 0.015);
}

// ---- Worker processes --------------------------------------------------

TEST(WorkerProcesses, EveryTaskRunsOnceWhateverTheJobs) {
  for (int jobs : {1, 2, 3, 8}) {
    std::vector<int> seen(13, 0);
    RunTasksInWorkerProcesses(
        13, jobs, [](int i) { return std::to_string(i * i) + "\nx"; },
        [&](int i, const std::string& text) {
          ASSERT_GE(i, 0);
          ASSERT_LT(i, 13);
          ++seen[i];
          // In a worker the line break becomes a space.
          EXPECT_EQ(text, std::to_string(i * i) + (jobs > 1 ? " x" : "\nx"));
        });
    for (int n : seen) EXPECT_EQ(n, 1) << "jobs " << jobs;
  }
}

TEST(WorkerProcesses, AFailingOrCrashingTaskStopsTheRunWithItsReason) {
  try {
    RunTasksInWorkerProcesses(
        6, 2,
        [](int i) -> std::string {
          if (i == 3) throw std::runtime_error("no root here");
          return "ok";
        },
        [](int, const std::string&) {});
    ADD_FAILURE() << "no error";
  } catch (const WorkerError& e) {
    EXPECT_NE(std::string(e.what()).find("task 3"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("no root here"), std::string::npos);
  }
  try {
    RunTasksInWorkerProcesses(
        6, 2,
        [](int i) -> std::string {
          if (i == 2) std::abort();
          return "ok";
        },
        [](int, const std::string&) {});
    ADD_FAILURE() << "no error";
  } catch (const WorkerError& e) {
    EXPECT_NE(std::string(e.what()).find("task 2"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("signal"), std::string::npos)
        << e.what();
  }
  // In this process the task's own exception comes through.
  EXPECT_THROW(
      RunTasksInWorkerProcesses(
          3, 1, [](int) -> std::string { throw std::invalid_argument("x"); },
          [](int, const std::string&) {}),
      std::invalid_argument);
}

TEST(WorkerProcesses, ATaskThatNeverReturnsIsStoppedAtItsCpuLimit) {
  for (int jobs : {1, 2}) {
    std::vector<int> results(5, 0), stopped(5, 0);
    WorkerTaskLimit limit;
    limit.cpu_seconds = 1;
    limit.on_limit = [&](int i) { ++stopped[i]; };
    RunTasksInWorkerProcesses(
        5, jobs,
        [](int i) -> std::string {
          if (i == 2) {
            volatile double x = 1.0;
            for (;;) x = x * 1.0000001 + 1e-9;  // a call that never returns
          }
          return "done\n" + std::to_string(i);
        },
        [&](int i, const std::string& text) {
          ++results[i];
          // Even with one job the tasks ran in a worker process.
          EXPECT_EQ(text, "done " + std::to_string(i));
        },
        limit);
    EXPECT_EQ(stopped, (std::vector<int>{0, 0, 1, 0, 0})) << "jobs " << jobs;
    EXPECT_EQ(results, (std::vector<int>{1, 1, 0, 1, 1})) << "jobs " << jobs;
  }
}

// ---- Runs --------------------------------------------------------------

void ExpectSameRow(const MonteCarloRow& a, const MonteCarloRow& b) {
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.final_error_max, b.final_error_max);  // bit for bit
  EXPECT_EQ(a.settling_time_s, b.settling_time_s);
  EXPECT_EQ(a.k_mean, b.k_mean);
  EXPECT_EQ(a.eta_mean, b.eta_mean);
  EXPECT_EQ(a.failures, b.failures);
  // Implicit runs carry their root tracking through the worker processes.
  EXPECT_TRUE(a.root_jump_p95_m.has_value());
  EXPECT_EQ(a.root_jump_p95_m, b.root_jump_p95_m);
  EXPECT_EQ(a.saturated_share, b.saturated_share);
  EXPECT_EQ(a.branch_switches, b.branch_switches);
}

TEST(RunMonteCarlo, RowsDoNotDependOnJobsShardOrNumberOfRuns) {
  // 5 s of the Table I Exponential scenario: short, and still different
  // from run to run.
  const Scenario s = Exponential({{"duration", "5"}});
  MonteCarloSettings settings;
  settings.runs = 6;
  settings.seed = 42;
  settings.perturb = 0.3;
  const MonteCarloResult one = RunMonteCarlo(s, settings, 1);
  ASSERT_EQ(one.rows.size(), 6u);
  EXPECT_EQ(one.solver_name, "lm");
  int progress_calls = 0;
  const MonteCarloResult two = RunMonteCarlo(
      s, settings, 2, [&](const MonteCarloRow&, int done, int total) {
        ++progress_calls;
        EXPECT_EQ(done, progress_calls);
        EXPECT_EQ(total, 6);
      });
  EXPECT_EQ(progress_calls, 6);
  ASSERT_EQ(two.rows.size(), 6u);
  std::set<double> errors;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(one.rows[i].run, i);
    EXPECT_EQ(one.rows[i].seed, MonteCarloRunSeed(42, i));
    ExpectSameRow(one.rows[i], two.rows[i]);
    errors.insert(one.rows[i].final_error_max);
  }
  EXPECT_EQ(errors.size(), 6u) << "the perturbation changes every run";
  // Shards 1/2 and 2/2 hold runs 0-2 and 3-5, the same rows.
  MonteCarloSettings first = settings, second = settings;
  first.shard = {1, 2};
  second.shard = {2, 2};
  const MonteCarloResult a = RunMonteCarlo(s, first, 2);
  const MonteCarloResult b = RunMonteCarlo(s, second, 1);
  ASSERT_EQ(a.rows.size(), 3u);
  ASSERT_EQ(b.rows.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ExpectSameRow(a.rows[i], one.rows[i]);
    ExpectSameRow(b.rows[i], one.rows[3 + i]);
  }
  // A CPU limit no run reaches changes nothing (one job: a worker process).
  MonteCarloSettings limited = settings;
  limited.run_cpu_limit_s = 600;
  const MonteCarloResult l = RunMonteCarlo(s, limited, 1);
  ASSERT_EQ(l.rows.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    ExpectSameRow(l.rows[i], one.rows[i]);
    EXPECT_FALSE(l.rows[i].cpu_limited);
  }
  // Run 4 alone, and as part of a longer experiment.
  ExpectSameRow(RunMonteCarloRun(s, 0.3, 42, 4), one.rows[4]);
  MonteCarloSettings longer = settings;
  longer.runs = 9;
  longer.shard = {2, 3};  // runs 3-5
  const MonteCarloResult c = RunMonteCarlo(s, longer, 2);
  ASSERT_EQ(c.rows.size(), 3u);
  ExpectSameRow(c.rows[1], one.rows[4]);
}

TEST(RunMonteCarlo, RefusesBadInputBeforeAnyRun) {
  const Scenario s = Exponential({{"duration", "1"}});
  MonteCarloSettings settings;
  settings.runs = 2;
  EXPECT_THROW(RunMonteCarlo(s, settings, 0), MonteCarloError);
  settings.runs = 0;
  EXPECT_THROW(RunMonteCarlo(s, settings, 2), MonteCarloError);
  settings.runs = 2;
  settings.run_cpu_limit_s = -1;
  try {
    RunMonteCarlo(s, settings, 2);
    ADD_FAILURE() << "accepted";
  } catch (const MonteCarloError& e) {
    EXPECT_NE(std::string(e.what()).find("--run-cpu-limit"), std::string::npos)
        << e.what();
  }
  settings.run_cpu_limit_s = 0;
  // An option the solver rejects is a ScenarioError naming the field.
  const Scenario bad = Exponential({{"solver.options.lm.lambda", "-1"}});
  try {
    RunMonteCarlo(bad, settings, 2);
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "solver.options.lm.lambda");
  }
}

}  // namespace
}  // namespace herdbench
