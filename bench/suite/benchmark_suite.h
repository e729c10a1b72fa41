#pragma once

// The Google Benchmark suite of herdbench (docs/benchmarks.md), registered
// programmatically. Families and names (the names are a contract: the report
// and the regression gate parse them):
//
//   closed_loop/<scenario>/implicit/<solver>/<profile>/T:<ms>
//       Table II: one whole closed-loop run per iteration (Build + simulate
//       + metrics) with the comparison's protocol: k_max removed (capped at
//       SuiteConfig::iteration_cap), residual tolerance 1e-3 m/s, epsilon
//       1e-6, every backend stopping on the residual test, under each
//       settings profile (warm-start, library-defaults).
//   closed_loop/<scenario>/explicit/<integrator>/T:<ms>,
//   closed_loop/fig4-time-varying/implicit/lm/T:10
//       the explicit design and the paper's Fig. 4 run as the scenario files
//       give them (the paper's protocol).
//   replay/<scenario>/<solver>/<profile>
//       every backend solves the same recorded (x_k, u_k) sequence of a
//       reference run with the comparison's tolerances; manual time = the
//       solve calls only.
//   jacobian/<model>/<method>/m:<m>,n:<n>
//       one f, df/du, df/dx evaluation per iteration.
//   scaling/<solver>/m:<m>,n:<n>
//       seeded random herds with a root near the start; manual time.
//   qp/barrier/<qp-solver>/N:<n>
//       one single-integrator barrier certificate (QP set-up and solve) per
//       iteration on seeded random clustered configurations of N robots.
//   floor/<path>/m:<m>,n:<n>
//       one h + J_u evaluation plus one dense solve of that size by each
//       linear-algebra path; the fastest path is the floor the report sets
//       every backend's per-iteration cost against.
//   closed_loop/robotarium/<exp>/explicit/euler/T:33,
//   closed_loop/robotarium/<exp>/implicit/<solver>/warm-start/T:33
//       the Robotarium emulation of the paper's Sec. V (unicycles, arena,
//       barrier certificates) as scenarios/robotarium/ gives it.
//   direct/<backend>/<scenario>, wrapped/<backend>/<scenario>
//       the same library called directly vs through RootSolver, same
//       problems, same budgets (wrapper overhead).
//   montecarlo/<scenario>/implicit/<solver>/<profile>,
//   montecarlo/<scenario>/explicit/<integrator>,
//   tracking/<scenario>/implicit/<solver>/<predictor>/<step_limit>,
//   tracking/<scenario>/explicit/euler, tracking/<scenario>/recommended
//       N closed-loop runs from perturbed initial positions (Table II's
//       protocol at T = 10 ms; explicit runs as the scenario file says):
//       success rate with its Wilson interval, medians.
//   testset/<solver>/<profile>
//       every problem of the herd-v1 test set once per pass, cold from its
//       warm start, with the comparison's tolerances; manual time.
//
// <scenario> is the scenario's file stem (e.g. table1-inverse). Counters are
// in SI units (seconds, metres); every benchmark of a family reports the same
// counter names, and a backend that fails reports its failure in counters
// (success = 0), never by disappearing. SkipWithError is kept for
// infrastructure problems (a backend not built in, a size it cannot take).

#include <string>
#include <utility>
#include <vector>

#include <herdbench/control/controller_choices.h>
#include <herdbench/solvers/eigen_hybrid_root_solver.h>

namespace herdbench::bench {

struct SuiteConfig {
  /// Fewer repetitions and sizes (`herdbench run --quick`).
  bool quick = false;
  /// Repetitions of each per-solve benchmark (replay, jacobian, scaling,
  /// direct/wrapped), >= 1.
  int repetitions = 3;
  /// Repetitions of each closed-loop benchmark (one run each), >= 1.
  int closed_loop_repetitions = 3;
  /// Google Benchmark min time (seconds) of the fast, per-solve families.
  double min_time = 0.2;
  /// Safety cap on iterations per solve where the protocol removes k_max
  /// (Table II closed loops, replay, scaling): not a k_max (the scenario's
  /// solver.k_max, sim/scenario/scenario.h), but the max_iterations those solves get
  /// instead, high enough that the residual test decides.
  int iteration_cap = 1000;
  /// The comparison's convergence test ||h||_2 <= residual_tolerance (m/s)
  /// and step tolerance (m) for Table II, replay and scaling: tight enough
  /// that eta is on the paper's scale, epsilon small so the residual binds.
  /// The comparison's own protocol (recorded in the results' context), not
  /// the scenario defaults: the closed loops get it as overrides of
  /// solver.residual_tolerance and solver.step_tolerance
  /// (bench/suite/comparison_overrides.cc).
  double residual_tolerance = 1e-3;
  double step_tolerance = 1e-6;
  /// replay/: solve every replay_stride-th recorded sample (1 = all 2000).
  int replay_stride = 1;
  /// Backends to benchmark (default: every registered one).
  std::vector<std::string> solvers;
  /// Backends whose closed-loop and replay benchmarks run one repetition
  /// only: one Ipopt closed loop or replay pass takes 10-80 s here, and the
  /// deterministic counters are the same in every repetition.
  std::vector<std::string> single_repetition_solvers = {"ipopt"};

  /// montecarlo/: runs of every row (50 full, 10 quick), the radius of
  /// the initial-position perturbation (m), the experiment's seed and the
  /// worker processes (0: one per CPU).
  int montecarlo_runs = 50;
  double montecarlo_perturb = 0.3;
  unsigned long long montecarlo_seed = 1;
  int montecarlo_jobs = 0;
  /// CPU seconds one Monte Carlo run may use before it is stopped and
  /// counted as failed (MonteCarloSettings::run_cpu_limit_s): NLopt 2.7.1's
  /// SLSQP under its library defaults can loop inside one call without
  /// calling back (seen under gdb on the Exponential herd: no callback in
  /// 20 s of a run minutes old), which no time limit of the solver stops.
  /// The slowest rows whose runs return (Ipopt) averaged 22-78 CPU s per
  /// run on the reference machine.
  int montecarlo_run_cpu_limit_s = 240;
  /// Monte Carlo rows not run: every row of the family has the same N and
  /// the same seeds (runs 0..N-1 of montecarlo_seed), so a row whose runs
  /// cost far more than the family's budget is left out (reported as not
  /// run, with the reason) instead of run at a smaller N. solver "ipopt":
  /// one perturbed Table I run costs tens to hundreds of CPU seconds
  /// (measured with the family's cpu_time_per_run); NLopt's SLSQP, with no
  /// bounds on u under either profile, has runs that loop inside one
  /// library call until the CPU limit stops them (seen on the perturbed
  /// Exponential herd under warm-start once its box was removed).
  struct MonteCarloNotRun {
    const char* solver;
    const char* profile;  ///< "" = both profiles
    const char* reason;
  };
  std::vector<MonteCarloNotRun> montecarlo_not_run = {
      {"ipopt", "",
       "one perturbed run costs tens to hundreds of CPU seconds: N runs "
       "exceed the family's time budget"},
      {"nlopt-slsqp", "",
       "some runs loop inside one NLopt call until the CPU limit per run "
       "stops them (under both profiles since neither bounds the unknowns): "
       "N runs exceed the family's time budget"},
  };
  /// The reason a row is not run, or "" when it runs.
  std::string MonteCarloNotRunReason(const std::string& solver,
                                     const std::string& profile) const {
    for (const MonteCarloNotRun& c : montecarlo_not_run) {
      if (solver == c.solver && (*c.profile == 0 || profile == c.profile)) {
        return c.reason;
      }
    }
    return "";
  }
  /// The success rate against the perturbation radius: these radii (m,
  /// besides montecarlo_perturb), for the explicit design (euler) and the
  /// three fastest implicit backends of the committed replay (warm-start
  /// SGM time on the Inverse herd), warm-start, same N and seeds.
  std::vector<double> montecarlo_sweep_radii = {0.05, 0.1, 0.2};
  std::vector<std::string> montecarlo_sweep_solvers = {"lm-adaptive", "kinsol",
                                                       "ceres-tiny"};
  /// tracking/ (full mode only): the root-tracking grid, N runs per row at
  /// montecarlo_perturb with montecarlo_seed, on the scenario files as
  /// written (k_max 20, epsilon 1 mm) with the solver, predictor and step
  /// limit set; every step limit a backend can take (bounds for
  /// reachable-box, tall systems for penalty, at their defaults kappa = 1
  /// and mu = 1e-2); plus the explicit design (euler), the multi-start
  /// reference (predictor nearest, tracking_reference_solver) and the
  /// recommended scenarios/tracking/ files. N = 100: the goal's Wilson
  /// bound of 0.90 at a 0.95 rate needs it.
  int tracking_runs = 100;
  std::vector<std::string> tracking_solvers = {
      "lm-adaptive", "ceres-tiny",
      std::string(EigenHybridBackendDescriptor().name), "lm"};
  std::vector<std::string> tracking_predictors = {"herders", "tangent",
                                                  "quadratic"};
  std::string tracking_reference_solver = "lm-adaptive";
  /// The recommended tracked configuration (the grid's best on both herds
  /// in the committed measurements; scenarios/tracking/ holds the same,
  /// which a test checks), also run on every Robotarium experiment.
  std::vector<std::pair<std::string, std::string>> tracking_recommended = {
      {"solver.name", "lm"},
      {"controller.predictor", "herders"},
      {"controller.step_limit", "penalty"},
      {"controller.penalty_weight", "0.003"}};
  /// Table II closed loops not run in --quick (registered, reported as not
  /// run with the reason): one Ipopt closed loop at T = 10 ms took 9-95 s on
  /// the reference machine (2000 solves; 94 s under library-defaults on the
  /// Inverse herd), more than half of a quick run's wall time. The full
  /// suite runs them all.
  struct QuickSkippedClosedLoop {
    const char* solver;
    int T_ms;
  };
  std::vector<QuickSkippedClosedLoop> quick_skipped_closed_loops = {
      {"ipopt", 10}};
  /// Whether closed_loop/.../implicit/<solver>/<profile>/T:<T_ms> is left
  /// out of this run.
  bool SkipsClosedLoop(const std::string& solver, int T_ms) const {
    if (!quick) return false;
    for (const QuickSkippedClosedLoop& c : quick_skipped_closed_loops) {
      if (solver == c.solver && T_ms == c.T_ms) return true;
    }
    return false;
  }

  /// Repetitions of a closed-loop or replay benchmark of `solver`.
  int RepetitionsOf(const std::string& solver, int repetitions) const {
    for (const std::string& slow : single_repetition_solvers) {
      if (slow == solver) return 1;
    }
    return repetitions;
  }
};

/// The default configuration of a full or a quick run.
SuiteConfig DefaultSuiteConfig(bool quick);

/// One configuration of the root-tracking grid.
struct TrackingConfiguration {
  std::string solver, predictor;
  StepLimit step_limit = StepLimit::kNone;
};
/// The grid of the tracking/ family: tracking_solvers (those in `solvers`
/// and built in) x tracking_predictors x every step limit the backend can
/// take (TakesStepLimit), in that order.
std::vector<TrackingConfiguration> TrackingGrid(const SuiteConfig& config);

/// Registers every family; returns the number of benchmarks registered.
int RegisterSuite(const SuiteConfig& config);

// One per family (each returns how many it registered).
int RegisterClosedLoopBenchmarks(const SuiteConfig& config);
int RegisterReplayBenchmarks(const SuiteConfig& config);
int RegisterJacobianBenchmarks(const SuiteConfig& config);
int RegisterScalingBenchmarks(const SuiteConfig& config);
int RegisterDirectCallBenchmarks(const SuiteConfig& config);
/// qp/barrier/<qp-solver>/N:<n> (qp_barrier_benchmarks.cc).
int RegisterQpBarrierBenchmarks(const SuiteConfig& config);
int RegisterFloorBenchmarks(const SuiteConfig& config);

/// The herd sizes (m evaders, n herders) of the scaling and floor families:
/// square first, then wide.
std::vector<std::pair<int, int>> ScalingSizes(const SuiteConfig& config);
int RegisterMonteCarloBenchmarks(const SuiteConfig& config);
/// tracking/ (montecarlo_benchmarks.cc); none in quick mode.
int RegisterTrackingBenchmarks(const SuiteConfig& config);
int RegisterRobotariumBenchmarks(const SuiteConfig& config);
int RegisterTestSetBenchmarks(const SuiteConfig& config);

/// Adds the environment to the JSON context (commit, compiler and flags,
/// build type, CPU model, machine slug, every backend's library version,
/// suite configuration).
void AddSuiteContext(const SuiteConfig& config);

/// A stable slug of the CPU model and core count, e.g.
/// "intel-xeon-platinum-8272cl-2c" (results/<machine>/).
std::string MachineSlug();
/// The CPU model name from /proc/cpuinfo ("unknown" if unreadable).
std::string CpuModel();

/// The commit the suite was built from ("-dirty" when tracked files
/// differed), "unknown" outside a git checkout.
std::string GitCommit();

/// Formats a sample time in ms for names ("10", "100", "2.5").
std::string FormatMilliseconds(double seconds);

}  // namespace herdbench::bench
