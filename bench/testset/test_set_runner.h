#pragma once

// Runs one backend under one settings profile over (part of) a test set and
// summarises the outcome: the core of the testset/<backend>/<profile>
// benchmark family, kept free of Google Benchmark so it can be tested
// directly.
//
// Protocol (the comparison's): every backend stops on ||h||_2 <=
// residual_tolerance (1e-3 m/s), step tolerance 1e-6 m, k_max removed
// (iteration_cap, 1000), a wall-time limit per solve (time_limit_s, 1 s),
// each solve cold (ResetWarmState) from the problem's u0. Solved = the
// harness's verdict (status converged, ||h|| recomputed). A backend that
// cannot take a size (a wide herd for a square-only backend) marks those
// problems not applicable; they are neither solved nor failed.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "bench/testset/test_set.h"
#include <herdbench/solvers/root_solver.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench::testset {

/// Shifts of the shifted geometric means exp(mean(log(v + s))) - s:
/// 10 us for times (as in Mittelmann's benchmarks) and 1 iteration. Every
/// family that reports a shifted geometric mean of time uses kTimeShift and
/// counts an unsolved problem at kUnsolvedTime (the test set's per-solve
/// limit), so a backend that fails fast does not look fast.
inline constexpr double kTimeShift = 1e-5;
inline constexpr double kUnsolvedTime = 1.0;
inline constexpr double kIterationShift = 1.0;

struct RunSettings {
  std::string solver;
  SettingsProfile profile = SettingsProfile::kWarmStart;
  double residual_tolerance = 1e-3;
  double step_tolerance = 1e-6;
  int iteration_cap = 1000;
  /// Per-solve limit; a failed solve enters the time means at this value.
  double time_limit_s = kUnsolvedTime;
};

struct ProblemResult {
  int index = 0;  ///< TestProblem::index
  bool applicable = true;
  bool solved = false;
  double time_s = 0;   ///< the solve call (median over passes in the family)
  int iterations = 0;  ///< as the backend counts them
  /// The solve stopped on time_limit_s: its verdict depends on the machine's
  /// speed and load, not only on the algorithm.
  bool time_limited = false;
  /// Quality of the returned point (solvers/solution_quality.h), measured
  /// outside the timing: ||h||_2, ||J_u^T h||_2 and ||u - u0||_2. NaN when
  /// not applicable, not measurable, or read from a label written before
  /// they were recorded.
  double residual_norm = std::numeric_limits<double>::quiet_NaN();
  double stationarity = std::numeric_limits<double>::quiet_NaN();
  double step_from_start = std::numeric_limits<double>::quiet_NaN();
};

/// Backends are set up once per size (outside any timing); RunPass solves
/// every selected problem once.
class TestSetRunner {
 public:
  /// `indices`: the problems to run (empty = all). Throws
  /// std::invalid_argument for an unknown backend or bad options, and
  /// std::runtime_error with "<name>: not built in" for an unavailable one.
  TestSetRunner(const TestSet& set, std::vector<int> indices,
                const RunSettings& settings);
  ~TestSetRunner();

  /// Solves each selected problem once from its u0; results in selection
  /// order. Returns the summed solve time of the pass.
  double RunPass(std::vector<ProblemResult>* results);

  const std::vector<int>& indices() const { return indices_; }
  const std::string& library_version() const { return library_version_; }

 private:
  struct Slot;
  const TestSet& set_;
  std::vector<int> indices_;
  std::vector<std::unique_ptr<Slot>> slots_;  // one per selected problem
  std::vector<std::unique_ptr<RootSolver>> solvers_;  // one per size
  std::string library_version_;
};

/// Aggregate of a group of problems (one class, or all).
struct ClassStats {
  int problems = 0;        ///< in the group
  int not_applicable = 0;  ///< the backend cannot take them
  int applicable = 0;
  int solved = 0;
  /// solved / applicable (0 when nothing is applicable).
  double success_rate = 0;
  /// SGM of time over the applicable problems, a failure entering at the
  /// time limit; and over the solved ones only (0 when none).
  double sgm_time_s = 0;
  double sgm_time_solved_s = 0;
  /// SGM of iterations, a failure entering at the iteration cap.
  double sgm_iterations = 0;
  /// SGM of the returned ||h||_2 over the applicable problems whose
  /// residual was measured (QualityStats, bench/testset/quality_stats.h), and the
  /// medians over the unsolved ones of ||h||_2 and ||J_u^T h||_2 and over
  /// all applicable ones of ||u - u0||_2 (NaN when there are none).
  double sgm_residual = 0;
  double median_residual_unsolved = std::numeric_limits<double>::quiet_NaN();
  double median_stationarity_unsolved =
      std::numeric_limits<double>::quiet_NaN();
  double median_step_from_start = std::numeric_limits<double>::quiet_NaN();
};

double ShiftedGeometricMean(const std::vector<double>& values, double shift);

/// Summary of the results whose problems pass `keep` (null: all).
ClassStats Summarise(const TestSet& set,
                     const std::vector<ProblemResult>& results,
                     const RunSettings& settings,
                     bool (*keep)(const TestProblem&, const void*) = nullptr,
                     const void* context = nullptr);

}  // namespace herdbench::testset
