// PerSolveStats (bench/suite/per_solve_stats.h): the per-solve counters of
// the replay, scaling and direct/wrapped families, on crafted reports and
// times.
//
// SetCounters only writes into a benchmark::State, which only Google
// Benchmark can construct; so each case registers a one-iteration benchmark
// that feeds the crafted solves to a PerSolveStats, runs it in-process and
// reads the counters back through a reporter.
#include "bench/suite/per_solve_stats.h"

#include <benchmark/benchmark.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace herdbench::bench {
namespace {

/// Keeps the user counters of every run it is given.
class CounterCapture : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      ++runs_;
      errored_ |= run.error_occurred;
      for (const auto& [key, counter] : run.counters) {
        counters_[key] = counter.value;
      }
    }
  }
  int runs() const { return runs_; }
  bool errored() const { return errored_; }
  const std::map<std::string, double>& counters() const { return counters_; }

 private:
  int runs_ = 0;
  bool errored_ = false;
  std::map<std::string, double> counters_;
};

struct Solve {
  SolveStatus status;
  int iterations, residual_evals, jacobian_evals;
  double tau;
};

SolveReport MakeReport(const Solve& s) {
  SolveReport r;
  r.status = s.status;
  r.iterations = s.iterations;
  r.residual_evaluations = s.residual_evals;
  r.jacobian_evaluations = s.jacobian_evals;
  r.solve_time_s = 1.0;  // must not matter: tau is passed separately
  return r;
}

/// The counters PerSolveStats::SetCounters sets after `reports` (each with
/// tau = 1 us).
std::map<std::string, double> CountersOfReports(
    const std::vector<SolveReport>& reports) {
  static int next_id = 0;
  const std::string name =
      "per_solve_reports_test_" + std::to_string(next_id++);
  benchmark::RegisterBenchmark(name.c_str(), [reports](
                                                 benchmark::State& state) {
    PerSolveStats stats;
    for (auto _ : state) {
      for (const SolveReport& r : reports) stats.Add(r, 1e-6);
    }
    stats.SetCounters(state);
  })->Iterations(1);
  CounterCapture capture;
  benchmark::RunSpecifiedBenchmarks(&capture, "^" + name + "(/|$)");
  benchmark::ClearRegisteredBenchmarks();
  return capture.counters();
}

/// The counters PerSolveStats::SetCounters sets after `solves`.
std::map<std::string, double> CountersAfter(const std::vector<Solve>& solves) {
  static int next_id = 0;
  const std::string name = "per_solve_stats_test_" + std::to_string(next_id++);
  benchmark::RegisterBenchmark(name.c_str(), [solves](benchmark::State& state) {
    PerSolveStats stats;
    for (auto _ : state) {
      for (const Solve& s : solves) stats.Add(MakeReport(s), s.tau);
    }
    stats.SetCounters(state);
  })->Iterations(1);
  CounterCapture capture;
  const std::size_t ran =
      benchmark::RunSpecifiedBenchmarks(&capture, "^" + name + "(/|$)");
  benchmark::ClearRegisteredBenchmarks();
  EXPECT_EQ(ran, 1u);
  EXPECT_EQ(capture.runs(), 1);
  EXPECT_FALSE(capture.errored());
  return capture.counters();
}

double At(const std::map<std::string, double>& counters,
          const std::string& key) {
  const auto it = counters.find(key);
  EXPECT_NE(it, counters.end()) << "no counter " << key;
  return it == counters.end() ? -1.0 : it->second;
}

constexpr double kUs = 1e-6;

TEST(PerSolveStats, CountsSolves) {
  PerSolveStats stats;
  stats.Reserve(10);
  EXPECT_EQ(stats.solves(), 0u);
  stats.Add(MakeReport({SolveStatus::kConverged, 1, 2, 1, kUs}), kUs);
  stats.Add(MakeReport({SolveStatus::kStalled, 1, 2, 1, kUs}), kUs);
  EXPECT_EQ(stats.solves(), 2u);
}

TEST(PerSolveStats, MeansPerSolveAndSuccessRate) {
  const auto c = CountersAfter({
      {SolveStatus::kConverged, 2, 3, 2, 1 * kUs},
      {SolveStatus::kMaxIterations, 4, 5, 4, 7 * kUs},
      {SolveStatus::kConverged, 9, 10, 9, 3 * kUs},
  });
  EXPECT_DOUBLE_EQ(At(c, "solver_iterations"), 5.0);
  EXPECT_DOUBLE_EQ(At(c, "residual_evals"), 6.0);
  EXPECT_DOUBLE_EQ(At(c, "jacobian_evals"), 5.0);
  EXPECT_DOUBLE_EQ(At(c, "success_rate"), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(At(c, "solves"), 3.0);
  EXPECT_NEAR(At(c, "tau_mean"), 11.0 / 3.0 * kUs, 1e-18);
  // Odd count, given unsorted: the middle one.
  EXPECT_DOUBLE_EQ(At(c, "tau_median"), 3 * kUs);
  // exp(mean(log(tau + 10 us))) - 10 us, the unconverged solve at the 1 s
  // failure cost: shifted times 11 us, 1 s + 10 us, 13 us.
  const double expected =
      std::cbrt(11 * kUs * (1.0 + 10 * kUs) * 13 * kUs) - 10 * kUs;
  EXPECT_NEAR(At(c, "tau_sgm"), expected, 1e-12);
}

TEST(PerSolveStats, SetsExactlyTheDocumentedCounters) {
  const auto c = CountersAfter({{SolveStatus::kConverged, 1, 1, 1, kUs}});
  std::vector<std::string> keys;
  for (const auto& [key, value] : c) keys.push_back(key);
  // The report's solve with no stopped_by set gets the base's label from
  // its status only inside RootSolver::Solve; a bare report is "not_run".
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "jacobian_evals", "residual_evals", "solver_iterations",
                      "solves", "status:converged", "stopped_by:not_run",
                      "success_rate", "tau_mean", "tau_median", "tau_sgm"}));
}

TEST(PerSolveStats, SharesOfStoppingTestsAndStatuses) {
  SolveReport a;
  a.status = SolveStatus::kConverged;
  a.stopped_by = StopTest::kResidual;
  SolveReport b;
  b.status = SolveStatus::kStalled;
  b.stopped_by = StopTest::kLibrary;
  b.native_message = "KIN_LINESEARCH_NONCONV";
  const auto c = CountersOfReports({a, a, a, b});
  EXPECT_DOUBLE_EQ(At(c, "stopped_by:residual"), 0.75);
  EXPECT_DOUBLE_EQ(At(c, "stopped_by:KIN_LINESEARCH_NONCONV"), 0.25);
  EXPECT_DOUBLE_EQ(At(c, "status:converged"), 0.75);
  EXPECT_DOUBLE_EQ(At(c, "status:stalled"), 0.25);
}

TEST(PerSolveStats, MedianOfAnEvenCountAveragesTheMiddlePair) {
  const auto c = CountersAfter({
      {SolveStatus::kConverged, 1, 1, 1, 4 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 1 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 10 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 2 * kUs},
  });
  EXPECT_DOUBLE_EQ(At(c, "tau_median"), 3 * kUs);
  EXPECT_DOUBLE_EQ(At(c, "tau_mean"), 4.25 * kUs);
  EXPECT_DOUBLE_EQ(At(c, "success_rate"), 1.0);
}

TEST(PerSolveStats, ShiftedGeometricMeanDampsTheFastestSolves) {
  // Shifted times 10 us and 40 us: geometric mean 20 us, so SGM = 10 us,
  // below the 15 us mean.
  const auto c = CountersAfter({
      {SolveStatus::kConverged, 1, 1, 1, 0.0},
      {SolveStatus::kConverged, 1, 1, 1, 30 * kUs},
  });
  EXPECT_NEAR(At(c, "tau_sgm"), 10 * kUs, 1e-15);
  EXPECT_DOUBLE_EQ(At(c, "tau_mean"), 15 * kUs);
  EXPECT_DOUBLE_EQ(At(c, "tau_median"), 15 * kUs);
}

TEST(PerSolveStats, AFastFailureCountsAtTheFailureCost) {
  // A backend that gives up after 1 us is not faster than one that solves
  // in 100 us: the failure counts at 1 s.
  const auto fails_fast = CountersAfter({
      {SolveStatus::kStalled, 1, 1, 1, 1 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 1 * kUs},
  });
  const auto solves = CountersAfter({
      {SolveStatus::kConverged, 1, 1, 1, 100 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 100 * kUs},
  });
  EXPECT_GT(At(fails_fast, "tau_sgm"), At(solves, "tau_sgm"));
  EXPECT_DOUBLE_EQ(At(fails_fast, "tau_median"), 1 * kUs);  // raw times kept
}

TEST(PerSolveStats, ShiftedGeometricMeanOfEqualTimesIsThatTime) {
  const auto c = CountersAfter({
      {SolveStatus::kConverged, 1, 1, 1, 250 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 250 * kUs},
      {SolveStatus::kConverged, 1, 1, 1, 250 * kUs},
  });
  EXPECT_NEAR(At(c, "tau_sgm"), 250 * kUs, 1e-15);
}

TEST(PerSolveStats, ZeroTimesGiveZeroShiftedGeometricMean) {
  const auto c = CountersAfter({{SolveStatus::kConverged, 1, 1, 1, 0.0}});
  EXPECT_NEAR(At(c, "tau_sgm"), 0.0, 1e-18);
}

TEST(PerSolveStats, OnlyConvergedSolvesCountAsSuccess) {
  const auto c = CountersAfter({
      {SolveStatus::kStalled, 3, 4, 3, kUs},
      {SolveStatus::kNumericalFailure, 3, 4, 3, kUs},
      {SolveStatus::kEvaluationFailed, 3, 4, 3, kUs},
      {SolveStatus::kTimeLimit, 3, 4, 3, kUs},
      {SolveStatus::kNotRun, 0, 0, 0, kUs},
  });
  EXPECT_DOUBLE_EQ(At(c, "success_rate"), 0.0);
  EXPECT_DOUBLE_EQ(At(c, "solver_iterations"), 12.0 / 5.0);
  EXPECT_DOUBLE_EQ(At(c, "residual_evals"), 16.0 / 5.0);
}

TEST(PerSolveStats, NoSolvesSetNoCounters) {
  EXPECT_TRUE(CountersAfter({}).empty());
}

}  // namespace
}  // namespace herdbench::bench
