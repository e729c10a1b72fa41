#pragma once

// The names of the comparison's benchmarks and of the counters that the
// suite writes and the report reads: one definition for both, so the two
// cannot drift apart. Names are a contract (docs/benchmarks.md).

#include <string>

#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::bench_names {

/// The settings profiles in report order (solver.profile values).
inline const char* const kProfiles[] = {"warm-start", "library-defaults"};

/// The family prefixes, for readers that select a family by name.
inline constexpr char kClosedLoopFamily[] = "closed_loop/";
inline constexpr char kRobotariumFamily[] = "closed_loop/robotarium/";
inline constexpr char kReplayFamily[] = "replay/";
inline constexpr char kJacobianFamily[] = "jacobian/";
inline constexpr char kScalingFamily[] = "scaling/";
inline constexpr char kDirectFamily[] = "direct/";
inline constexpr char kWrappedFamily[] = "wrapped/";
inline constexpr char kQpBarrierFamily[] = "qp/barrier/";
inline constexpr char kFloorFamily[] = "floor/";
inline constexpr char kMonteCarloFamily[] = "montecarlo/";
inline constexpr char kTestSetFamily[] = "testset/";
inline constexpr char kTrackingFamily[] = "tracking/";

/// tracking/<scenario>/implicit/<solver>/<predictor>/<step_limit>: a Monte
/// Carlo row of the root-tracking grid (the scenario file as written, with
/// the solver, controller.predictor and controller.step_limit set).
inline std::string TrackingImplicit(const std::string& scenario,
                                    const std::string& solver,
                                    const std::string& predictor,
                                    const std::string& step_limit) {
  return kTrackingFamily + scenario + "/implicit/" + solver + "/" + predictor +
         "/" + step_limit;
}
/// tracking/<scenario>/explicit/<integrator>: the explicit anchor, same N.
inline std::string TrackingExplicit(const std::string& scenario,
                                    const std::string& integrator) {
  return kTrackingFamily + scenario + "/explicit/" + integrator;
}
/// tracking/<scenario>/closed_loop/<solver>/<predictor>/<step_limit>: one
/// unperturbed closed loop (Table II's experiment at the file's T) of a
/// grid configuration.
inline std::string TrackingClosedLoop(const std::string& scenario,
                                      const std::string& solver,
                                      const std::string& predictor,
                                      const std::string& step_limit) {
  return kTrackingFamily + scenario + "/closed_loop/" + solver + "/" +
         predictor + "/" + step_limit;
}
/// tracking/robotarium/<experiment>/<solver>/recommended: a Robotarium
/// experiment with the recommended tracked configuration (SuiteConfig),
/// whose backend is <solver>.
inline std::string TrackingRobotarium(const std::string& experiment,
                                      const std::string& solver) {
  return std::string(kTrackingFamily) + "robotarium/" + experiment + "/" +
         solver + "/recommended";
}
/// tracking/replay/<scenario>/<solver>/<step_limit>: the replay's recorded
/// sequence (mid level, warm-start) with every solve under a step limit.
inline std::string TrackingReplay(const std::string& scenario,
                                  const std::string& solver,
                                  const std::string& step_limit) {
  return std::string(kTrackingFamily) + "replay/" + scenario + "/" + solver +
         "/" + step_limit;
}
/// tracking/<scenario>/recommended: scenarios/tracking/<scenario>.yaml.
inline std::string TrackingRecommended(const std::string& scenario) {
  return kTrackingFamily + scenario + "/recommended";
}

/// closed_loop/<scenario>/explicit/<integrator>/T:<ms>.
inline std::string ClosedLoopExplicit(const std::string& scenario,
                                      const std::string& integrator, int T_ms) {
  return kClosedLoopFamily + scenario + "/explicit/" + integrator +
         "/T:" + std::to_string(T_ms);
}

/// closed_loop/<scenario>/implicit/<solver>/T:<ms>: an implicit closed loop
/// outside the comparison, without a profile (Fig. 4's time-varying run).
inline std::string ClosedLoopImplicit(const std::string& scenario,
                                      const std::string& solver, int T_ms) {
  return kClosedLoopFamily + scenario + "/implicit/" + solver +
         "/T:" + std::to_string(T_ms);
}

/// jacobian/<model>/<method>/m:<m>,n:<n>.
inline std::string Jacobian(const std::string& model, const std::string& method,
                            int m, int n) {
  return kJacobianFamily + model + "/" + method + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}

/// scaling/<solver>/m:<m>,n:<n>.
inline std::string Scaling(const std::string& solver, int m, int n) {
  return kScalingFamily + solver + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}

/// direct/<backend>/<scenario> and wrapped/<backend>/<scenario>: the same
/// solves through the library itself and through herdbench's wrapper.
inline std::string DirectCall(const std::string& backend,
                              const std::string& scenario) {
  return kDirectFamily + backend + "/" + scenario;
}
inline std::string WrappedCall(const std::string& backend,
                               const std::string& scenario) {
  return kWrappedFamily + backend + "/" + scenario;
}

/// closed_loop/<scenario>/implicit/<solver>/<profile>/T:<ms>: Table II.
inline std::string TableII(const std::string& scenario,
                           const std::string& solver,
                           const std::string& profile, int T_ms) {
  return "closed_loop/" + scenario + "/implicit/" + solver + "/" + profile +
         "/T:" + std::to_string(T_ms);
}

/// replay/<scenario>/<solver>/<profile>/<level> (kAccuracyLevels); an
/// empty level gives the name of files written before the levels.
inline std::string Replay(const std::string& scenario,
                          const std::string& solver, const std::string& profile,
                          const std::string& level) {
  return "replay/" + scenario + "/" + solver + "/" + profile +
         (level.empty() ? "" : "/" + level);
}

/// qp/barrier/<qp-solver>/N:<n>: one barrier certificate per iteration.
inline std::string QpBarrier(const std::string& qp_solver, int robots) {
  return "qp/barrier/" + qp_solver + "/N:" + std::to_string(robots);
}
/// floor/<path>/m:<m>,n:<n>: one h + J_u evaluation and one dense solve of
/// a herd of m evaders and n herders by one linear-algebra path.
inline std::string Floor(const std::string& path, int m, int n) {
  return "floor/" + path + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}
/// The floor path that only evaluates (no solve): never the floor itself.
inline const char kFloorEvaluationPath[] = "evaluation";
/// montecarlo/<scenario>/implicit/<solver>/<profile>: Monte Carlo closed
/// loops with the comparison's protocol at T = 10 ms.
inline std::string MonteCarloImplicit(const std::string& scenario,
                                      const std::string& solver,
                                      const std::string& profile) {
  return "montecarlo/" + scenario + "/implicit/" + solver + "/" + profile;
}

/// montecarlo/<scenario>/explicit/<integrator>.
inline std::string MonteCarloExplicit(const std::string& scenario,
                                      const std::string& integrator) {
  return "montecarlo/" + scenario + "/explicit/" + integrator;
}

/// A Monte Carlo row at another perturbation radius than the family's
/// default: the row's name + "/perturb:<radius in m>" (e.g. "perturb:0.05").
inline std::string AtPerturbation(const std::string& row_name,
                                  const std::string& radius_text) {
  return row_name + "/perturb:" + radius_text;
}

/// The explicit design's integrators in report order.
inline const char* const kIntegrators[] = {"euler", "rk4", "adaptive"};
/// The accuracy levels of the test set: the convergence test ||h||_2 <=
/// residual_tolerance (m/s) with the step tolerance (m) that keeps it the
/// binding test. "mid" is the comparison's protocol of every other family.
struct AccuracyLevel {
  const char* name;
  double residual_tolerance;
  double step_tolerance;
};
inline constexpr AccuracyLevel kAccuracyLevels[] = {
    {"low", 1e-2, 1e-4}, {"mid", 1e-3, 1e-6}, {"high", 1e-6, 1e-9}};
inline constexpr char kDefaultLevel[] = "mid";

/// testset/<solver>/<profile>/<level>: the herd-v1 test set
/// (docs/testset.md) at one accuracy level.
inline std::string TestSet(const std::string& solver,
                           const std::string& profile,
                           const std::string& level = kDefaultLevel) {
  return "testset/" + solver + "/" + profile + "/" + level;
}

/// Counter prefix of the share of solves each stopping test ended
/// ("stopped_by:residual", "stopped_by:KIN_LINESEARCH_NONCONV", ...).
inline constexpr char kStoppedByPrefix[] = "stopped_by:";
/// Counter prefix of the share of solves per uniform status
/// ("status:converged", "status:stalled", ...).
inline constexpr char kStatusPrefix[] = "status:";

/// The Robotarium emulation's experiments (scenarios/robotarium/).
inline const char* const kRobotariumExperiments[] = {
    "fig5a", "fig5b", "fig5c", "fig5d", "fig6-time-varying"};

/// closed_loop/robotarium/<exp>/explicit/euler/T:33.
inline std::string RobotariumExplicit(const std::string& experiment) {
  return "closed_loop/robotarium/" + experiment + "/explicit/euler/T:33";
}

/// closed_loop/robotarium/<exp>/implicit/<solver>/<profile>/T:33.
inline std::string RobotariumImplicit(const std::string& experiment,
                                      const std::string& solver,
                                      const std::string& profile) {
  return "closed_loop/robotarium/" + experiment + "/implicit/" + solver + "/" +
         profile + "/T:33";
}

/// Context keys "settings:<backend>:<profile>" with "option=value;..."
/// (the backend options each profile runs with).
inline constexpr char kSettingsContextPrefix[] = "settings:";

/// The counters the suite writes and the report reads (docs/benchmarks.md
/// gives their meaning per family); the gate's instruction entries carry
/// kInstructions. Each is its metric's counter in the metric schema
/// (sim/metrics/metric_schema.h), which holds the names.
namespace counter {
using metrics::CounterName;
using metrics::Metric;
inline constexpr const char* kActive = CounterName(Metric::kActive);
inline constexpr const char* kApplicable = CounterName(Metric::kApplicable);
inline constexpr const char* kBarrierActiveFraction =
    CounterName(Metric::kBarrierActiveFraction);
inline constexpr const char* kChanged = CounterName(Metric::kChanged);
inline constexpr const char* kConstraints = CounterName(Metric::kConstraints);
inline constexpr const char* kCpuLimitedRuns =
    CounterName(Metric::kCpuLimitedRuns);
inline constexpr const char* kCpuTimePerRun =
    CounterName(Metric::kCpuTimePerRun);
inline constexpr const char* kDeadlineMisses =
    CounterName(Metric::kDeadlineMisses);
inline constexpr const char* kEtaMean = CounterName(Metric::kEtaMean);
inline constexpr const char* kEtaStd = CounterName(Metric::kEtaStd);
inline constexpr const char* kFailures = CounterName(Metric::kFailures);
inline constexpr const char* kFinalErrorMax =
    CounterName(Metric::kFinalErrorMax);
inline constexpr const char* kInitialisationTime =
    CounterName(Metric::kInitialisationTime);
inline constexpr const char* kInstructions = CounterName(Metric::kInstructions);
inline constexpr const char* kJacobianEvals =
    CounterName(Metric::kJacobianEvals);
inline constexpr const char* kKMean = CounterName(Metric::kKMean);
inline constexpr const char* kKStd = CounterName(Metric::kKStd);
inline constexpr const char* kMaxError = CounterName(Metric::kMaxError);
inline constexpr const char* kMedianFinalErrorMax =
    CounterName(Metric::kMedianFinalErrorMax);
inline constexpr const char* kMedianKMean = CounterName(Metric::kMedianKMean);
inline constexpr const char* kMedianSettlingTime =
    CounterName(Metric::kMedianSettlingTime);
inline constexpr const char* kMedianTauMean =
    CounterName(Metric::kMedianTauMean);
/// Root tracking of the implicit design (sim/closed_loop/root_tracking.h): per closed
/// loop and, as medians over the runs, per Monte Carlo row.
inline constexpr const char* kRootJumpP95 = CounterName(Metric::kRootJumpP95);
inline constexpr const char* kSaturatedShare =
    CounterName(Metric::kSaturatedShare);
inline constexpr const char* kBranchSwitches =
    CounterName(Metric::kBranchSwitches);
inline constexpr const char* kMedianRootJumpP95 =
    CounterName(Metric::kMedianRootJumpP95);
inline constexpr const char* kMedianSaturatedShare =
    CounterName(Metric::kMedianSaturatedShare);
inline constexpr const char* kMedianBranchSwitches =
    CounterName(Metric::kMedianBranchSwitches);
/// Quality of the returned points (test set and replay): the medians over
/// the unsolved problems of ||h||_2 and ||J_u^T h||_2, over all of
/// ||u - u_start||_2, and the SGM of ||h||_2 (shift 1e-6 m/s).
inline constexpr const char* kMedianResidualUnsolved =
    CounterName(Metric::kMedianResidualUnsolved);
inline constexpr const char* kMedianStationarityUnsolved =
    CounterName(Metric::kMedianStationarityUnsolved);
inline constexpr const char* kMedianStepFromStart =
    CounterName(Metric::kMedianStepFromStart);
inline constexpr const char* kResidualSgm = CounterName(Metric::kResidualSgm);
/// The solves whose quality was measured (replay: one pass) and of them the
/// unconverged.
inline constexpr const char* kQualitySolves =
    CounterName(Metric::kQualitySolves);
inline constexpr const char* kQualityUnsolved =
    CounterName(Metric::kQualityUnsolved);
inline constexpr const char* kNotApplicable =
    CounterName(Metric::kNotApplicable);
inline constexpr const char* kOutsideArena = CounterName(Metric::kOutsideArena);
inline constexpr const char* kQpIterations = CounterName(Metric::kQpIterations);
inline constexpr const char* kResidualEvals =
    CounterName(Metric::kResidualEvals);
inline constexpr const char* kRuns = CounterName(Metric::kRuns);
inline constexpr const char* kSettlingTime = CounterName(Metric::kSettlingTime);
inline constexpr const char* kSgmIterations =
    CounterName(Metric::kSgmIterations);
inline constexpr const char* kTimeLimited = CounterName(Metric::kTimeLimited);
inline constexpr const char* kSgmTimeS = CounterName(Metric::kSgmTime);
inline constexpr const char* kSgmTimeSolvedS =
    CounterName(Metric::kSgmTimeSolved);
inline constexpr const char* kSolved = CounterName(Metric::kSolved);
inline constexpr const char* kSolverIterations =
    CounterName(Metric::kSolverIterations);
inline constexpr const char* kSuccess = CounterName(Metric::kSuccess);
inline constexpr const char* kSuccessCiHigh =
    CounterName(Metric::kSuccessCiHigh);
inline constexpr const char* kSuccessCiLow = CounterName(Metric::kSuccessCiLow);
inline constexpr const char* kSuccessRate = CounterName(Metric::kSuccessRate);
inline constexpr const char* kSuccesses = CounterName(Metric::kSuccesses);
inline constexpr const char* kStayedSuccesses =
    CounterName(Metric::kStayedSuccesses);
inline constexpr const char* kStayedSuccessRate =
    CounterName(Metric::kStayedSuccessRate);
inline constexpr const char* kStayedCiLow = CounterName(Metric::kStayedCiLow);
inline constexpr const char* kStayedCiHigh = CounterName(Metric::kStayedCiHigh);
/// Monte Carlo runs per failure class: this prefix + the class's name
/// (runs_near_miss, runs_lost_herd, ...; sim/closed_loop/failure_class.h).
inline constexpr char kRunsOfClassPrefix[] = "runs_";
inline constexpr const char* kTauMean = CounterName(Metric::kTauMean);
inline constexpr const char* kTauMedian = CounterName(Metric::kTauMedian);
inline constexpr const char* kTauSgm = CounterName(Metric::kTauSgm);
inline constexpr const char* kTooClose = CounterName(Metric::kTooClose);
inline constexpr const char* kWheelLimit = CounterName(Metric::kWheelLimit);
}  // namespace counter

namespace detail {
constexpr bool StartsWith(const char* text, const char* prefix) {
  for (; *prefix != '\0'; ++prefix, ++text) {
    if (*text != *prefix) return false;
  }
  return true;
}
}  // namespace detail
static_assert(
    detail::StartsWith(metrics::CounterName(metrics::Metric::kStoppedByShare),
                       kStoppedByPrefix) &&
        detail::StartsWith(metrics::CounterName(metrics::Metric::kStatusShare),
                           kStatusPrefix) &&
        detail::StartsWith(metrics::CounterName(metrics::Metric::kRunsOfClass),
                           counter::kRunsOfClassPrefix),
    "the counter prefixes are those of the schema's patterns");

}  // namespace herdbench::bench_names
